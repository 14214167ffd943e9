# The Python module's tests, with Debian's pytest and NumPy, on the module as built in build/python.
add_test(NAME python_graspwright
    COMMAND ${GW_PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider --basetemp=${CMAKE_CURRENT_BINARY_DIR}/scratch
            ${CMAKE_CURRENT_SOURCE_DIR}
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(python_graspwright PROPERTIES
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;GW_EXECUTABLE=$<TARGET_FILE:graspwright>;GW_RESOURCES=${GW_RESOURCES};GW_SHARED_DATA=${GW_SHARED_DATA};${GRASPWRIGHT_SANITIZER_ENV}"
    TIMEOUT 300)
