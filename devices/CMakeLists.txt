# devices/: input device drivers (SpaceNavigator over libspnav, HID devices over hidapi; gloves and
# trackers to come) and the mapping of their motion to poses. Depends on model; never on widgets or scene.
add_library(graspwright_devices STATIC
    src/hid_enumeration.cpp
    src/six_dof.cpp
    src/space_navigator.cpp)
add_library(graspwright::devices ALIAS graspwright_devices)
target_include_directories(graspwright_devices PUBLIC include PRIVATE src)
target_link_libraries(graspwright_devices
    PUBLIC graspwright::model
    PRIVATE graspwright_warnings PkgConfig::HIDAPI PkgConfig::SPNAV)
