# Benchmarks: each measures Graspwright against a baseline in the same process and prints ratios.
# ctest runs them once in --quick mode so that they keep building and running; times are never
# asserted (these machines are shared and noisy). Full figures:
#   build/tests/benchmarks/bench_kinematics
add_executable(bench_kinematics bench_kinematics.cpp)
target_link_libraries(bench_kinematics PRIVATE graspwright_app graspwright_test_paths graspwright_warnings)
add_test(NAME bench_kinematics_quick COMMAND bench_kinematics --quick)
