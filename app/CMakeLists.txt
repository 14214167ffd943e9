# app/: the graspwright executable, arranged by feature (docs/architecture.md):
#   editing/     the world being edited: Document, its named undo commands, the two documents' histories
#   window/      the main window: panels, the 3D view kept in step, files, recent files
#   database/    the open grasp database: controller, its undo commands, edits, dialogs, Refine All
#   refinement/  refinement of the grasp being edited and of stored grasps
#   study/       the parametric study of the grasp being edited (Grasp > Parametric Study)
#   cli/         the command-line commands (hand, object, quality, db, refine) and the KDL baseline
#   input/       the input devices of a session: samples to undo commands, the Devices panel wiring
#   scripting/   the JavaScript API (app, hand, grasp, object, app.database) and its host
# Everything but main() is a library, so tests drive the same code.
add_library(graspwright_app STATIC
    application.cpp application.h
    attempt.h
    editing/document.cpp editing/document.h editing/document_grasp.cpp editing/refinement_record.cpp editing/refinement_record.h editing/document_hand.cpp
    editing/document_commands.h editing/document_history.cpp editing/document_history.h
    editing/undo_commands.h editing/document_recovery.cpp recovery/recovery.cpp recovery/recovery.h
    window/main_window.cpp window/main_window.h window/main_window_files.cpp window/main_window_scene.cpp
    window/main_window_devices.cpp window/recent_files.cpp window/recent_files.h
    input/device_calibration.cpp input/device_manager.cpp input/device_manager.h input/glove_mapping_dialog.cpp input/glove_mapping_dialog.h
    input/glove_calibration_wizard.cpp input/glove_calibration_wizard.h
    database/database_controller.cpp database/database_controller.h database/database_dialogs.cpp database/database_exchange.cpp
    database/database_edits.cpp database/database_commands.cpp database/database_commands.h
    database/database_recovery.cpp
    database/database_refinement.cpp database/database_refinement.h database/refine_all_controller.cpp
    database/refine_all_controller.h database/similar_grasps.cpp database/similar_grasps.h
    database/database_similar.cpp database/entry_thumbnails.cpp database/entry_thumbnails.h
    database/find_similar_dialog.cpp database/find_similar_dialog.h
    refinement/grasp_refinement.cpp refinement/grasp_refinement.h refinement/refinement_controller.cpp
    refinement/refinement_controller.h study/study_dialog.cpp study/study_dialog.h
    study/store_study.cpp study/store_study.h
    cli/cli_commands.cpp cli/cli_commands.h cli/command_table.cpp cli/command_table.h cli/db_arguments.h cli/db_commands.cpp cli/db_commands.h cli/db_query_command.cpp cli/exchange_commands.cpp cli/exchange_commands.h cli/json_input.cpp cli/refine_command.cpp
    cli/refine_command.h cli/study_command.cpp cli/study_command.h cli/kdl_ik.cpp cli/kdl_ik.h
    scripting/script_api.cpp scripting/script_api.h scripting/script_database_api.cpp
    scripting/script_database_api.h scripting/script_object_api.cpp scripting/script_object_api.h
    scripting/script_grasp_api.cpp scripting/script_study_api.cpp scripting/script_host.cpp scripting/script_host.h
    scripting/script_values.h scripting/script_devices_api.cpp scripting/script_devices_api.h
    scripting/script_recovery_api.cpp scripting/script_recovery_api.h)
set_target_properties(graspwright_app PROPERTIES AUTOMOC ON)
target_include_directories(graspwright_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(graspwright_app PRIVATE GW_VERSION="${PROJECT_VERSION}")
target_link_libraries(graspwright_app
    PUBLIC graspwright::widgets graspwright::scene graspwright::sim graspwright::devices graspwright::model
           graspwright::exchange
           Qt6::Widgets Qt6::Qml ${orocos_kdl_LIBRARIES}
    PRIVATE graspwright_warnings)
target_include_directories(graspwright_app SYSTEM PUBLIC ${orocos_kdl_INCLUDE_DIRS})

add_executable(graspwright main.cpp)
target_link_libraries(graspwright PRIVATE graspwright_app graspwright_warnings)
install(TARGETS graspwright RUNTIME DESTINATION bin)
