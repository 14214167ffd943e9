# cmake -DGRASPWRIGHT=exe -DDIR=folder -DHAND=hand -DSHARED=shared/data -DOBJECTS=resources/objects -P db_matching.cmake
# Find Similar from the command line: entries named after their folders when their files are
# generic, an unseen YCB marker matched to the pen, its grasp transferred, refined and validated;
# the descriptor named at db new and said by db check.
if(NOT EXISTS "${SHARED}/objects/large_marker_ycb040/model.urdf")
    message("skipped: the shared YCB objects are not there")
    return()
endif()
file(REMOVE_RECURSE "${DIR}")
file(MAKE_DIRECTORY "${DIR}")
include(${CMAKE_CURRENT_LIST_DIR}/run_graspwright.cmake)

run(0 db new "${DIR}/db" --hand "${HAND}")
expect("\"descriptor\": \"shape-distributions\"")
# The YCB golf and tennis balls are both meshes/textured_modified.obj.
run(0 db add "${DIR}/db" --object "${SHARED}/objects/golf_ball_ycb058/meshes/textured_modified.obj" --family ball)
expect("\"added\": \"golf_ball_ycb058\",.*\"algorithm\": \"fingertip-spherical\",.*\"name\": \"default\",.*\"shape_class\": \"round\"")
run(0 db add "${DIR}/db" --object "${SHARED}/objects/tennis_ball_ycb056/meshes/textured_modified.obj" --family ball)
expect("\"added\": \"tennis_ball_ycb056\",")
run(0 db add "${DIR}/db" --object "${SHARED}/objects/tennis_ball_ycb056/model.urdf" --family ball)
expect("\"added\": \"tennis_ball_ycb056-2\",")
run(0 db add "${DIR}/db" --object "${OBJECTS}/pen/pen.gwobject.xml" --family pen)
run(0 db add "${DIR}/db" --object "${OBJECTS}/capsule/capsule.gwobject.xml" --family capsule)
run(0 db check "${DIR}/db")
expect("\"descriptor\": \"shape-distributions\",.*\"ok\": true")
if(out MATCHES "notes")
    message(FATAL_ERROR "a database of the default descriptor has no notes:\n${out}")
endif()

# The marker: nearest the pen, its distance broken down by component, the grasp refined and held.
run(0 db query "${DIR}/db" --object "${SHARED}/objects/large_marker_ycb040/model.urdf" -k 3 --refine
    --out "${DIR}/marker.gwgrasp.xml")
expect("\"best\": {.*\"entry\": \"pen\",.*\"refined\": {.*\"passed\": true,.*\"transfer\": {.*\"sources\": \\[")
expect("\"hits\": \\[.*\"components\": {.*\"angle\": [0-9.e-]+,.*\"articulation\": 0,.*\"d2\": .*\"distance-angle\": .*\"proportions\": .*\"size\": .*\"surface\": .*\"family\": \"pen\"")
file(READ "${DIR}/marker.gwgrasp.xml" grasp)
if(NOT grasp MATCHES "<validation [^>]*passed=\"true\"" OR NOT grasp MATCHES "method=\"refined\" note=\"retrieved from 'pen'")
    message(FATAL_ERROR "the marker's grasp is not the refined transfer from the pen:\n${grasp}")
endif()

# --no-interpolate and --jobs (read with the other options): the pen's grasp alone, refined.
run(0 db query "${DIR}/db" --object "${SHARED}/objects/large_marker_ycb040/model.urdf" -k 3 --no-interpolate
    --refine --jobs 1)
string(REGEX MATCH "\"sources\": \\[[^]]*\\]" sources "${out}")
string(REGEX MATCHALL "\"entry\"" named "${sources}")
list(LENGTH named count)
if(NOT count EQUAL 1 OR NOT sources MATCHES "\"entry\": \"pen\",[^]]*\"weight\": 1[^.0-9]")
    message(FATAL_ERROR "--no-interpolate does not transfer the nearest grasp alone: ${sources}")
endif()
expect("\"refined\": {.*\"passed\": true")

# Another descriptor by name; db check says it is not the one new databases use.
run(0 db new "${DIR}/old" --hand "${HAND}" --descriptor extents-d2)
expect("\"descriptor\": \"extents-d2\"")
run(0 db check "${DIR}/old")
if(NOT err MATCHES "old/index.xml: built with the descriptor 'extents-d2'; new databases use 'shape-distributions'.")
    message(FATAL_ERROR "db check does not say which descriptor built the database: ${err}")
endif()
run(2 db new "${DIR}/bad" --hand "${HAND}" --descriptor zernike)
if(NOT err MATCHES "--descriptor: unknown descriptor 'zernike' \\(known: extents-d2, shape-distributions\\)")
    message(FATAL_ERROR "an unknown descriptor is not refused by name: ${err}")
endif()
file(REMOVE_RECURSE "${DIR}")
