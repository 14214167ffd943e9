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
