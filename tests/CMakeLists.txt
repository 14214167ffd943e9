# Tests: GoogleTest per library, QtTest for widgets and the app, scripted offscreen runs of the real
# executable, command-line checks, and benchmarks (built, not run by ctest).
find_package(GTest REQUIRED)

# Real hands and objects that nobody on this project wrote, beside the project's root. Tests that use
# them skip with a message when the folder is absent.
get_filename_component(GW_SHARED_DATA "${PROJECT_SOURCE_DIR}/../shared/data" ABSOLUTE)
set(GW_RESOURCES "${PROJECT_SOURCE_DIR}/resources")
# The data folder of the programs the tests start (the recovery of unsaved edits keeps its folders
# there): the build's, never the user's.
set(GW_TEST_DATA_HOME "${CMAKE_CURRENT_BINARY_DIR}/data-home")

add_library(graspwright_test_paths INTERFACE)
target_include_directories(graspwright_test_paths INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_compile_definitions(graspwright_test_paths INTERFACE
    GW_SHARED_DATA="${GW_SHARED_DATA}"
    GW_RESOURCES="${GW_RESOURCES}"
    GW_TESTS_SOURCE="${CMAKE_CURRENT_SOURCE_DIR}")

# gw_add_gtest(NAME SOURCES... LIBS ...): one GoogleTest program, each test registered in ctest.
function(gw_add_gtest name)
    cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;PROPERTIES" ${ARGN})
    add_executable(${name} ${ARG_SOURCES})
    target_link_libraries(${name} PRIVATE ${ARG_LIBS} graspwright_test_paths graspwright_warnings
                          GTest::gtest GTest::gtest_main)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES ${ARG_PROPERTIES})
endfunction()

# gw_add_qtest(NAME SOURCES... LIBS ... [ONSCREEN]): one QtTest program as one ctest test. Offscreen
# tests run on Qt's offscreen platform with DISPLAY unset; ONSCREEN ones need an X server (xvfb-run).
function(gw_add_qtest name)
    cmake_parse_arguments(ARG "ONSCREEN" "" "SOURCES;LIBS" ${ARGN})
    add_executable(${name} ${ARG_SOURCES})
    set_target_properties(${name} PROPERTIES AUTOMOC ON)
    target_link_libraries(${name} PRIVATE ${ARG_LIBS} graspwright_test_paths graspwright_warnings Qt6::Test)
    target_include_directories(${name} PRIVATE ${CMAKE_SOURCE_DIR}/tests/support)
    add_test(NAME ${name} COMMAND ${name})
    # A QSKIP (missing shared data, no spacenavd) shows as Skipped, not Passed, also when other
    # functions of the program passed; a run with a failure fails whatever it skipped (the regular
    # expression overrides the exit code, so it matches only "0 failed").
    set_tests_properties(${name} PROPERTIES SKIP_REGULAR_EXPRESSION "Totals: [0-9]+ passed, 0 failed, [1-9][0-9]* skipped")
    if(ARG_ONSCREEN)
        set(env "QT_QPA_PLATFORM=xcb" "XDG_DATA_HOME=${GW_TEST_DATA_HOME}")
        if(GRASPWRIGHT_SANITIZE)
            # Mesa's GLX driver leaks a few allocations and is unloaded before LeakSanitizer looks,
            # so they cannot be attributed or suppressed: leak checking is off for on-screen tests.
            list(APPEND env "ASAN_OPTIONS=detect_leaks=0")
        endif()
        set_tests_properties(${name} PROPERTIES ENVIRONMENT "${env}" SKIP_RETURN_CODE 77)
    else()
        set_tests_properties(${name} PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen;XDG_DATA_HOME=${GW_TEST_DATA_HOME}"
                             ENVIRONMENT_MODIFICATION "DISPLAY=unset:;WAYLAND_DISPLAY=unset:")
    endif()
endfunction()

set(GW_TESTS_DIR "${CMAKE_CURRENT_SOURCE_DIR}")
set(GW_SAMPLE "${GW_RESOURCES}/samples/pen_grasp.gwworld.xml")

# gw_add_cli_test(NAME [RC n] [STDERR regex] [STDOUT regex] [FILE path] ARGS ...)
# gw_add_cli_test(NAME [RC n] [STDOUT regex] [STDERR regex] [FILE path] [NEEDS path...] ARGS ...): one
# run of graspwright. A test that NEEDS files that are not there (the shared data) reports skipped.
function(gw_add_cli_test name)
    cmake_parse_arguments(ARG "" "RC;STDERR;STDOUT;FILE" "ARGS;NEEDS" ${ARGN})
    set(defs -DEXPECT_RC=${ARG_RC})
    if(NOT ARG_RC)
        set(defs -DEXPECT_RC=0)
    endif()
    foreach(kind STDERR STDOUT FILE)
        if(DEFINED ARG_${kind})
            list(APPEND defs "-DEXPECT_${kind}=${ARG_${kind}}")
        endif()
    endforeach()
    string(REPLACE ";" "|" command "$<TARGET_FILE:graspwright>;${ARG_ARGS}")
    string(REPLACE ";" "|" needs "${ARG_NEEDS}")
    add_test(NAME ${name}
        COMMAND ${CMAKE_COMMAND} "-DCOMMAND=${command}" "-DNEEDS=${needs}" ${defs}
                -DWORKING_DIRECTORY=${CMAKE_CURRENT_BINARY_DIR} -P ${GW_TESTS_DIR}/cli/run_command.cmake)
    set_tests_properties(${name} PROPERTIES ENVIRONMENT "XDG_DATA_HOME=${GW_TEST_DATA_HOME}"
        ENVIRONMENT_MODIFICATION "DISPLAY=unset:;WAYLAND_DISPLAY=unset:"
        SKIP_REGULAR_EXPRESSION "skipped: [^\n]* is not there")
endfunction()

include(GoogleTest)
# Families of generated object meshes (tests/support/shape_families.h), for matching tests and
# the retrieval benchmark.
add_library(graspwright_test_shapes STATIC support/shape_families.cpp support/shape_families.h)
target_link_libraries(graspwright_test_shapes PUBLIC graspwright::model graspwright_test_paths PRIVATE graspwright_warnings)

# The arrows between the features of model/, sim/ and widgets/ (docs/architecture.md).
add_test(NAME architecture_layers
    COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/architecture/check_layers.cmake)
add_subdirectory(model)
add_subdirectory(sim)
add_subdirectory(scene)
add_subdirectory(devices)
add_subdirectory(widgets)
add_subdirectory(app)
add_subdirectory(scripts)
add_subdirectory(cli)
add_subdirectory(packaging)
add_subdirectory(install)
add_subdirectory(python)
add_subdirectory(benchmarks)
add_subdirectory(crash)
add_subdirectory(soak)
