# Offscreen rendering needs no display: run these with DISPLAY unset, as a headless machine would.
gw_add_gtest(test_scene
    SOURCES test_offscreen_render.cpp
    LIBS graspwright::scene
    PROPERTIES ENVIRONMENT_MODIFICATION "DISPLAY=unset:;WAYLAND_DISPLAY=unset:")
