# Crash safety at scale (crash_safety.py): random SIGKILLs of db add, db refine, a GUI Save and a
# study kept in a database with subtree files; each must leave the state before or after, file for
# file. ctest kills 16 times; the full run is
#   python3 tests/crash/crash_safety.py build/app/graspwright --kills 200 --seed 7
# Under the sanitizers each edit runs about three times slower: fewer kills, the same checks.
set(GW_CRASH_KILLS 16)
if(GRASPWRIGHT_SANITIZE)
    set(GW_CRASH_KILLS 6)
endif()
add_test(NAME crash_safety_quick
    COMMAND ${GW_PYTHON_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/crash_safety.py $<TARGET_FILE:graspwright>
            --kills ${GW_CRASH_KILLS} --seed 3 --work ${CMAKE_CURRENT_BINARY_DIR}/work)
set_tests_properties(crash_safety_quick PROPERTIES TIMEOUT 600 ENVIRONMENT "${GRASPWRIGHT_SANITIZER_ENV}")
