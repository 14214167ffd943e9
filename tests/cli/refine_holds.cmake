# cmake -DGRASPWRIGHT=exe -DDIR=folder -DHAND=hand.urdf -DOBJECT=object.gwobject.xml|model.urdf -P refine_holds.cmake
# The unattended path of the findings (db new, db add without --grasp, db query --out, refine) on one
# hand and object, which must come out holding in all six directions of gravity:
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
run(0 refine --hand "${HAND}" --object "${OBJECT}" --grasp "${DIR}/grasp.xml" --jobs 2)
string(JSON passed GET "${out}" validation passed)
string(JSON held GET "${out}" validation directionsHeld)
if(NOT passed OR NOT held EQUAL 6)
    string(JSON reason GET "${out}" validation reason)
    message(FATAL_ERROR "the grasp does not hold (${held} of 6 directions): ${reason}")
endif()
message(STATUS "holds in 6 of 6 directions")
