# Timing programs; never part of the test run. Run: build/bench/env_step_bench [steps]
add_executable(env_step_bench env_step_bench.cc)
target_link_libraries(env_step_bench PRIVATE serl::dynamics serl_build_options)

# Run: build/bench/td3_update_bench [seconds per configuration]
add_executable(td3_update_bench td3_update_bench.cc)
target_link_libraries(td3_update_bench PRIVATE serl::agents serl_build_options)

# Run: build/bench/calibration_bench [log seconds]
add_executable(calibration_bench calibration_bench.cc)
target_link_libraries(calibration_bench PRIVATE serl::kinematics_calibration serl::dynamics
                      serl_build_options)

# Run: build/bench/policy_search_bench
add_executable(policy_search_bench policy_search_bench.cc)
target_link_libraries(policy_search_bench PRIVATE serl::agents serl_build_options)
