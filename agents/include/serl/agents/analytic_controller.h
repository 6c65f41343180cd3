#pragma once

#include <string>

#include "serl/kinematics/pose2.h"
#include "serl/kinematics/robot_params.h"
#include "serl/kinematics/swerve_kinematics.h"

namespace serl {

// Gains of the analytic pose controller (docs/control.md, eq. A1).
struct AnalyticGains {
  double position_gain_per_s{1.0};  // k_p: CoM speed asked per metre of position error
  double heading_gain_per_s{1.0};   // k_θ: yaw rate asked per radian of heading error

  bool Validate(std::string* error) const;
};

// The analytic bar the paper never measured: with the goal in the robot frame
// e = X_WR⁻¹ X_WG = (e_x, e_y, e_θ),
//   v = sat_{v_max}(k_p (e_x, e_y)),  ω = sat_{ω_max}(k_θ e_θ),  (v, ω) ← (K4)       (A1)
// then the inverse kinematics with flip (K2), each wheel's speed scaled by the cosine of its
// remaining steering error. (Stopping to steer first, as calibration logs do, measured slower
// on ODE — 4.45 s against 3.95 s median on test200 — and stalls residual RL, whose steering
// nudges would keep the robot stopped.) It uses the robot file it is given (nominal or
// calibrated) and the measured pose.
class AnalyticController {
 public:
  AnalyticController(const RobotParams& robot, const AnalyticGains& gains);

  // Eq. (A1): the body twist toward the goal.
  Twist2 Twist(const Pose2& X_WR, const Pose2& X_WG) const;
  // The motor commands for it, from the measured wheels.
  WheelCommands Command(const Pose2& X_WR, const Pose2& X_WG, const WheelStates& measured) const;

  const AnalyticGains& gains() const { return gains_; }
  const RobotParams& robot() const { return kinematics_.robot(); }

 private:
  SwerveKinematics kinematics_;
  AnalyticGains gains_;
  double max_yaw_rate_radps_;
};

}  // namespace serl
