# cmake -DGRASPWRIGHT=exe -DDIR=folder -DHAND=dexter.urdf -DOBJECTS=folder -P refine_wraps.cmake
# The unattended path of the findings (db new, db add without --grasp, db query --out, refine) with
# the bundled Dexter, whose five fingers cannot pinch the long objects: the search finds a power wrap
# around the first (long) axis, which holds. The capsule is wrapped about its 20 mm radius. (The
# barbell's wrap about its 8 mm shaft held while every contact resisted a twist with a half-metre
# lever; with the pads' own torsion it slid 10 mm at the lift. It holds again since the search ranks
# its candidates by the weight the fingers can hold; the benchmark runs it.)

file(REMOVE_RECURSE "${DIR}")
file(MAKE_DIRECTORY "${DIR}")
include(${CMAKE_CURRENT_LIST_DIR}/run_graspwright.cmake)

run(0 db new "${DIR}/db" --hand "${HAND}")
foreach(object capsule)
    set(file "${OBJECTS}/${object}/${object}.gwobject.xml")
    run(0 db add "${DIR}/db" --object "${file}")
    run(0 db query "${DIR}/db" --object "${file}" --out "${DIR}/${object}.xml")
    run(0 refine --hand "${HAND}" --object "${file}" --grasp "${DIR}/${object}.xml" --jobs 2)
    string(JSON passed GET "${out}" validation passed)
    string(JSON reason GET "${out}" validation reason)
    if(NOT passed)
        message(FATAL_ERROR "${object}: the Dexter's grasp does not hold: ${reason}")
    endif()
    string(JSON chosen GET "${out}" search chosen)
    string(JSON what GET "${out}" search attempts ${chosen} what)
    if(NOT what MATCHES "^wrap: around the first axis")
        message(FATAL_ERROR "${object}: the grasp that holds is '${what}', not a wrap around the long axis")
    endif()
    string(JSON contacts LENGTH "${out}" contacts)
    if(contacts LESS 4)
        message(FATAL_ERROR "${object}: ${contacts} contacts; a wrap of five fingers has four or more")
    endif()
    message(STATUS "${object}: ${what}, ${contacts} contacts, holds")
endforeach()
