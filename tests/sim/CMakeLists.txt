gw_add_gtest(test_sim SOURCES test_physics_world.cpp LIBS graspwright::sim)
