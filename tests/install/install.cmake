# cmake -DBUILD=build-folder -DSOURCE=project -DDIR=scratch -DDB=sample-db -DOBJECT=mesh -P install.cmake
# The installed library as a robot program uses it: `cmake --install` into a fresh prefix, then
# docs/examples built as a project of its own with find_package(Graspwright), and run on the sample
# database with a mesh: it prints the nearest entries and the best one's grasp; the Python module
# installed beside it answers the same query. The installed package names no Qt, OSG or Bullet.
file(REMOVE_RECURSE "${DIR}")
file(MAKE_DIRECTORY "${DIR}")
function(step)
    execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
    if(NOT rc EQUAL 0)
        message(FATAL_ERROR "${ARGN}: exit ${rc}\n${out}\n${err}")
    endif()
    set(out "${out}" PARENT_SCOPE)
endfunction()

step(${CMAKE_COMMAND} --install "${BUILD}" --prefix "${DIR}/prefix")
foreach(path include/graspwright/model/database/database.h lib/libgraspwright_model.a
        lib/cmake/Graspwright/GraspwrightConfig.cmake lib/cmake/Graspwright/GraspwrightTargets.cmake bin/graspwright)
    if(NOT EXISTS "${DIR}/prefix/${path}")
        message(FATAL_ERROR "the install has no ${path}")
    endif()
endforeach()
file(GLOB targets "${DIR}/prefix/lib/cmake/Graspwright/GraspwrightTargets*.cmake")
foreach(t IN LISTS targets)
    file(READ "${t}" text)
    if(text MATCHES "Qt6|osg|OpenSceneGraph|Bullet|bullet")
        message(FATAL_ERROR "${t} names Qt, OSG or Bullet:\n${text}")
    endif()
endforeach()

# EXAMPLE_FLAGS: a sanitizer build's library needs its runtime in the program that links it.
step(${CMAKE_COMMAND} -S "${SOURCE}/docs/examples" -B "${DIR}/example" -G Ninja -DCMAKE_BUILD_TYPE=Release
    "-DCMAKE_PREFIX_PATH=${DIR}/prefix" "-DCMAKE_CXX_FLAGS=${EXAMPLE_FLAGS}" "-DCMAKE_EXE_LINKER_FLAGS=${EXAMPLE_FLAGS}")
step(${CMAKE_COMMAND} --build "${DIR}/example")
step("${DIR}/example/query_database" "${DB}" "${OBJECT}" 3)
message(STATUS "query_database:\n${out}")
if(NOT out MATCHES "^database trident-sample for hand trident: 10 entries\n  [a-z_]+ +distance [0-9.]+, 1 grasps\n"
   OR NOT out MATCHES "\nbest grasp: '[^']*' of [a-z_]+ \\((fingertip|whole-hand), [a-z]+\\)\nwrist xyz [-0-9. ]+ m, rpy [-0-9. ]+ rad\n"
   OR NOT out MATCHES "\njoint knuckle [-0-9.]+\n" OR NOT out MATCHES "\ncontact thumb at [-0-9. ]+, [0-9.]+ N\n")
    message(FATAL_ERROR "query_database printed no grasp of the sample database:\n${out}")
endif()

# The Python module from the prefix: the same query.
file(GLOB module "${DIR}/prefix/lib/python3/dist-packages/graspwright*.so")
if(NOT module)
    message(FATAL_ERROR "the install has no Python module in lib/python3/dist-packages")
endif()
step(${CMAKE_COMMAND} -E env "PYTHONPATH=${DIR}/prefix/lib/python3/dist-packages" ${PYTHON_ENV} "${PYTHON}" -c
    "import graspwright\nh = graspwright.Database.open('${DB}').query('${OBJECT}', k=1)[0]\nprint(h.name, h.grasp.wrist.shape)")
if(NOT out MATCHES "^[a-z_]+ \\(4, 4\\)\n$")
    message(FATAL_ERROR "the installed Python module did not answer the query: ${out}")
endif()

# A database that does not load says where.
execute_process(COMMAND "${DIR}/example/query_database" "${DIR}/nope" "${OBJECT}"
    RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 1 OR NOT err MATCHES "^query_database: [^\n]*nope")
    message(FATAL_ERROR "a missing database: exit ${rc}, ${err}")
endif()
