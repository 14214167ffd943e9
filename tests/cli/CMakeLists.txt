# The executable as a user runs it: exit codes, messages, and files written.
gw_add_cli_test(cli_version STDOUT "^graspwright ${PROJECT_VERSION}\n$" ARGS --version)
gw_add_cli_test(cli_help STDOUT "--offscreen.*--script.*--screenshot.*--size" ARGS --help)
gw_add_cli_test(cli_unknown_option RC 2 STDERR "^graspwright: Unknown option 'frobnicate'.\nUsage: graspwright"
    ARGS --frobnicate)
gw_add_cli_test(cli_bad_size RC 2 STDERR "--size expects WIDTHxHEIGHT" ARGS --offscreen --size 12)
gw_add_cli_test(cli_missing_file RC 1 STDERR "^graspwright: /nonexistent/world.gwworld.xml: no such file\n$"
    ARGS --offscreen /nonexistent/world.gwworld.xml)
gw_add_cli_test(cli_no_display RC 1 STDERR "no display to open a window on \\(DISPLAY is not set\\); use --offscreen"
    ARGS ${GW_SAMPLE})
gw_add_cli_test(cli_offscreen_screenshot FILE ${CMAKE_CURRENT_BINARY_DIR}/offscreen.png
    ARGS --offscreen --size 960x600 --screenshot ${CMAKE_CURRENT_BINARY_DIR}/offscreen.png ${GW_SAMPLE})
gw_add_cli_test(cli_invalid_world RC 1
    STDERR "graspwright: .*invalid.gwworld.xml:3:11: no declaration found for element 'robot'.\n"
    ARGS --offscreen --screenshot unused.png ${CMAKE_CURRENT_SOURCE_DIR}/invalid.gwworld.xml)
