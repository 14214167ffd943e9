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

# Batch commands of the model library: hand info / fk / ik and object info.
set(GW_TRIDENT "${GW_RESOURCES}/hands/trident/trident.gwhand.xml")
gw_add_cli_test(cli_hand_info STDOUT "\"actuated\": 7,.*\"fingers\": 3,.*\"joints\": 12,.*\"links\": 13,.*\"mimic\": 1"
    ARGS hand info ${GW_TRIDENT})
gw_add_cli_test(cli_hand_info_sdh_meshes
    STDOUT "\"meshes\": 20,.*\"file\": \"[^\"]*schunk_description/meshes/sdh/palm.stl\""
    NEEDS ${GW_SHARED_DATA}/hands/schunk_sdh/schunk_description/urdf/sdh/sdh_expanded.urdf
    ARGS hand info ${GW_SHARED_DATA}/hands/schunk_sdh/schunk_description/urdf/sdh/sdh_expanded.urdf)
# (no square brackets in these patterns: CMake's lists treat them as grouping)
gw_add_cli_test(cli_hand_fk STDOUT "\"finger\": \"thumb\",.*\"palm\": .\n *0.01617[0-9]*,\n *0,\n *0.22755[0-9]*\n"
    ARGS hand fk ${GW_TRIDENT} --joints ${CMAKE_CURRENT_SOURCE_DIR}/thumb_bent.json)
gw_add_cli_test(cli_hand_ik STDOUT "\"success\": true,.*\"success_rate\": 1"
    ARGS hand ik ${GW_TRIDENT} --targets ${CMAKE_CURRENT_SOURCE_DIR}/pinch_targets.json --repeat 50)
gw_add_cli_test(cli_hand_ik_kdl STDOUT "\"solver\": \"kdl\",.*\"success\": true"
    ARGS hand ik ${GW_TRIDENT} --targets ${CMAKE_CURRENT_SOURCE_DIR}/pinch_targets.json --solver kdl)
gw_add_cli_test(cli_hand_ik_unknown_finger RC 1 STDERR "pinky_targets.json: the hand has no finger 'pinky'\n"
    ARGS hand ik ${GW_TRIDENT} --targets ${CMAKE_CURRENT_SOURCE_DIR}/pinky_targets.json)
gw_add_cli_test(cli_hand_fk_bad_json RC 1 STDERR "broken.json:3:2: object is missing after a comma\n"
    ARGS hand fk ${GW_TRIDENT} --joints ${CMAKE_CURRENT_SOURCE_DIR}/broken.json)
gw_add_cli_test(cli_hand_unknown_command RC 2 STDERR "^graspwright: unknown command 'hand twist'\nUsage:"
    ARGS hand twist ${GW_TRIDENT})
gw_add_cli_test(cli_hand_missing_mesh RC 1
    STDERR "missing_mesh.urdf: link 'base': mesh 'meshes/base.stl' not found; searched: [^\n]*tests/cli/meshes/base.stl\n"
    ARGS hand info ${CMAKE_CURRENT_SOURCE_DIR}/missing_mesh.urdf)
gw_add_cli_test(cli_object_info STDOUT "\"extents\": .\n *0.14,.*\"source\": \"given\",.*\"value\": 0.015"
    ARGS object info ${GW_RESOURCES}/objects/pen/pen.gwobject.xml)
gw_add_cli_test(cli_quality STDOUT "\"epsilonL1\": 0.27592515[0-9]*,.*\"forceClosure\": true,.*\"graspMatrixRank\": 6"
    ARGS quality --contacts ${CMAKE_CURRENT_SOURCE_DIR}/three_contacts.json)
# A number past a double's range: refused with its line and column.
gw_add_cli_test(cli_quality_infinite RC 1 STDERR "infinite_point.json:1:29: illegal number\n$"
    ARGS quality --contacts ${CMAKE_CURRENT_SOURCE_DIR}/infinite_point.json)
gw_add_cli_test(cli_quality_missing RC 2 STDERR "^graspwright: quality needs --contacts C.json\nUsage:" ARGS quality)
if(GRASPWRIGHT_SANITIZE)
    # Debian's liborocos-kdl is built without AddressSanitizer; Eigen buffers its solver allocates in
    # our instrumented code are freed in its uninstrumented destructor, which ASan reports as a bad free.
    set_tests_properties(cli_hand_ik_kdl PROPERTIES DISABLED TRUE)
