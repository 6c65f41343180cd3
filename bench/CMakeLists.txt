# Timing programs; never part of the test run. Run: build/bench/env_step_bench [steps]
add_executable(env_step_bench env_step_bench.cc)
target_link_libraries(env_step_bench PRIVATE serl::dynamics serl::agents serl_build_options)

# The real training loop, shared by the benchmarks that train.
add_library(serl_bench_training STATIC bench_training.cc)
target_link_libraries(serl_bench_training PUBLIC serl::training PRIVATE serl_build_options)

# Run: build/bench/train_bench [episodes] [preset] [threads...]
add_executable(train_bench train_bench.cc)
target_link_libraries(train_bench PRIVATE serl_bench_training serl_build_options)

# Run: build/bench/td3_update_bench [seconds per configuration] [warm-up episodes]
add_executable(td3_update_bench td3_update_bench.cc)
target_link_libraries(td3_update_bench PRIVATE serl_bench_training serl_build_options)

# Run: build/bench/calibration_bench [log seconds]
add_executable(calibration_bench calibration_bench.cc)
target_link_libraries(calibration_bench PRIVATE serl::kinematics_calibration serl::dynamics
                      serl::agents serl_build_options)

# Run: build/bench/policy_search_bench
add_executable(policy_search_bench policy_search_bench.cc)
target_link_libraries(policy_search_bench PRIVATE serl::agents serl::dynamics serl_build_options)

# Run: build/bench/mlp_pass_bench [repetitions]
add_executable(mlp_pass_bench mlp_pass_bench.cc)
target_link_libraries(mlp_pass_bench PRIVATE serl::agents serl_build_options)

# Run: build/bench/controller_update_bench [updates per controller]
add_executable(controller_update_bench controller_update_bench.cc)
target_link_libraries(controller_update_bench PRIVATE serl::io serl::dynamics serl_build_options)

# Run: build/bench/minimum_time_bench [goal count] [intervals]
add_executable(minimum_time_bench minimum_time_bench.cc)
target_link_libraries(minimum_time_bench PRIVATE serl::kinematics_minimum_time serl::evaluation
                      serl_build_options)
