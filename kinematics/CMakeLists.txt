# The base: header-only helpers every library uses (config validation, enum spellings, the
# portable uniform draw), without the kinematic model.
add_library(serl_base INTERFACE)
add_library(serl::base ALIAS serl_base)
set_target_properties(serl_base PROPERTIES EXPORT_NAME base)
target_link_libraries(serl_base INTERFACE serl_eigen_abi)
target_include_directories(serl_base INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/base/include> $<INSTALL_INTERFACE:include>)

serl_library(kinematics
  SOURCES robot_params.cc swerve_kinematics.cc ideal_reference.cc steer_then_drive.cc
          pose_filter.cc odometry_drift.cc minimum_time_bound.cc
  PUBLIC_DEPS serl::base Eigen3::Eigen)

# The minimum time to a goal (eq. K11): a direct transcription solved with NLopt's SLSQP.
serl_library(kinematics_minimum_time
  SOURCES minimum_time/minimum_time.cc minimum_time/transcription.cc
  PUBLIC_DEPS serl::kinematics
  PRIVATE_DEPS NLopt::nlopt)

# Calibration (eq. K7): the kinematic model fitted to logs with Ceres, NLopt for a global start.
# A target of its own so that the libraries needing only the model do not pull in the solvers.
serl_library(kinematics_calibration
  SOURCES calibration/motion_windows.cc calibration/fit_problem.cc calibration/global_start.cc
          calibration/log_noise.cc
          calibration/calibration.cc
  PUBLIC_DEPS serl::kinematics
  PRIVATE_DEPS Ceres::ceres NLopt::nlopt)
