# Compiler settings shared by every target: warnings, ccache, sanitizers.

find_program(GRASPWRIGHT_CCACHE ccache)
if(GRASPWRIGHT_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
    set(CMAKE_C_COMPILER_LAUNCHER "${GRASPWRIGHT_CCACHE}")
    set(CMAKE_CXX_COMPILER_LAUNCHER "${GRASPWRIGHT_CCACHE}")
    message(STATUS "Graspwright: compiling through ccache (${GRASPWRIGHT_CCACHE})")
endif()

add_library(graspwright_warnings INTERFACE)
target_compile_options(graspwright_warnings INTERFACE -Wall -Wextra -Wpedantic)

set(GRASPWRIGHT_SANITIZER_FLAGS -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
# What a test that starts a program not built with the sanitizers (Debian's python3 loading our
# module) puts in its environment: the ASan runtime preloaded, as ASan requires it to come first,
# and libstdc++ with it (ASan's exception interceptor finds no __cxa_throw in a C program and
# aborts at the first throw); leak checking off, since the interpreter keeps its objects to the end.
set(GRASPWRIGHT_SANITIZER_ENV "")
if(GRASPWRIGHT_SANITIZE)
    add_compile_options(${GRASPWRIGHT_SANITIZER_FLAGS})
    add_link_options(-fsanitize=address,undefined)
    execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libasan.so
                    OUTPUT_VARIABLE GRASPWRIGHT_ASAN_RUNTIME OUTPUT_STRIP_TRAILING_WHITESPACE)
    execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libstdc++.so
                    OUTPUT_VARIABLE GRASPWRIGHT_CXX_RUNTIME OUTPUT_STRIP_TRAILING_WHITESPACE)
    set(GRASPWRIGHT_SANITIZER_ENV "LD_PRELOAD=${GRASPWRIGHT_ASAN_RUNTIME}:${GRASPWRIGHT_CXX_RUNTIME}"
        "ASAN_OPTIONS=detect_leaks=0")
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
