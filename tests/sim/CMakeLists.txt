gw_add_gtest(test_sim SOURCES test_epsilon.cpp test_force_optimization.cpp test_grasp_quality.cpp test_physics_world.cpp
    test_physics_closed_forms.cpp test_refinement.cpp
    LIBS graspwright::sim PkgConfig::QHULL_R)
