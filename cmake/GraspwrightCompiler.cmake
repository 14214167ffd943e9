# Compiler settings shared by every target: warnings, ccache, sanitizers.

find_program(GRASPWRIGHT_CCACHE ccache)
if(GRASPWRIGHT_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
    set(CMAKE_C_COMPILER_LAUNCHER "${GRASPWRIGHT_CCACHE}")
    set(CMAKE_CXX_COMPILER_LAUNCHER "${GRASPWRIGHT_CCACHE}")
    message(STATUS "Graspwright: compiling through ccache (${GRASPWRIGHT_CCACHE})")
endif()

add_library(graspwright_warnings INTERFACE)
target_compile_options(graspwright_warnings INTERFACE -Wall -Wextra -Wpedantic)

if(GRASPWRIGHT_SANITIZE)
    add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
    add_link_options(-fsanitize=address,undefined)
endif()

# A fuzzing build: every object with libFuzzer's coverage and the two sanitizers, which turn a
# memory error or undefined behaviour into a crash that libFuzzer reports and keeps.
if(GRASPWRIGHT_FUZZ)
    if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
        message(FATAL_ERROR "GRASPWRIGHT_FUZZ needs clang (CXX=clang++): libFuzzer is clang's")
    endif()
    add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                        -fno-sanitize-recover=undefined -g)
    add_link_options(-fsanitize=address,undefined)
endif()
