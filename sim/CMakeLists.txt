# sim/: Bullet (double precision) physics for refinement, validation and the parametric study; grasp
# quality with qhull's reentrant library and COIN-OR Clp.
# Depends on model; never on scene, Qt Widgets or app.
add_library(graspwright_sim STATIC
    src/allocator.cpp
    src/collision_shapes.cpp
    src/convex_hull.cpp
    src/distance.cpp
    src/epsilon.cpp
    src/force_control.cpp
    src/force_optimization.cpp
    src/grasp_closing.cpp
    src/grasp_quality.cpp
    src/grasp_search.cpp
    src/grasp_simulation.cpp
    src/incremental_hull.cpp
    src/link_inertia.cpp
    src/physics_world.cpp
    src/refinement.cpp
    src/study.cpp
    src/study_record.cpp
    src/validation.cpp)
add_library(graspwright::sim ALIAS graspwright_sim)
target_include_directories(graspwright_sim PUBLIC include PRIVATE src)
target_link_libraries(graspwright_sim
    PUBLIC graspwright::model
    PRIVATE graspwright_warnings PkgConfig::BULLET PkgConfig::QHULL_R PkgConfig::CLP)
