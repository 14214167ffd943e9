cmake_minimum_required(VERSION 3.25)
project(Graspwright VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "Authoring tool for robotic grasp databases")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(GRASPWRIGHT_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(GRASPWRIGHT_BUILD_TESTS "Build the tests and benchmarks" ON)

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
option(GRASPWRIGHT_FUZZ "Build only model/ and the libFuzzer targets of tests/fuzz (clang)" OFF)
include(GraspwrightCompiler)
include(GraspwrightDependencies)

# A fuzzing build (scripts/fuzz.sh) is model/ and its fuzz targets alone, built with clang.
if(GRASPWRIGHT_FUZZ)
    add_subdirectory(model)
    add_subdirectory(tests/fuzz)
    return()
endif()
add_subdirectory(model)
add_subdirectory(sim)
add_subdirectory(scene)
add_subdirectory(devices)
add_subdirectory(widgets)
add_subdirectory(app)
add_subdirectory(python)
include(GraspwrightPackage)

if(GRASPWRIGHT_BUILD_TESTS)
    enable_testing()
    add_subdirectory(tests)
endif()
