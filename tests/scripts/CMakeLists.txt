# Scripted GUI tests: each tests/scripts/*.js runs through `graspwright --offscreen --script` on the
# bundled sample, with no display. A script fails by throwing (exit 1) or by app.quit(nonzero).
file(GLOB GW_SCRIPT_TESTS CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/test_*.js")
list(REMOVE_ITEM GW_SCRIPT_TESTS "${CMAKE_CURRENT_SOURCE_DIR}/test_refine.js")
# Refinement on the paper's hand and a real object, from the shared data beside the project.
gw_add_cli_test(script_test_refine STDOUT "ok\n" NEEDS ${GW_SHARED_DATA}/hands/schunk_sdh
    ARGS --offscreen --script ${CMAKE_CURRENT_SOURCE_DIR}/test_refine.js
         ${CMAKE_CURRENT_SOURCE_DIR}/worlds/sdh_golf_ball.gwworld.xml)
foreach(script ${GW_SCRIPT_TESTS})
    get_filename_component(name "${script}" NAME_WE)
    gw_add_cli_test(script_${name} STDOUT "ok\n"
        ARGS --offscreen --script ${script} ${GW_RESOURCES}/samples/pen_grasp.gwworld.xml)
endforeach()

# An object description named before the hand on the command line stays an object; a URDF with no
# finger (articulated or not) is an object.
gw_add_cli_test(script_objects_before_the_hand STDOUT "ok\n"
    ARGS --offscreen --script ${CMAKE_CURRENT_SOURCE_DIR}/objects_before_the_hand.js
         ${GW_RESOURCES}/objects/mug/mug.gwobject.xml ${GW_RESOURCES}/hands/trident/trident.urdf)

gw_add_cli_test(script_object_urdf_alone STDOUT "ok\n"
    ARGS --offscreen --script ${CMAKE_CURRENT_SOURCE_DIR}/object_urdf_alone.js ${GW_RESOURCES}/objects/mug/mug.urdf)
gw_add_cli_test(script_articulated_object_alone STDOUT "ok\n"
    ARGS --offscreen --script ${CMAKE_CURRENT_SOURCE_DIR}/articulated_object_alone.js
         ${GW_RESOURCES}/objects/scissors/scissors.urdf)

# Scripts that must fail, with the exact report a user sees.
gw_add_cli_test(script_syntax_error RC 1
    STDERR "^[^\n]*bad/syntax_error.js:4: SyntaxError: Expected token `\\)'\n$"
    ARGS --offscreen --script ${CMAKE_CURRENT_SOURCE_DIR}/bad/syntax_error.js)
gw_add_cli_test(script_uncaught_error RC 1
    STDERR "^[^\n]*bad/uncaught_error.js:3: RangeError: hand.setJoint: the hand has no actuated joint 'elbow'; its joints are knuckle, finger_1_proximal_joint"
    ARGS --offscreen --script ${CMAKE_CURRENT_SOURCE_DIR}/bad/uncaught_error.js ${GW_RESOURCES}/samples/pen_grasp.gwworld.xml)
gw_add_cli_test(script_quit_code RC 3 STDOUT "^before\n$"
    ARGS --offscreen --script ${CMAKE_CURRENT_SOURCE_DIR}/bad/quit_three.js)
gw_add_cli_test(script_missing RC 1 STDERR "^graspwright: /nonexistent/x.js: no such script\n$"
    ARGS --offscreen --script /nonexistent/x.js)

# The database browser: the supervisor's story on the bundled sample, and a database that does not load.
if(EXISTS ${GW_RESOURCES}/databases/sample)
    gw_add_cli_test(script_database_story STDOUT "ok\n"
        ARGS --offscreen --script ${CMAKE_CURRENT_SOURCE_DIR}/database_story.js
             ${GW_RESOURCES}/samples/pen_grasp.gwworld.xml ${GW_RESOURCES}/databases/sample)
    gw_add_cli_test(script_database_exchange STDOUT "ok\n"
        ARGS --offscreen --script ${CMAKE_CURRENT_SOURCE_DIR}/database_exchange.js
             ${GW_RESOURCES}/samples/pen_grasp.gwworld.xml ${GW_RESOURCES}/databases/sample)
    # The world and the database: two documents, two histories.
    gw_add_cli_test(script_database_history STDOUT "ok\n"
        ARGS --offscreen --script ${CMAKE_CURRENT_SOURCE_DIR}/database_history.js
             ${GW_RESOURCES}/samples/pen_grasp.gwworld.xml ${GW_RESOURCES}/databases/sample)
endif()
gw_add_cli_test(gui_malformed_database RC 1
    STDERR "^graspwright: [^\n]*bad/malformed.gwdb.xml:3:[0-9]+: missing required attribute 'hand'.\n$"
    ARGS --offscreen --screenshot malformed.png ${CMAKE_CURRENT_SOURCE_DIR}/bad/malformed.gwdb.xml)

# Devices: a glove recording replayed as a device from the command line (--device replay:FILE).
gw_add_cli_test(script_devices_replay STDOUT "ok\n"
    ARGS --offscreen --device replay:${CMAKE_CURRENT_SOURCE_DIR}/recordings/glove_close.gwrec
         --script ${CMAKE_CURRENT_SOURCE_DIR}/devices_replay.js ${GW_RESOURCES}/samples/pen_grasp.gwworld.xml)
gw_add_cli_test(gui_unknown_device RC 2
    STDERR "^graspwright: --device theremin: unknown device 'theremin' \\(give spacenav, spacenav-hid, p5, polhemus:/dev/ttyX, cyberglove:/dev/ttyX or replay:FILE\\)\n$"
    ARGS --offscreen --device theremin ${GW_RESOURCES}/samples/pen_grasp.gwworld.xml)
