gw_add_gtest(test_sim SOURCES test_epsilon.cpp test_force_optimization.cpp test_grasp_quality.cpp
    test_physics_closed_forms.cpp test_refinement.cpp test_collision_shapes.cpp test_study.cpp
    LIBS graspwright::sim PkgConfig::QHULL_R PkgConfig::BULLET)
# test_collision_shapes reads the simulation's own shape builder, which is not public API.
target_include_directories(test_sim PRIVATE ${PROJECT_SOURCE_DIR}/sim/src)