endif()

# Refinement of a supervised grasp file on the paper's hand and the YCB golf ball (shared data).
set(GW_SDH "${GW_SHARED_DATA}/hands/schunk_sdh/schunk_description/urdf/sdh/sdh_expanded.urdf")
set(GW_GOLF_BALL "${GW_SHARED_DATA}/objects/golf_ball_ycb058/model.urdf")
gw_add_cli_test(cli_refine
    STDOUT "\"quality\": {\n *\"after\": {\n *\"contacts\": 3,.*\"forceClosure\": true,.*\"graspMatrixRank\": 6,\n.*\"before\".*\"validation\": {.*\"directionsHeld\": 6,\n.*\"gravity\": \"six-directions\",\n.*\"passed\": true,.*\"simulatedSeconds\": 11\\.1[0-9]*\n"
    STDERR "^closed: 3 contacts, force closure, epsilon [0-9.]+, rank 6\nposition refinement: .*\nforce refinement: objective -18.0000, residual [0-9.e+-]+\nvalidation: passed \\(6 of 6 directions of gravity held; "
    NEEDS ${GW_SDH} ${GW_GOLF_BALL}
    ARGS refine --hand ${GW_SDH} --object ${GW_GOLF_BALL} --grasp ${CMAKE_CURRENT_SOURCE_DIR}/sdh_golf_ball.gwgrasp.xml
         --out ${CMAKE_CURRENT_BINARY_DIR}/refined.gwgrasp.xml)
# The paper's single lift, on request, says so.
gw_add_cli_test(cli_refine_gravity_down
    STDOUT "\"validation\": {.*\"direction\": \"down\",.*\"directionsHeld\": 1,\n.*\"gravity\": \"down\",\n.*\"passed\": true,"
    STDERR "\nforce refinement: objective -3.0000, residual [0-9.e+-]+\nvalidation: passed \\(gravity down only, the paper's single lift; "
    NEEDS ${GW_SDH} ${GW_GOLF_BALL}
    ARGS refine --hand ${GW_SDH} --object ${GW_GOLF_BALL} --grasp ${CMAKE_CURRENT_SOURCE_DIR}/sdh_golf_ball.gwgrasp.xml
         --gravity down --no-search)
gw_add_cli_test(cli_refine_gravity_unknown RC 2
    STDERR "^graspwright: --gravity expects six or down, not 'sideways'\nUsage:"
    ARGS refine --hand x.urdf --object y.urdf --grasp z.xml --gravity sideways)
# The same grasp as a whole-hand grasp: the thumb holds by force control before the validation.
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/sdh_golf_ball.gwgrasp.xml grasp)
string(REPLACE "type=\"fingertip\"" "type=\"whole-hand\"" grasp "${grasp}")
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/sdh_golf_ball_whole_hand.gwgrasp.xml "${grasp}")
gw_add_cli_test(cli_refine_whole_hand
    STDOUT "\"validation\": {.*\"passed\": true,.*\"wholeHand\": {\n *\"finalSpeed\": [0-9.e-]+,\n *\"finger\": \"sdh_thumb[^\"]*\",\n *\"holds\": true,"
    STDERR "\nforce refinement: [^\n]*\nwhole-hand force control: sdh_thumb[^ ]* [0-9.]+ N of [0-9.]+ N, passive [0-9.]+ N, object held \\([0-9.]+ mm/s\\)\nvalidation: passed"
    NEEDS ${GW_SDH} ${GW_GOLF_BALL}
    ARGS refine --hand ${GW_SDH} --object ${GW_GOLF_BALL} --grasp ${CMAKE_CURRENT_BINARY_DIR}/sdh_golf_ball_whole_hand.gwgrasp.xml)
gw_add_cli_test(cli_refine_not_a_grasp RC 1
    STDERR "^graspwright: [^\n]*tests/cli/invalid.gwworld.xml:3:11: no declaration found for element 'robot'.\n$"
    NEEDS ${GW_SDH} ${GW_GOLF_BALL}
    ARGS refine --hand ${GW_SDH} --object ${GW_GOLF_BALL} --grasp ${CMAKE_CURRENT_SOURCE_DIR}/invalid.gwworld.xml)
