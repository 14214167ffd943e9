gw_add_qtest(test_joint_panel SOURCES test_joint_panel.cpp LIBS graspwright::widgets)
gw_add_qtest(test_viewport SOURCES test_viewport.cpp LIBS graspwright::widgets)
gw_add_qtest(test_viewport_onscreen SOURCES test_viewport.cpp LIBS graspwright::widgets ONSCREEN)
