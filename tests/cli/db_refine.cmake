# cmake -DGRASPWRIGHT=exe -DDIR=folder -DHAND=hand -DOBJECTS=folder -P db_refine.cmake
# A database of three bundled objects with the hand's template grasps, refined by `db refine` with
# two workers and, in a copy, with one: every grasp comes back refined with a validation record,
# the verdicts are the expected ones, and both databases are the same bytes. Then one entry alone,
# an unknown entry, and a grasp that cannot be refined, which leaves the database untouched.

file(REMOVE_RECURSE "${DIR}")
file(MAKE_DIRECTORY "${DIR}")
set(ENV{SOURCE_DATE_EPOCH} 1700000000) # the provenance time, so files can be compared
include(${CMAKE_CURRENT_LIST_DIR}/run_graspwright.cmake)
function(expect text pattern)
    if(NOT text MATCHES "${pattern}")
        message(FATAL_ERROR "does not match ${pattern}:\n${text}")
    endif()
endfunction()
function(count text pattern expected)
    string(REGEX MATCHALL "${pattern}" found "${text}")
    list(LENGTH found n)
    if(NOT n EQUAL expected)
        message(FATAL_ERROR "${n} times ${pattern}, expected ${expected}")
    endif()
endfunction()

run(0 db new "${DIR}/db" --hand "${HAND}")
# A golf ball of lead: 2 kg on friction 0.3 is more than the fingers' 10 N can hold.
file(WRITE "${DIR}/lead_ball/lead_ball.gwobject.xml" "<?xml version=\"1.0\"?>\n<objectDescription xmlns=\"http://graspwright.org/xml/1\" version=\"1\" name=\"lead_ball\" href=\"${OBJECTS}/golf_ball/golf_ball.urdf\">\n  <surface friction=\"0.3\"/>\n  <mass value=\"2.0\"/>\n</objectDescription>\n")
foreach(object pen lead_ball tennis_ball)
    if(object STREQUAL "lead_ball")
        run(0 db add "${DIR}/db" --object "${DIR}/lead_ball/lead_ball.gwobject.xml")
    else()
        run(0 db add "${DIR}/db" --object "${OBJECTS}/${object}/${object}.gwobject.xml")
    endif()
endforeach()
file(COPY "${DIR}/db/" DESTINATION "${DIR}/one")
file(COPY "${DIR}/db/" DESTINATION "${DIR}/entry")
file(READ "${DIR}/db/index.xml" template)
count("${template}" "method=\"supervised\"" 0)
count("${template}" "<validation " 0)

run(0 db refine "${DIR}/db" --jobs 2)
set(two "${out}")
string(REGEX MATCHALL "\n\\[[1-3]/3\\] [^\n]*" lines "\n${err}")
list(LENGTH lines n)
if(NOT n EQUAL 3)
    message(FATAL_ERROR "expected a line per grasp:\n${err}")
endif()
expect("${err}" "\\[[1-3]/3\\] pen / template: passed \\([0-9]+\\.[0-9][0-9] s\\)\n")
expect("${err}" "\\[[1-3]/3\\] lead_ball / template: with gravity along -z: the object turned 10.0 degrees in the hand at 0.57 s \\(tolerance 10.0 degrees\\) \\([0-9]+\\.[0-9][0-9] s\\)\n")
expect("${err}" "\\[[1-3]/3\\] tennis_ball / template: passed \\([0-9]+\\.[0-9][0-9] s\\)\n")
expect("${err}" "\n2 of 3 grasps pass validation\n$")
expect("${out}" "\"entry\": \"pen\",.*\"forceClosureAfter\": true,.*\"grasp\": \"template\",.*\"passed\": true,\n *\"reason\": \"\",")
expect("${out}" "\"entry\": \"tennis_ball\",.*\"passed\": true,\n *\"reason\": \"\",")
expect("${out}" "\"jobs\": 2,\n *\"totals\": {\n *\"failed\": 1,\n *\"grasps\": 3,\n *\"passed\": 2,\n *\"seconds\": [0-9.]+\n")
file(READ "${DIR}/db/index.xml" refined)
count("${refined}" "<provenance [^>]*method=\"refined\"" 3)
count("${refined}" "<provenance time=\"2023-11-14T22:13:20Z\"" 3)
count("${refined}" "<validation passed=\"false\" reason=\"with gravity along -z: the object" 1)
count("${refined}" "<validation passed=\"true\"" 2)
count("${refined}" "<drift " 122) # a sample every 50 ms of the shown direction, the failed one to its drop
count("${refined}" "gravity=\"six-directions\"" 3)
count("${refined}" "<direction name=\"[-+][xyz]\" passed=" 18) # each grasp's six directions of gravity
run(0 db check "${DIR}/db")

# One worker: the same verdicts, numbers and bytes.
run(0 db refine "${DIR}/one" --jobs 1)
string(REGEX REPLACE "\"seconds\": [0-9.e+-]+|\"jobs\": [0-9]+|\"database\": \"[^\"]*\"" "" a "${two}")
string(REGEX REPLACE "\"seconds\": [0-9.e+-]+|\"jobs\": [0-9]+|\"database\": \"[^\"]*\"" "" b "${out}")
if(NOT a STREQUAL b)
    message(FATAL_ERROR "--jobs 2 and --jobs 1 disagree:\n${a}\n---\n${b}")
endif()
file(READ "${DIR}/one/index.xml" one)
if(NOT one STREQUAL refined)
    message(FATAL_ERROR "--jobs 1 wrote another database than --jobs 2")
