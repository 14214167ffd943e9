# The nine libraries of the design card, each behind one imported or INTERFACE target, so that every
# layer links exactly what it may use (see DESIGN.md, "Layers").
find_package(PkgConfig REQUIRED)

# model/: Eigen, urdfdom, assimp, Xerces-C
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(assimp REQUIRED)
find_package(XercesC REQUIRED)
pkg_check_modules(URDFDOM REQUIRED IMPORTED_TARGET urdfdom)

# sim/: Bullet in double precision (find_package(Bullet) would give the float build)
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64)
# Grasp quality: qhull's reentrant library (libqhull_r; the non-reentrant one's pointer layout is what
# crashes GraspIt! on Debian 12) and the COIN-OR Clp linear programming solver.
pkg_check_modules(QHULL_R REQUIRED IMPORTED_TARGET qhull_r)
pkg_check_modules(CLP REQUIRED IMPORTED_TARGET clp)

# scene/: OpenSceneGraph gives variables, not targets: wrap them
find_package(OpenGL REQUIRED COMPONENTS OpenGL EGL)
find_package(OpenSceneGraph 3.6 REQUIRED COMPONENTS osgDB osgGA osgUtil osgViewer osgManipulator osgText)
add_library(graspwright_osg INTERFACE)
target_include_directories(graspwright_osg SYSTEM INTERFACE ${OPENSCENEGRAPH_INCLUDE_DIRS})
target_link_libraries(graspwright_osg INTERFACE ${OPENSCENEGRAPH_LIBRARIES})

# devices/: hidapi over hidraw, libspnav
pkg_check_modules(HIDAPI REQUIRED IMPORTED_TARGET hidapi-hidraw)
pkg_check_modules(SPNAV REQUIRED IMPORTED_TARGET spnav)

# app/ and the benchmarks: Orocos KDL, the side-by-side IK baseline (never the default solver)
find_package(orocos_kdl REQUIRED)

# The database benchmark's upper bound: nanoflann's in-memory KD-tree (header-only, tests only)
find_path(NANOFLANN_INCLUDE_DIR nanoflann.hpp REQUIRED)
find_path(HNSWLIB_INCLUDE_DIR hnswlib/hnswlib.h REQUIRED) # the approximate upper bound of bench_database

# widgets/ and app/: Qt 6
find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Widgets OpenGL OpenGLWidgets Qml Test)
