gw_add_gtest(test_devices SOURCES test_devices.cpp LIBS graspwright::devices)
