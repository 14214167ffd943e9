# The soak (soak.py): a replayed glove recording drives the application while the world and the
# database are edited and saved every 2 s; no error may appear. ctest runs half a minute; the full
# run, with resident memory flat within 5 % after the warm-up, is
#   python3 tests/soak/soak.py build/app/graspwright --minutes 10 --flat 5
add_test(NAME soak_quick
    COMMAND ${GW_PYTHON_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/soak.py $<TARGET_FILE:graspwright>
            --minutes 0.5 --work ${CMAKE_CURRENT_BINARY_DIR}/work)
set_tests_properties(soak_quick PROPERTIES TIMEOUT 300 ENVIRONMENT "${GRASPWRIGHT_SANITIZER_ENV}")
