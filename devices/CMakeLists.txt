# devices/: input device drivers (the SpaceNavigator through spacenavd and over hidapi, the P5 glove
# over hidapi, the Polhemus tracker and the CyberGlove over serial ports), recording and replay, and
# the mapping of their samples to poses and joints. Each device reads on its own thread. Depends on
# model; never on Qt, widgets or scene.
find_package(Threads REQUIRED)
add_library(graspwright_devices STATIC
    src/cyberglove.cpp
    src/device_factory.cpp
    src/hid_devices.cpp
    src/hid_enumeration.cpp
    src/input_device.cpp
    src/mapping.cpp
    src/polhemus.cpp
    src/recording.cpp
    src/serial_device.cpp
    src/serial_port.cpp
    src/six_dof.cpp
    src/space_navigator.cpp)
add_library(graspwright::devices ALIAS graspwright_devices)
target_include_directories(graspwright_devices PUBLIC include PRIVATE src)
target_link_libraries(graspwright_devices
    PUBLIC graspwright::model
    PRIVATE graspwright_warnings PkgConfig::HIDAPI PkgConfig::SPNAV Threads::Threads)
