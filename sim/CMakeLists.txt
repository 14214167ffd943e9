# sim/: Bullet (double precision) physics for refinement, validation and the parametric study; grasp
# quality with qhull's reentrant library and COIN-OR Clp.
# Depends on model; never on scene, Qt Widgets or app.
add_library(graspwright_sim STATIC
    src/physics/allocator.cpp
    src/physics/collision_shapes.cpp
    src/quality/convex_hull.cpp
    src/physics/distance.cpp
    src/quality/epsilon.cpp
    src/physics/force_control.cpp
    src/quality/force_optimization.cpp
    src/physics/grasp_closing.cpp
    src/quality/grasp_quality.cpp
    src/refinement/grasp_search.cpp
    src/refinement/search_geometry.cpp
    src/refinement/search_geometry.h
    src/physics/grasp_simulation.cpp
    src/physics/touch_sensors.cpp
    src/quality/incremental_hull.cpp
    src/physics/link_inertia.cpp
    src/refinement/refinement.cpp
    src/study/study.cpp
    src/study/study_record.cpp
    src/validation/finger_pressing.cpp
    src/validation/validation.cpp)
add_library(graspwright::sim ALIAS graspwright_sim)
target_include_directories(graspwright_sim PUBLIC include PRIVATE src)
target_link_libraries(graspwright_sim
    PUBLIC graspwright::model
    PRIVATE graspwright_warnings PkgConfig::BULLET PkgConfig::QHULL_R PkgConfig::CLP)
