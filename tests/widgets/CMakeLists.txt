gw_add_qtest(test_joint_panel SOURCES test_joint_panel.cpp LIBS graspwright::widgets)
gw_add_qtest(test_viewport SOURCES test_viewport.cpp LIBS graspwright::widgets)
gw_add_qtest(test_viewport_onscreen SOURCES test_viewport.cpp LIBS graspwright::widgets ONSCREEN)
find_package(Qt6 6.4 REQUIRED COMPONENTS Charts) # the panel's plots are inspected through Qt Charts
gw_add_qtest(test_refinement_panel SOURCES test_refinement_panel.cpp LIBS graspwright::widgets Qt6::Charts)