gw_add_cli_test(cli_refine_usage RC 2
    STDERR "^graspwright: refine needs --hand HAND, --object OBJ and --grasp GRASP.xml\nUsage:\n  graspwright refine"
    ARGS refine --hand x.urdf)
# The grasp database: the bundled sample, a generated database built up and queried, hostile files.
set(GW_SAMPLE_DB "${GW_RESOURCES}/databases/sample")
gw_add_cli_test(cli_db_check_sample STDOUT "\"ok\": true" ARGS db check ${GW_SAMPLE_DB})
gw_add_cli_test(cli_db_stats_sample STDOUT "\"entries\": 10,.*\"grasps\": 10,.*\"hand\": \"trident\""
    ARGS db stats ${GW_SAMPLE_DB})
gw_add_cli_test(cli_db_query_sample
    STDOUT "\"best\": {.*\"entry\": \"golf_ball\",.*\"hits\": .*\"name\": \"golf_ball\".*\"name\": \"tennis_ball\""
    ARGS db query ${GW_SAMPLE_DB} --object ${GW_RESOURCES}/objects/golf_ball/golf_ball.gwobject.xml -k 2)
gw_add_cli_test(cli_db_query_type STDOUT "\"best\": {.*\"entry\": \"tennis_ball\""
    ARGS db query ${GW_SAMPLE_DB} --object ${GW_RESOURCES}/objects/golf_ball/golf_ball.gwobject.xml --type whole-hand)
# A URDF that cannot hold anything gets no database, and the sentence says what it lacks.
gw_add_cli_test(cli_db_new_hand_without_fingers RC 1
    STDERR "two_joint_arm.urdf: hand 'arm' has no fingers to grasp with: its 2 movable joints form one chain, from 'base' to 'fore', with no palm where two chains branch \\(an arm without a hand, or a single finger, cannot hold an object\\)\n$"
    ARGS db new ${CMAKE_CURRENT_BINARY_DIR}/arm_db --hand ${CMAKE_CURRENT_SOURCE_DIR}/two_joint_arm.urdf)
gw_add_cli_test(cli_db_query_needs_object RC 2 STDERR "^graspwright: db query needs --object OBJ\nUsage:"
    ARGS db query ${GW_SAMPLE_DB})
gw_add_cli_test(cli_db_unknown_command RC 2 STDERR "^graspwright: unknown command 'db shrink'\nUsage:"
    ARGS db shrink ${GW_SAMPLE_DB})
add_test(NAME cli_db_build_and_query
    COMMAND ${CMAKE_COMMAND} -DGRASPWRIGHT=$<TARGET_FILE:graspwright> -DDIR=${CMAKE_CURRENT_BINARY_DIR}/db_sequence
            -DHAND=${GW_TRIDENT} -DOBJECT=${GW_RESOURCES}/objects/pen/pen.gwobject.xml
            -P ${CMAKE_CURRENT_SOURCE_DIR}/db_sequence.cmake)
set_tests_properties(cli_db_build_and_query PROPERTIES ENVIRONMENT_MODIFICATION "DISPLAY=unset:;WAYLAND_DISPLAY=unset:")
# Matching: generic file names, the marker's transferred and refined grasp, descriptors by name.
add_test(NAME cli_db_matching
    COMMAND ${CMAKE_COMMAND} -DGRASPWRIGHT=$<TARGET_FILE:graspwright> -DDIR=${CMAKE_CURRENT_BINARY_DIR}/db_matching
            -DHAND=${GW_TRIDENT} -DSHARED=${GW_SHARED_DATA} -DOBJECTS=${GW_RESOURCES}/objects
            -P ${CMAKE_CURRENT_SOURCE_DIR}/db_matching.cmake)
set_tests_properties(cli_db_matching PROPERTIES ENVIRONMENT_MODIFICATION "DISPLAY=unset:;WAYLAND_DISPLAY=unset:"
    TIMEOUT 600 SKIP_REGULAR_EXPRESSION "skipped: the shared YCB objects")
