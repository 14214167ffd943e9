add_library(graspwright_device_emulators STATIC ${CMAKE_CURRENT_SOURCE_DIR}/../support/device_emulators.cpp)
target_include_directories(graspwright_device_emulators PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/../support)
target_link_libraries(graspwright_device_emulators PUBLIC graspwright::devices PRIVATE graspwright_warnings)

gw_add_gtest(test_devices SOURCES test_devices.cpp test_device_parsers.cpp LIBS graspwright::devices)
# The real spacenavd and emulated devices on pseudo-terminals: one spacenavd at a time.
gw_add_gtest(test_device_streams SOURCES test_device_streams.cpp LIBS graspwright_device_emulators
    PROPERTIES RESOURCE_LOCK spacenavd)
