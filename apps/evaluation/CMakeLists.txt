# Running controllers: the episode runner, learned and analytic policies, the environment a
# policy was trained in, the test protocol and its statistics, the comparison of controllers,
# and the analytic gains' tuning (NLopt, private).
serl_library(evaluation
  SOURCES episode_runner.cc actor_policy.cc analytic_policy.cc environment_factory.cc
          statistics.cc control_smoothness.cc test_protocol.cc comparison.cc comparison_run.cc
          gain_tuning.cc
  PUBLIC_DEPS serl::io serl::kinematics_minimum_time
  PRIVATE_DEPS NLopt::nlopt)