# db refine on a database of bundled objects: --jobs 2 and --jobs 1 give the same bytes.
add_test(NAME cli_db_refine
    COMMAND ${CMAKE_COMMAND} -DGRASPWRIGHT=$<TARGET_FILE:graspwright> -DDIR=${CMAKE_CURRENT_BINARY_DIR}/db_refine
            -DHAND=${GW_TRIDENT} -DOBJECTS=${GW_RESOURCES}/objects
            -DSEARCH_OBJECT=${GW_SHARED_DATA}/objects/mug_ycb025/model.urdf -DSANITIZED=${GRASPWRIGHT_SANITIZE}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/db_refine.cmake)
set_tests_properties(cli_db_refine PROPERTIES ENVIRONMENT_MODIFICATION "DISPLAY=unset:;WAYLAND_DISPLAY=unset:"
    TIMEOUT 600)
# The Dexter on the long objects: the search's power wrap holds the capsule and the barbell's shaft.
add_test(NAME cli_refine_dexter_wraps
    COMMAND ${CMAKE_COMMAND} -DGRASPWRIGHT=$<TARGET_FILE:graspwright> -DDIR=${CMAKE_CURRENT_BINARY_DIR}/refine_wraps
            -DHAND=${GW_RESOURCES}/hands/dexter/dexter.urdf -DOBJECTS=${GW_RESOURCES}/objects
            -P ${CMAKE_CURRENT_SOURCE_DIR}/refine_wraps.cmake)
set_tests_properties(cli_refine_dexter_wraps PROPERTIES ENVIRONMENT_MODIFICATION "DISPLAY=unset:;WAYLAND_DISPLAY=unset:"
    TIMEOUT 600)
# The unattended path holds: the Panda on the capsule (the search's ranking once crashed in Clp),
# the Dexter on the box (ranked by the weight its fingers can hold).
foreach(pair "panda_capsule|${GW_SHARED_DATA}/hands/panda_gripper_dexurdf/panda_gripper_glb.urdf|capsule"
             "dexter_box|${GW_RESOURCES}/hands/dexter/dexter.urdf|box"
             "r2_tennis_ball|${GW_SHARED_DATA}/hands/r2_hand/r2_description/robots/r2_left_forearm.urdf|tennis_ball")
    string(REPLACE "|" ";" pair "${pair}")
    list(GET pair 0 name)
    list(GET pair 1 hand)
    list(GET pair 2 object)
    add_test(NAME cli_refine_holds_${name}
        COMMAND ${CMAKE_COMMAND} -DGRASPWRIGHT=$<TARGET_FILE:graspwright> -DDIR=${CMAKE_CURRENT_BINARY_DIR}/holds_${name}
                -DHAND=${hand} -DOBJECT=${GW_RESOURCES}/objects/${object}/${object}.gwobject.xml
                -P ${CMAKE_CURRENT_SOURCE_DIR}/refine_holds.cmake)
    set_tests_properties(cli_refine_holds_${name} PROPERTIES
        ENVIRONMENT_MODIFICATION "DISPLAY=unset:;WAYLAND_DISPLAY=unset:" TIMEOUT 600
        SKIP_REGULAR_EXPRESSION "skipped: the shared hands")
endforeach()
# The parametric study of the Dexter's refined wrap of the capsule, from the command line.
add_test(NAME cli_study
    COMMAND ${CMAKE_COMMAND} -DGRASPWRIGHT=$<TARGET_FILE:graspwright> -DDIR=${CMAKE_CURRENT_BINARY_DIR}/study
            -DHAND=${GW_RESOURCES}/hands/dexter/dexter.urdf -DOBJECTS=${GW_RESOURCES}/objects
            -P ${CMAKE_CURRENT_SOURCE_DIR}/study.cmake)
set_tests_properties(cli_study PROPERTIES ENVIRONMENT_MODIFICATION "DISPLAY=unset:;WAYLAND_DISPLAY=unset:"
    TIMEOUT 600)
gw_add_cli_test(cli_db_refine_unknown_entry RC 1
    STDERR "^graspwright: [^\n]*resources/databases/sample/index.xml: the database has no entry 'nope'\n$"
    ARGS db refine ${GW_SAMPLE_DB} --entry nope)

# db check on every file of the hostile set fails cleanly: exit 1, one FILE:LINE:COLUMN: sentence.
set(GW_HOSTILE "${CMAKE_CURRENT_SOURCE_DIR}/db_hostile")
gw_add_cli_test(cli_db_check_external_entity RC 1
    STDERR "external_entity.gwdb.xml:2:20: DOCTYPE declarations are not allowed in Graspwright files.\n$"
    ARGS db check ${GW_HOSTILE}/external_entity.gwdb.xml)
