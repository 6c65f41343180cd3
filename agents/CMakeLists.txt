serl_library(agents
  SOURCES cache_lines.cc float_environment.cc lane_pool.cc mlp.cc adam.cc sum_tree.cc replay_buffer.cc action_noise.cc caps.cc td3.cc td3_schedule.cc binary_format.cc
          checkpoint.cc analytic_controller.cc ppo.cc ssrl.cc
  # The learning core uses only Eigen; the analytic controller drives a robot through its
  # kinematic model; checkpoints take Boost's CRC-32.
  PUBLIC_DEPS serl::base Eigen3::Eigen serl::kinematics Threads::Threads
  PRIVATE_DEPS Boost::headers)
