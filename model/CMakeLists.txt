# model/: plain C++ with Eigen. Kinematics, hands, objects, worlds, URDF + mesh loading, the XML
# language. It links Eigen, urdfdom, assimp and Xerces-C only: no Qt, no OSG, no Bullet.

# The schema is compiled in, so a program that links model alone validates like the application.
set(GW_SCHEMA "${PROJECT_SOURCE_DIR}/resources/schema/graspwright.xsd")
set(GW_SCHEMA_CPP "${CMAKE_CURRENT_BINARY_DIR}/schema_data.cpp")
add_custom_command(
    OUTPUT "${GW_SCHEMA_CPP}"
    COMMAND ${CMAKE_COMMAND} -DINPUT=${GW_SCHEMA} -DOUTPUT=${GW_SCHEMA_CPP}
            -P "${PROJECT_SOURCE_DIR}/cmake/EmbedText.cmake"
    DEPENDS "${GW_SCHEMA}" "${PROJECT_SOURCE_DIR}/cmake/EmbedText.cmake"
    COMMENT "Embedding the Graspwright XML schema")

add_library(graspwright_model STATIC
    src/grasp/alignment.cpp
    src/core/atomic_file.cpp
    src/database/database.cpp
    src/database/database_bulk.cpp
    src/database/database_cache.cpp
    src/database/database_check.cpp
    src/database/database_edits.cpp
    src/database/database_generator.cpp
    src/database/database_journal.cpp
    src/database/database_names.cpp
    src/database/database_query.cpp
    src/database/database_read.cpp
    src/database/database_tree.cpp
    src/database/database_write.cpp
    src/matching/descriptor.cpp
    src/database/entry_binary.cpp
    src/database/entry_names.cpp
    src/database/grasp_library.cpp
    src/database/entry_object.cpp
    src/matching/shape_descriptor.cpp
    src/grasp/enclosure.cpp
    src/core/errors.cpp
    src/grasp/grasp_algorithm.cpp
    src/grasp/grasp_template.cpp
    src/grasp/grasp_transfer.cpp
    src/grasp/grasp_xml.cpp
    src/bodies/finger_joints.cpp
    src/bodies/hand.cpp
    src/bodies/hand_file.cpp
    src/kinematics/kinematic_model.cpp
    src/kinematics/inverse_kinematics.cpp
    src/kinematics/jacobian.cpp
    src/kinematics/kinematics.cpp
    src/kinematics/link_bounds.cpp
    src/geometry/mesh.cpp
    src/geometry/mesh_topology.cpp
    src/bodies/mount.cpp
    src/bodies/object.cpp
    src/bodies/object_file.cpp
    src/io/package_path.cpp
    src/bodies/parametric_shape.cpp
    src/kinematics/pose.cpp
    src/io/urdf_import.cpp
    src/io/urdf_numbers.cpp
    src/bodies/world.cpp
    src/bodies/world_file.cpp
    src/io/xml_depth.cpp
    src/io/xml_reader.cpp
    src/io/xml_writer.cpp
    "${GW_SCHEMA_CPP}")
add_library(graspwright::model ALIAS graspwright_model)
include(GNUInstallDirs)
target_include_directories(graspwright_model
    PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/graspwright>
    PRIVATE src)
target_link_libraries(graspwright_model
    PUBLIC Eigen3::Eigen
    PRIVATE $<BUILD_INTERFACE:graspwright_warnings> PkgConfig::URDFDOM assimp::assimp XercesC::XercesC)
set_target_properties(graspwright_model PROPERTIES POSITION_INDEPENDENT_CODE ON EXPORT_NAME model)
target_compile_features(graspwright_model PUBLIC cxx_std_20)

# Installed for robot programs (docs/library.md): the library, its public headers under
# include/graspwright/model/, and the CMake package that find_package(Graspwright) reads, whose
# Graspwright::model brings Eigen, urdfdom, assimp and Xerces-C and nothing of Qt, OSG or Bullet.
include(CMakePackageConfigHelpers)
install(TARGETS graspwright_model EXPORT GraspwrightTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/model DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/graspwright)
install(EXPORT GraspwrightTargets NAMESPACE Graspwright:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/Graspwright)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/GraspwrightConfig.cmake.in
    ${CMAKE_CURRENT_BINARY_DIR}/GraspwrightConfig.cmake INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/Graspwright)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/GraspwrightConfigVersion.cmake
    COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/GraspwrightConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/GraspwrightConfigVersion.cmake
    DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/Graspwright)

# The grasp formats other tools exchange (docs/file-formats.md): MoveIt's YAML (yaml-cpp reads it),
# Simox's XML, DexGraspBench's NumPy pickles and ACRONYM's HDF5. A library of its own, so that
# Graspwright::model stays with Eigen, urdfdom, assimp and Xerces-C.
find_package(yaml-cpp REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C)
add_library(graspwright_exchange STATIC
    src/exchange/acronym_hdf5.cpp
    src/exchange/dexgraspbench_npy.cpp
    src/exchange/exchange.cpp
    src/exchange/moveit_yaml.cpp
    src/exchange/pickle.cpp
    src/exchange/pickle_writer.cpp
    src/exchange/simox_xml.cpp)
add_library(graspwright::exchange ALIAS graspwright_exchange)
target_include_directories(graspwright_exchange PRIVATE src)
target_link_libraries(graspwright_exchange
    PUBLIC graspwright_model
    PRIVATE graspwright_warnings yaml-cpp hdf5::hdf5)
set_target_properties(graspwright_exchange PROPERTIES POSITION_INDEPENDENT_CODE ON)