gw_add_cli_test(cli_db_check_billion_laughs RC 1
    STDERR "billion_laughs.gwdb.xml:2:20: DOCTYPE declarations are not allowed in Graspwright files.\n$"
    ARGS db check ${GW_HOSTILE}/billion_laughs.gwdb.xml)
gw_add_cli_test(cli_db_check_truncated RC 1
    STDERR "truncated.gwdb.xml:7:1: input ended before all started tags were ended; last tag started is 'grasp'.\n$"
    ARGS db check ${GW_HOSTILE}/truncated.gwdb.xml)
gw_add_cli_test(cli_db_check_nan RC 1 STDERR "nan.gwdb.xml:6:53: 'NaN' is not a finite number.\n$"
    ARGS db check ${GW_HOSTILE}/nan.gwdb.xml)
gw_add_cli_test(cli_db_check_huge_number RC 1 STDERR "huge_number.gwdb.xml:4:83: '1e400' is not a finite number.\n$"
    ARGS db check ${GW_HOSTILE}/huge_number.gwdb.xml)
# 10,000 nested branches, written at configure time (too big to keep in the source tree)
string(REPEAT "<branch centre=\"1 1 1 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0\" radius=\"0\" entries=\"0\">\n" 10000 GW_DEEP_OPEN)
string(REPEAT "</branch>\n" 10000 GW_DEEP_CLOSE)
file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/deep_nesting.gwdb.xml"
    "<?xml version=\"1.0\"?>\n<database xmlns=\"http://graspwright.org/xml/1\" version=\"1\" hand=\"h\">\n"
    "<metric descriptor=\"extents-d2\" weights=\"1 1 1 4 4 4 4 4 4 4 4 4 4 4 4 4 4 4 4\"/>\n"
    "${GW_DEEP_OPEN}${GW_DEEP_CLOSE}</database>\n")
gw_add_cli_test(cli_db_check_deep_nesting RC 1 STDERR "deep_nesting.gwdb.xml:68:79: branches nest deeper than 64 levels.\n$"
    ARGS db check ${CMAKE_CURRENT_BINARY_DIR}/deep_nesting.gwdb.xml)

# Bounded inputs (docs/file-formats.md, Limits): a URDF 100,000 elements deep as a world's
# environment (as a hand and an object: test_bounded_inputs.cpp), and quality inputs that were
# replaced by defaults or ran for minutes.
string(REPEAT "<visual>" 100000 GW_DEEP_URDF_OPEN)
string(REPEAT "</visual>" 100000 GW_DEEP_URDF_CLOSE)
set(GW_BOUNDED "${CMAKE_CURRENT_BINARY_DIR}/bounded")
file(WRITE "${GW_BOUNDED}/deep.urdf" "<robot name=\"deep\">\n<link name=\"a\">${GW_DEEP_URDF_OPEN}${GW_DEEP_URDF_CLOSE}</link>\n</robot>\n")
file(WRITE "${GW_BOUNDED}/deep_environment.gwworld.xml"
    "<?xml version=\"1.0\"?>\n<world xmlns=\"http://graspwright.org/xml/1\" version=\"1\" name=\"deep\">\n"
    "  <environment name=\"deep\" href=\"deep.urdf\"/>\n</world>\n")
gw_add_cli_test(cli_deep_environment RC 1 STDERR "deep.urdf:2:2048: the XML nests elements deeper than 256 levels."
    ARGS --offscreen --screenshot ${GW_BOUNDED}/deep.png ${GW_BOUNDED}/deep_environment.gwworld.xml)
