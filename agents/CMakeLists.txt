serl_library(agents
  SOURCES mlp.cc adam.cc sum_tree.cc replay_buffer.cc action_noise.cc td3.cc binary_format.cc
          checkpoint.cc
  PUBLIC_DEPS Eigen3::Eigen
  # Only for the shared Validate() helpers (serl/kinematics/validate.h); agents use no robot.
  PRIVATE_DEPS serl::kinematics)
