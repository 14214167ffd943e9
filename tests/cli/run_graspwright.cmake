# run(EXPECTED_EXIT ARGS...): runs ${GRASPWRIGHT} with ARGS, fails the script on another exit code,
# and leaves standard output and error in `out` and `err`.
function(run expect_rc)
    execute_process(COMMAND "${GRASPWRIGHT}" ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 300)
    if(NOT rc STREQUAL expect_rc)
        message(FATAL_ERROR "graspwright ${ARGN}: exit ${rc}, expected ${expect_rc}\n${out}\n${err}")
    endif()
    set(out "${out}" PARENT_SCOPE)
    set(err "${err}" PARENT_SCOPE)
endfunction()

# expect(PATTERN): fails the script when the last run's standard output does not match PATTERN.
function(expect pattern)
    if(NOT out MATCHES "${pattern}")
        message(FATAL_ERROR "output does not match ${pattern}:\n${out}")
    endif()
endfunction()