endif()

# One entry: only its grasp changes, and it is the grasp the whole batch made.
run(0 db refine "${DIR}/entry" --entry lead_ball)
expect("${out}" "\"entry\": \"lead_ball\",\n *\"grasps\": \\[\n *{\n *\"entry\": \"lead_ball\",.*\"totals\": {\n *\"failed\": 1,\n *\"grasps\": 1,\n *\"passed\": 0,")
expect("${err}" "^\\[1/1\\] lead_ball / template: with gravity along -z: the object turned 10.0 degrees in the hand at 0.57 s \\(tolerance 10.0 degrees\\) \\([0-9.]+ s\\)\n0 of 1 grasps pass validation\n$")
file(READ "${DIR}/entry/index.xml" entry)
count("${entry}" "method=\"refined\"" 1)
string(REGEX MATCH "<object name=\"lead_ball\".*</object>" lead_entry "${entry}")
string(REGEX MATCH "<object name=\"lead_ball\".*</object>" lead_all "${refined}")
string(REGEX REPLACE "</object>.*" "" lead_entry "${lead_entry}")
string(REGEX REPLACE "</object>.*" "" lead_all "${lead_all}")
if(NOT lead_entry STREQUAL lead_all)
    message(FATAL_ERROR "the lead ball refined alone differs from the lead ball of the batch")
endif()

# An unknown entry: exit 1, the message names it, nothing written.
run(1 db refine "${DIR}/entry" --entry nope)
if(NOT err STREQUAL "graspwright: ${DIR}/entry/index.xml: the database has no entry 'nope'\n")
    message(FATAL_ERROR "unexpected message: ${err}")
endif()
run(2 db refine "${DIR}/entry" --jobs 0)
expect("${err}" "^graspwright: --jobs expects a whole number of at least 1, not '0'\nUsage:\n")

# A grasp that cannot be refined (a joint the hand does not have) fails the batch: nothing written.
file(WRITE "${DIR}/bogus.gwgrasp.xml" "<?xml version=\"1.0\"?>\n<grasp xmlns=\"http://graspwright.org/xml/1\" version=\"1\" name=\"bogus\" type=\"fingertip\" hand=\"trident\">\n  <wrist xyz=\"0 0 -0.2\"/>\n  <joint name=\"no_such_joint\" value=\"0.5\"/>\n</grasp>\n")
run(0 db add "${DIR}/entry" --object "${OBJECTS}/capsule/capsule.gwobject.xml" --grasp "${DIR}/bogus.gwgrasp.xml")
file(READ "${DIR}/entry/index.xml" before)
run(1 db refine "${DIR}/entry" --jobs 2)
expect("${err}" "graspwright: ${DIR}/entry/index.xml: entry 'capsule', grasp 'bogus': the hand has no actuated joint 'no_such_joint'; nothing was written\n$")
file(READ "${DIR}/entry/index.xml" after)
if(NOT before STREQUAL after)
    message(FATAL_ERROR "a failed batch changed the database")
endif()

# The search inside one refine: the template on the YCB mug (shared data) slips as given, and a
# grasp the search finds holds; the same grasp, attempts and numbers with one worker thread as with two.
# (Every bundled object's template holds as given, and so, since a finger the preshape puts into the
# object opens back to its surface, does the YCB golf ball's.)
if(SANITIZED)
    # Under the sanitizers the search took most of the test's 400 s and passed its timeout on a
    # loaded machine; the regular build runs it.
    message(STATUS "the search section is left out of a sanitizer build")
elseif(EXISTS "${SEARCH_OBJECT}")
    run(0 db new "${DIR}/fresh" --hand "${HAND}")
    run(0 db add "${DIR}/fresh" --object "${SEARCH_OBJECT}")
    run(0 db query "${DIR}/fresh" --object "${SEARCH_OBJECT}" -k 1 --out "${DIR}/mug.gwgrasp.xml")
    run(0 refine --hand "${HAND}" --object "${SEARCH_OBJECT}" --grasp "${DIR}/mug.gwgrasp.xml" --no-search)
    expect("${out}" "\"search\": {\n *\"attempts\": \\[\n *{\n[^}]*\"passed\": false,[^}]*\"what\": \"as given\"\n *}\n *\\],\n *\"chosen\": 0\n")
    run(0 refine --hand "${HAND}" --object "${SEARCH_OBJECT}" --grasp "${DIR}/mug.gwgrasp.xml" --jobs 1)
    set(one "${out}")
    expect("${one}" "\"what\": \"as given\"")
    expect("${one}" "\"chosen\": [1-9][0-9]*\n")
    expect("${one}" "\"failedPhase\": \"\",") # the validation's: it passed
    expect("${err}" "\nsearch: [^\n]* passed \\(attempt [0-9]+ of [0-9]+\\)\n")
    run(0 refine --hand "${HAND}" --object "${SEARCH_OBJECT}" --grasp "${DIR}/mug.gwgrasp.xml" --jobs 2)
    if(NOT one STREQUAL out)
        message(FATAL_ERROR "refine --jobs 1 and --jobs 2 disagree:\n${one}\n---\n${out}")
    endif()
else()
    message(STATUS "the search section needs ${SEARCH_OBJECT}: skipped")
endif()
run(2 refine --hand "${HAND}" --object x --grasp y --jobs 0)
expect("${err}" "^graspwright: --jobs expects a whole number of at least 1, not '0'\nUsage:\n")
file(REMOVE_RECURSE "${DIR}")
