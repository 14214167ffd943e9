# The Debian package (cmake/GraspwrightPackage.cmake): built by cpack, its contents listed and checked.
add_test(NAME package_debian
    COMMAND ${CMAKE_COMMAND} -DBUILD=${PROJECT_BINARY_DIR} -DDIR=${CMAKE_CURRENT_BINARY_DIR}/package
            -P ${CMAKE_CURRENT_SOURCE_DIR}/package.cmake)
set_tests_properties(package_debian PROPERTIES ENVIRONMENT_MODIFICATION "DISPLAY=unset:;WAYLAND_DISPLAY=unset:"
    TIMEOUT 600 RUN_SERIAL TRUE)
