# Benchmarks: each measures Graspwright against a baseline in the same process and prints ratios.
# ctest runs them once in --quick mode so that they keep building and running; times are never
# asserted (these machines are shared and noisy). Full figures:
#   build/tests/benchmarks/bench_kinematics
add_executable(bench_kinematics bench_kinematics.cpp)
target_link_libraries(bench_kinematics PRIVATE graspwright_app graspwright_test_paths graspwright_warnings)
add_test(NAME bench_kinematics_quick COMMAND bench_kinematics --quick)

#   xvfb-run -a -s "-screen 0 1280x1024x24" build/tests/benchmarks/bench_viewport
add_executable(bench_viewport bench_viewport.cpp)
target_link_libraries(bench_viewport PRIVATE graspwright_app graspwright_test_paths graspwright_warnings)
add_test(NAME bench_viewport_quick COMMAND bench_viewport --quick)
set_tests_properties(bench_viewport_quick PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen")

#   build/tests/benchmarks/bench_quality
add_executable(bench_quality bench_quality.cpp)
target_link_libraries(bench_quality PRIVATE graspwright::sim PkgConfig::QHULL_R graspwright_warnings)
add_test(NAME bench_quality_quick COMMAND bench_quality --quick)

#   build/tests/benchmarks/bench_refinement
add_executable(bench_refinement bench_refinement.cpp)
target_link_libraries(bench_refinement PRIVATE graspwright::sim graspwright_test_paths graspwright_warnings PkgConfig::BULLET)
target_include_directories(bench_refinement PRIVATE ${PROJECT_SOURCE_DIR}/sim/src) # the shapes' support queries
add_test(NAME bench_refinement_quick COMMAND bench_refinement --quick)
set_tests_properties(bench_refinement_quick PROPERTIES SKIP_REGULAR_EXPRESSION "^skipped: the shared hands")
#   build/tests/benchmarks/bench_database            (1e4, 1e5 and 1e6 entries, every descriptor computed:
#                                                      about 10 minutes and 1.4 GB of disk for 1e6)
#   build/tests/benchmarks/bench_database --sizes 10000,100000 --keep DIR   (DIR keeps them for the next run)
add_executable(bench_database bench_database.cpp)
target_link_libraries(bench_database PRIVATE graspwright::model graspwright_test_paths graspwright_warnings)
target_include_directories(bench_database SYSTEM PRIVATE ${NANOFLANN_INCLUDE_DIR} ${HNSWLIB_INCLUDE_DIR})
add_test(NAME bench_database_quick COMMAND bench_database --quick)
if(GRASPWRIGHT_SANITIZE)
    # hnswlib 0.6's SSE path prefetches one neighbour past the end of a full link list, a read that
    # AddressSanitizer reports (nmslib/hnswlib issues 107 and 578, open upstream); the baseline is
    # built without its hand vectorisation under the sanitizers.
    target_compile_definitions(bench_database PRIVATE NO_MANUAL_VECTORIZATION)
endif()

#   build/tests/benchmarks/bench_grasp_success     (every hand x every object, and the sample database)
add_executable(bench_grasp_success bench_grasp_success.cpp)
target_link_libraries(bench_grasp_success PRIVATE graspwright_app graspwright_test_paths graspwright_warnings)
add_test(NAME bench_grasp_success_quick COMMAND bench_grasp_success --quick)

#   build/tests/benchmarks/bench_study             (the paper's 100-trial study: --jobs 1 against 2, and its tables)
add_executable(bench_study bench_study.cpp)
target_link_libraries(bench_study PRIVATE graspwright_app graspwright_test_paths graspwright_warnings)
add_test(NAME bench_study_quick COMMAND bench_study --quick)

#   build/tests/benchmarks/bench_retrieval         (family accuracy, transfer success, descriptor and query speed)
add_executable(bench_retrieval bench_retrieval.cpp)
target_link_libraries(bench_retrieval PRIVATE graspwright_app graspwright_test_shapes graspwright_test_paths graspwright_warnings)
add_test(NAME bench_retrieval_quick COMMAND bench_retrieval --quick)

#   QT_QPA_PLATFORM=offscreen build/tests/benchmarks/bench_devices   (240 Hz tracker for 60 s: latency, backlog)
add_executable(bench_devices bench_devices.cpp)
target_link_libraries(bench_devices PRIVATE graspwright_app graspwright_device_emulators graspwright_test_paths
                      graspwright_warnings)
add_test(NAME bench_devices_quick COMMAND bench_devices --quick)
set_tests_properties(bench_devices_quick PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen")

# Opening a database and its first query from Python: the folder against its library file
# (db export-lib). The full run is `tests/benchmarks/bench_library.py build/app/graspwright`.
add_test(NAME bench_library_quick
    COMMAND ${GW_PYTHON_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/bench_library.py $<TARGET_FILE:graspwright>
            --entries 3000 --rounds 3 --keep ${CMAKE_CURRENT_BINARY_DIR}/bench_library)
if(GRASPWRIGHT_SANITIZE)
    set_tests_properties(bench_library_quick PROPERTIES ENVIRONMENT "${GRASPWRIGHT_SANITIZER_ENV}")
endif()
