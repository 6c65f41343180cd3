serl_library(kinematics
  SOURCES validate.cc robot_params.cc swerve_kinematics.cc ideal_reference.cc steer_then_drive.cc
  PUBLIC_DEPS Eigen3::Eigen)

# Calibration (eq. K7): the kinematic model fitted to logs with Ceres, NLopt for a global start.
# A target of its own so that the libraries needing only the model do not pull in the solvers.
serl_library(kinematics_calibration
  SOURCES calibration/motion_windows.cc calibration/fit_problem.cc calibration/global_start.cc
          calibration/calibration.cc
  PUBLIC_DEPS serl::kinematics
  PRIVATE_DEPS Ceres::ceres NLopt::nlopt)
