# scene/: OpenSceneGraph. World -> scene graph, link transform sync, camera, and rendering into a
# framebuffer object, on screen (a QOpenGLWidget's FBO) or headless (an EGL surfaceless context).
# Depends on model; never on sim, Qt Widgets or app.
add_library(graspwright_scene STATIC
    src/body_nodes.cpp
    src/egl_context.cpp
    src/gl_framebuffer.cpp
    src/image.cpp
    src/offscreen_renderer.cpp
    src/overlays.cpp
    src/scene_view.cpp)
add_library(graspwright::scene ALIAS graspwright_scene)
target_include_directories(graspwright_scene PUBLIC include PRIVATE src)
target_link_libraries(graspwright_scene
    PUBLIC graspwright::model
    PRIVATE graspwright_warnings graspwright_osg OpenGL::OpenGL OpenGL::EGL)
set_target_properties(graspwright_scene PROPERTIES POSITION_INDEPENDENT_CODE ON)
