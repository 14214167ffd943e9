# app/: the graspwright executable. Document (+ undo stack), main window, actions, command line,
# JavaScript API and offscreen mode. Everything but main() is a library, so tests drive the same code.
add_library(graspwright_app STATIC
    application.cpp application.h
    attempt.h
    cli_commands.cpp cli_commands.h
    database_commands.cpp database_commands.h
    database_controller.cpp database_controller.h database_dialogs.cpp database_edits.cpp
    database_refinement.cpp database_refinement.h
    db_commands.cpp db_commands.h
    document.cpp document.h document_grasp.cpp document_hand.cpp document_history.cpp document_history.h
    grasp_refinement.cpp grasp_refinement.h
    kdl_ik.cpp kdl_ik.h
    main_window.cpp main_window.h main_window_files.cpp main_window_scene.cpp
    refine_all_controller.cpp refine_all_controller.h
    refine_command.cpp refine_command.h
    refinement_controller.cpp refinement_controller.h
    script_api.cpp script_api.h script_grasp_api.cpp
    script_database_api.cpp script_database_api.h
    script_object_api.cpp script_object_api.h
    recent_files.cpp recent_files.h
    script_host.cpp script_host.h
    undo_commands.h)
set_target_properties(graspwright_app PROPERTIES AUTOMOC ON)
target_include_directories(graspwright_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(graspwright_app PRIVATE GW_VERSION="${PROJECT_VERSION}")
target_link_libraries(graspwright_app
    PUBLIC graspwright::widgets graspwright::scene graspwright::sim graspwright::devices graspwright::model
           Qt6::Widgets Qt6::Qml ${orocos_kdl_LIBRARIES}
    PRIVATE graspwright_warnings)
target_include_directories(graspwright_app SYSTEM PUBLIC ${orocos_kdl_INCLUDE_DIRS})

add_executable(graspwright main.cpp)
target_link_libraries(graspwright PRIVATE graspwright_app graspwright_warnings)
install(TARGETS graspwright RUNTIME DESTINATION bin)
