# The installed library and its CMake package (model/CMakeLists.txt), used by docs/examples.
if(EXISTS "${GW_SHARED_DATA}/objects/large_marker_ycb040/textured.obj")
    set(GW_EXAMPLE_MESH "${GW_SHARED_DATA}/objects/large_marker_ycb040/textured.obj")
else()
    set(GW_EXAMPLE_MESH "${GW_RESOURCES}/objects/pen/pen.gwobject.xml")
endif()
add_test(NAME install_library
    COMMAND ${CMAKE_COMMAND} -DBUILD=${PROJECT_BINARY_DIR} -DSOURCE=${PROJECT_SOURCE_DIR}
            -DDIR=${CMAKE_CURRENT_BINARY_DIR}/install -DDB=${GW_RESOURCES}/databases/sample -DOBJECT=${GW_EXAMPLE_MESH}
            -DPYTHON=${GW_PYTHON_EXECUTABLE}
            "-DEXAMPLE_FLAGS=$<$<BOOL:${GRASPWRIGHT_SANITIZE}>:-fsanitize=address,undefined>"
            "-DPYTHON_ENV=${GRASPWRIGHT_SANITIZER_ENV}"
            -P ${CMAKE_CURRENT_SOURCE_DIR}/install.cmake)
set_tests_properties(install_library PROPERTIES TIMEOUT 600 RUN_SERIAL TRUE)
