serl_library(kinematics
  SOURCES validate.cc robot_params.cc swerve_kinematics.cc ideal_reference.cc
  PUBLIC_DEPS Eigen3::Eigen)
