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
    src/alignment.cpp
    src/atomic_file.cpp
    src/database.cpp
    src/database_bulk.cpp
    src/database_generator.cpp
    src/database_io.cpp
    src/database_names.cpp
    src/database_query.cpp
    src/database_tree.cpp
    src/descriptor.cpp
    src/entry_names.cpp
    src/shape_descriptor.cpp
    src/enclosure.cpp
    src/errors.cpp
    src/grasp_algorithm.cpp
    src/grasp_template.cpp
    src/grasp_transfer.cpp
    src/grasp_xml.cpp
    src/finger_joints.cpp
    src/hand.cpp
    src/kinematic_model.cpp
    src/inverse_kinematics.cpp
    src/jacobian.cpp
    src/kinematics.cpp
    src/mesh.cpp
    src/mesh_topology.cpp
    src/mount.cpp
    src/object.cpp
    src/package_path.cpp
    src/parametric_shape.cpp
    src/pose.cpp
    src/urdf_import.cpp
    src/world.cpp
    src/xml_reader.cpp
    src/xml_writer.cpp
    "${GW_SCHEMA_CPP}")
add_library(graspwright::model ALIAS graspwright_model)
target_include_directories(graspwright_model PUBLIC include PRIVATE src)
target_link_libraries(graspwright_model
    PUBLIC Eigen3::Eigen
    PRIVATE graspwright_warnings PkgConfig::URDFDOM assimp::assimp XercesC::XercesC)
set_target_properties(graspwright_model PROPERTIES POSITION_INDEPENDENT_CODE ON)
