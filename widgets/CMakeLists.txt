# widgets/: the Qt widgets of the editor. They may use every library below; they know nothing of the
# app's Document or undo stack: they show state they are given and emit what the user edited.
# Qt Charts draws the Refinement panel's plots; it stays private to this library (src/ only).
find_package(Qt6 6.4 REQUIRED COMPONENTS Charts)
add_library(graspwright_widgets STATIC
    include/widgets/database_browser.h
    include/widgets/database_model.h
    include/widgets/device_panel.h
    include/widgets/joint_panel.h
    include/widgets/object_panel.h
    include/widgets/pose_panels.h
    include/widgets/refinement_panel.h
    include/widgets/study_grid_view.h
    include/widgets/viewport.h
    src/database_browser.cpp
    src/database_model.cpp
    src/device_panel.cpp
    src/gl_surface.cpp
    src/gl_surface.h
    src/gl_window_surface.cpp
    src/gl_window_surface.h
    src/image_surface.cpp
    src/image_surface.h
    src/joint_panel.cpp
    src/object_panel.cpp
    src/pose_panels.cpp
    src/refinement_panel.cpp
    src/validation_charts.cpp
    src/validation_charts.h
    src/study_grid_view.cpp
    src/viewport.cpp)
add_library(graspwright::widgets ALIAS graspwright_widgets)
set_target_properties(graspwright_widgets PROPERTIES AUTOMOC ON)
target_include_directories(graspwright_widgets PUBLIC include PRIVATE src)
target_link_libraries(graspwright_widgets
    PUBLIC graspwright::model graspwright::scene Qt6::Widgets Qt6::OpenGLWidgets
    PRIVATE Qt6::Charts graspwright_warnings)
