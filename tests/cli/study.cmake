# cmake -DGRASPWRIGHT=exe -DDIR=folder -DHAND=dexter.urdf -DOBJECTS=folder -P study.cmake
# graspwright study on the Dexter's refined wrap of the capsule: a grid from a file (the capsule
# where the grasp was made and 5 cm to the side, at 0 and -5 degrees about the vertical), the table
# on standard error, every trial on standard output, the CSV; a Monte Carlo study by seed; and the
# errors of a bad grid file or command line.
file(REMOVE_RECURSE "${DIR}")
file(MAKE_DIRECTORY "${DIR}")
include(${CMAKE_CURRENT_LIST_DIR}/run_graspwright.cmake)

set(capsule "${OBJECTS}/capsule/capsule.gwobject.xml")
run(0 db new "${DIR}/db" --hand "${HAND}")
run(0 db add "${DIR}/db" --object "${capsule}")
run(0 db query "${DIR}/db" --object "${capsule}" --out "${DIR}/query.xml")
run(0 refine --hand "${HAND}" --object "${capsule}" --grasp "${DIR}/query.xml" --jobs 2 --out "${DIR}/refined.xml")
expect("\"validation\": {.*\"passed\": true")

file(WRITE "${DIR}/side.json" "{\"name\": \"side\", \"x_cm\": [0, 5], \"y_cm\": [0], \"angle_deg\": [0, -5]}")
run(0 study --hand "${HAND}" --object "${capsule}" --grasp "${DIR}/refined.xml" --grid "${DIR}/side.json"
    --jobs 2 --csv "${DIR}/side.csv")
expect("\"count\": 4,.*\"passed\": 2,.*\"study\": \"side\",.*\"table\": \\[")
string(JSON colour0 GET "${out}" table 0 0 colour)
string(JSON colour1 GET "${out}" table 0 1 colour)
string(JSON failed LENGTH "${out}" table 0 1 failed_angles_deg)
if(NOT colour0 STREQUAL "green" OR NOT colour1 STREQUAL "red" OR NOT failed EQUAL 2)
    message(FATAL_ERROR "the capsule in place should be green and 5 cm away red at both angles:\n${out}")
endif()
string(JSON passed GET "${out}" trials 0 passed)
string(JSON x GET "${out}" trials 2 offset 0)
if(NOT passed OR NOT x EQUAL 0.05)
    message(FATAL_ERROR "trials out of order or the nominal one failed:\n${out}")
endif()
if(NOT err MATCHES "y \\\\ x cm +0 +5\n +0 +ok +0,-5\n.*2 of 4 held: 50.0 % \\(95 % interval 15.0-85.0 %\\)")
    message(FATAL_ERROR "unexpected table:\n${err}")
endif()
file(STRINGS "${DIR}/side.csv" rows)
list(LENGTH rows n)
list(GET rows 0 header)
list(GET rows 1 first)
if(NOT n EQUAL 5 OR NOT header MATCHES "^trial,x_m,y_m,z_m,angle_deg," OR NOT first MATCHES "^0,0,0,0,0,0,0,1,1,1,1,")
    message(FATAL_ERROR "unexpected CSV:\n${rows}")
endif()

# The hand that re-aims at each location holds the capsule 5 cm away too; the palm 3 mm back (the
# paper's revision) is another grasp, studied the same way.
run(0 study --hand "${HAND}" --object "${capsule}" --grasp "${DIR}/refined.xml" --grid "${DIR}/side.json" --follow)
expect("\"count\": 4,.*\"hand_follows\": true,.*\"passed\": 4,")
run(0 study --hand "${HAND}" --object "${capsule}" --grasp "${DIR}/refined.xml" --grid "${DIR}/side.json"
    --palm-offset 3)
expect("\"count\": 4,.*\"hand_follows\": false,")
run(2 study --hand "${HAND}" --object "${capsule}" --grasp "${DIR}/refined.xml" --palm-offset three)
if(NOT err MATCHES "--palm-offset expects a number, not 'three'")
    message(FATAL_ERROR "unexpected message:\n${err}")
endif()

run(0 study --hand "${HAND}" --object "${capsule}" --grasp "${DIR}/refined.xml" --monte-carlo 3 --seed 7
    --sigma-mm 1 --sigma-deg 1)
expect("\"count\": 3,.*\"study\": \"monte-carlo\"")
if(out MATCHES "\"table\"")
    message(FATAL_ERROR "a Monte Carlo study has no table:\n${out}")
endif()

file(WRITE "${DIR}/broken.json" "{\n  \"x_cm\": [0, 5\n}")
run(1 study --hand "${HAND}" --object "${capsule}" --grasp "${DIR}/refined.xml" --grid "${DIR}/broken.json")
if(NOT err MATCHES "^graspwright: [^\n]*broken.json:3:2: unterminated array\n$")
    message(FATAL_ERROR "a broken grid file should be named with its line and column:\n${err}")
endif()
file(WRITE "${DIR}/unknown.json" "{\"x_cm\": [0], \"y_cm\": [0], \"angle_deg\": [0], \"speed\": 2}")
run(1 study --hand "${HAND}" --object "${capsule}" --grasp "${DIR}/refined.xml" --grid "${DIR}/unknown.json")
if(NOT err MATCHES "unknown.json: unknown key \"speed\" \\(a grid has name, x_cm, y_cm, angle_deg, friction, mass\\)")
    message(FATAL_ERROR "unexpected message:\n${err}")
endif()
run(2 study --hand "${HAND}" --object "${capsule}" --grasp "${DIR}/refined.xml" --grid paper --monte-carlo 5)
if(NOT err MATCHES "--grid and --monte-carlo are two kinds of study: give one")
    message(FATAL_ERROR "unexpected message:\n${err}")
endif()
