gw_add_gtest(test_model
    SOURCES test_alignment.cpp test_bounded_inputs.cpp test_database.cpp test_database_search.cpp test_database_undo.cpp test_database_journal.cpp test_staged_commit.cpp test_doc_examples.cpp test_enclosure.cpp test_grasp_template.cpp test_grasp_transfer.cpp test_grasp_xml.cpp test_grasp_library.cpp test_shape_descriptor.cpp test_fk_crosscheck.cpp test_mesh_formats.cpp test_mesh_topology.cpp test_hand.cpp test_jacobian_ik.cpp test_object.cpp test_kinematics.cpp test_urdf_import.cpp test_world.cpp test_xml.cpp
    LIBS graspwright::model graspwright_test_shapes PkgConfig::URDFDOM)

gw_add_gtest(test_exchange SOURCES test_exchange.cpp LIBS graspwright::exchange)
