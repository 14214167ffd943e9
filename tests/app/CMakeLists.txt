gw_add_qtest(test_main_window SOURCES test_main_window.cpp LIBS graspwright_app)
gw_add_qtest(test_command_line SOURCES test_command_line.cpp LIBS graspwright_app)
target_compile_definitions(test_command_line PRIVATE GW_TEST_VERSION="${PROJECT_VERSION}")
gw_add_qtest(test_grasp_editing SOURCES test_grasp_editing.cpp LIBS graspwright_app)