set(GW_THREE "{\"point\": [0.02, 0, 0], \"normal\": [-1, 0, 0]}, {\"point\": [-0.01, 0.017, 0], \"normal\": [0.5, -0.866, 0]}, {\"point\": [-0.01, -0.017, 0], \"normal\": [0.5, 0.866, 0]}")
foreach(case "coneEdges\": -1e308;coneEdges;a whole number from 3 to 32, not -1e\\+308"
             "coneEdges\": 2.5;coneEdges;a whole number from 3 to 32, not 2.5"
             "coneEdges\": \"8\";coneEdges;a whole number from 3 to 32, not \"8\""
             "friction\": \"x\";friction;a number from 0 to 10, not \"x\""
             "torqueScale\": 0;torqueScale;a number from 1e-06 to 1e\\+06, not 0")
    list(GET case 0 field)
    list(GET case 1 key)
    list(GET case 2 message)
    string(MAKE_C_IDENTIFIER "${field}" name)
    file(WRITE "${GW_BOUNDED}/${name}.json" "{\"contacts\": [${GW_THREE}], \"${field}}\n")
    gw_add_cli_test(cli_quality_bad_${name} RC 1 STDERR "${name}.json: \"${key}\" must be ${message}\n$"
        ARGS quality --contacts ${GW_BOUNDED}/${name}.json)
endforeach()
string(REPEAT "${GW_THREE}, " 33 GW_MANY)
file(WRITE "${GW_BOUNDED}/many.json" "{\"contacts\": [${GW_MANY}${GW_THREE}], \"coneEdges\": 64}\n")
gw_add_cli_test(cli_quality_too_many_contacts RC 1
    STDERR "many.json: 102 contacts are more than the 64 a grasp may have \\(docs/file-formats.md, Limits\\)\n$"
    ARGS quality --contacts ${GW_BOUNDED}/many.json)
string(REPEAT "${GW_THREE}, " 11 GW_SOME)
file(WRITE "${GW_BOUNDED}/wrenches.json" "{\"contacts\": [${GW_SOME}${GW_THREE}], \"coneEdges\": 32}\n")
gw_add_cli_test(cli_quality_too_many_wrenches RC 1
    STDERR "wrenches.json: 36 contacts of 32 cone edges are more than the 384 contact wrenches a quality takes"
    ARGS quality --contacts ${GW_BOUNDED}/wrenches.json)

# Help in the git style, from one table that docs/cli.md agrees with; unknown commands and options
# are exit 2 with the nearest suggested.
add_test(NAME cli_help_table
    COMMAND ${CMAKE_COMMAND} -DGRASPWRIGHT=$<TARGET_FILE:graspwright> -DDOCS=${PROJECT_SOURCE_DIR}/docs/cli.md
            -P ${CMAKE_CURRENT_SOURCE_DIR}/help.cmake)
set_tests_properties(cli_help_table PROPERTIES ENVIRONMENT_MODIFICATION "DISPLAY=unset:;WAYLAND_DISPLAY=unset:")
gw_add_cli_test(cli_unknown_command RC 2
    STDERR "^graspwright: unknown command 'frobnicate'\nRun 'graspwright --help' for the commands.\n$" ARGS frobnicate)
gw_add_cli_test(cli_unknown_command_suggests RC 2 STDERR "^graspwright: unknown command 'stuyd'; did you mean 'study'\\?\n"
    ARGS stuyd --hand h.urdf)
gw_add_cli_test(cli_db_unknown_command_suggests RC 2
    STDERR "^graspwright: unknown command 'db qurey'; did you mean 'db query'\\?\nUsage:\n  graspwright db new DB"
    ARGS db qurey db --object o.urdf)
gw_add_cli_test(cli_unknown_option_suggests RC 2
    STDERR "^graspwright: unknown option '--jbos' for 'refine'; did you mean '--jobs'\\?\nUsage:\n  graspwright refine --hand"
    ARGS refine --hand h.urdf --jbos 2)
gw_add_cli_test(cli_unknown_gui_option_suggests RC 2
    STDERR "^graspwright: Unknown option 'ofscreen'. Did you mean '--offscreen'\\?\nUsage: graspwright" ARGS --ofscreen)
gw_add_cli_test(cli_negative_value_is_no_option RC 1 STDERR "^graspwright: [^\n]*nope.urdf"
    ARGS study --hand nope.urdf --object nope.urdf --grasp nope.xml --palm-offset -3)
gw_add_cli_test(cli_db_query_help
    STDOUT "^Usage:\n  graspwright db query DB --object OBJ .*\n\nThe most similar objects, and their best grasp transferred onto OBJ.\n\n  --object OBJ +the object"
    ARGS db query --help)
gw_add_cli_test(cli_help_group STDOUT "^Usage:\n  graspwright db new DB" ARGS help db)
gw_add_cli_test(cli_help_unknown RC 2 STDERR "^graspwright: unknown command 'frob'\n" ARGS help frob)
