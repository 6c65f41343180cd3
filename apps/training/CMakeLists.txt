# Learning: the learner interface, the TD3, PPO and SSRL learners, and the training run.
serl_library(training
  SOURCES run_streams.cc learner.cc td3_learner.cc goal_relabeling.cc ppo_learner.cc ssrl_learner.cc time_split.cc
          model_tests.cc episodes_in_order.cc episode_columns.cc trainer.cc
  PUBLIC_DEPS serl::evaluation serl::io)
