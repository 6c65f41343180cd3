serl_library(curriculum
  SOURCES episode_classifier.cc difficulty_evaluator.cc goal_generator.cc
  PUBLIC_DEPS serl::base serl::kinematics Boost::headers)
