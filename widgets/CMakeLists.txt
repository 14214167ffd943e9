# widgets/: the Qt widgets of the editor. They may use every library below; they know nothing of the
# app's Document or undo stack: they show state they are given and emit what the user edited.
# Qt Charts draws the Refinement panel's plots; it stays private to this library (src/ only).
find_package(Qt6 6.4 REQUIRED COMPONENTS Charts)
add_library(graspwright_widgets STATIC
    include/widgets/database/database_browser.h
    include/widgets/database/database_model.h
    include/widgets/panels/device_panel.h
    include/widgets/panels/joint_panel.h
    include/widgets/panels/object_panel.h
    include/widgets/panels/pose_panels.h
    include/widgets/refinement/refinement_panel.h
    include/widgets/refinement/study_grid_view.h
    include/widgets/viewport/viewport.h
    src/database/database_browser.cpp
    src/database/database_model.cpp
    src/panels/device_panel.cpp
    src/viewport/gl_surface.cpp
    src/viewport/gl_surface.h
    src/viewport/gl_window_surface.cpp
    src/viewport/gl_window_surface.h
    src/viewport/image_surface.cpp
    src/viewport/image_surface.h
    src/panels/joint_panel.cpp
    src/panels/object_panel.cpp
    src/panels/pose_panels.cpp
    src/refinement/refinement_panel.cpp
    src/refinement/validation_charts.cpp
    src/refinement/validation_charts.h
    src/refinement/study_grid_view.cpp
    src/viewport/viewport.cpp)
add_library(graspwright::widgets ALIAS graspwright_widgets)
set_target_properties(graspwright_widgets PROPERTIES AUTOMOC ON)
target_include_directories(graspwright_widgets PUBLIC include PRIVATE src)
target_link_libraries(graspwright_widgets
    PUBLIC graspwright::model graspwright::scene Qt6::Widgets Qt6::OpenGLWidgets
    PRIVATE Qt6::Charts graspwright_warnings)
