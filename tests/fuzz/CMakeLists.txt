# libFuzzer targets (docs/testing.md, "Fuzzing"): built only in a fuzzing build of their own
# (scripts/fuzz.sh: clang, -DGRASPWRIGHT_FUZZ=ON), which compiles model/ with AddressSanitizer,
# UndefinedBehaviorSanitizer and libFuzzer's coverage. Each target's seed corpus is in corpus/NAME.
set(GW_FUZZ_TARGETS fuzz_xml_documents fuzz_database fuzz_urdf fuzz_mesh fuzz_exchange fuzz_library fuzz_devices)
foreach(target ${GW_FUZZ_TARGETS})
    add_executable(${target} ${target}.cpp fuzz_support.h)
    target_link_libraries(${target} PRIVATE graspwright::exchange graspwright::model)
    target_compile_definitions(${target} PRIVATE
        GW_TRIDENT="${PROJECT_SOURCE_DIR}/resources/hands/trident/trident.gwhand.xml")
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
target_link_libraries(fuzz_devices PRIVATE graspwright::devices)

# The batch commands' JSON inputs: the app's json_input.cpp alone, with Qt Core (not instrumented).
add_executable(fuzz_json_inputs fuzz_json_inputs.cpp fuzz_support.h ${PROJECT_SOURCE_DIR}/app/cli/json_input.cpp)
target_include_directories(fuzz_json_inputs PRIVATE ${PROJECT_SOURCE_DIR}/app ${PROJECT_SOURCE_DIR}/sim/include)
target_link_libraries(fuzz_json_inputs PRIVATE graspwright::model Qt6::Core)
target_link_options(fuzz_json_inputs PRIVATE -fsanitize=fuzzer)

