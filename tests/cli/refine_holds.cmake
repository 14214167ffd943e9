# cmake -DGRASPWRIGHT=exe -DDIR=folder -DHAND=hand.urdf -DOBJECT=object.gwobject.xml|model.urdf -P refine_holds.cmake
# The unattended path of the findings (db new, db add without --grasp, db query --out, refine --out)
# on one hand and object, which must come out holding in all six directions of gravity, its refined
# grasp file opening in the application:
# - the Panda gripper on the bundled capsule: its search ranks a hundred candidates by the weight
#   their fingers can hold, and Clp's programme, changed in place after an infeasible one, freed its
#   pricing arrays twice and killed the process;
# - the bundled Dexter on the bundled box: ranked by epsilon alone its wraps came first and needed
#   more than its fingers' 10 N; ranked by the weight the fingers can hold, a grasp that holds.
# - the Robonaut 2 forearm on the bundled tennis ball: its pinches rolled the ball out in the lift;
#   a template moved along its approach until the palm touches the ball (approach to contact) holds.

if(NOT EXISTS "${HAND}")
    message(STATUS "skipped: the shared hands are not beside the project (${HAND})")
    return()
endif()
file(REMOVE_RECURSE "${DIR}")
file(MAKE_DIRECTORY "${DIR}")
include(${CMAKE_CURRENT_LIST_DIR}/run_graspwright.cmake)

run(0 db new "${DIR}/db" --hand "${HAND}")
run(0 db add "${DIR}/db" --object "${OBJECT}")
run(0 db query "${DIR}/db" --object "${OBJECT}" --out "${DIR}/grasp.xml")
run(0 refine --hand "${HAND}" --object "${OBJECT}" --grasp "${DIR}/grasp.xml" --jobs 2 --out "${DIR}/refined.gwgrasp.xml")
string(JSON passed GET "${out}" validation passed)
string(JSON held GET "${out}" validation directionsHeld)
if(NOT passed OR NOT held EQUAL 6)
    string(JSON reason GET "${out}" validation reason)
    message(FATAL_ERROR "the grasp does not hold (${held} of 6 directions): ${reason}")
endif()
message(STATUS "holds in 6 of 6 directions")

# The refined grasp file names its hand and object, relative to its folder, and opens as a document
# in the application: the hand closed on the object.
file(READ "${DIR}/refined.gwgrasp.xml" refined)
file(RELATIVE_PATH hand "${DIR}" "${HAND}")
file(RELATIVE_PATH object "${DIR}" "${OBJECT}")
string(FIND "${refined}" "<hand href=\"${hand}\"/>\n  <object href=\"${object}\"/>\n" at)
if(at LESS 0)
    message(FATAL_ERROR "the refined grasp file does not name ${hand} and ${object}:\n${refined}")
endif()
run(0 --offscreen --size 800x600 --screenshot "${DIR}/refined.png" "${DIR}/refined.gwgrasp.xml")
if(NOT EXISTS "${DIR}/refined.png")
    message(FATAL_ERROR "no picture of the opened grasp file")
endif()
