#pragma once

#include <string>
#include <string_view>

#include "serl/kinematics/pose2.h"
#include "serl/kinematics/robot_params.h"
#include "serl/kinematics/swerve_kinematics.h"

namespace serl {

// Which analytic law turns the pose error into a twist (docs/control.md):
// - proportional, eq. (A1): speed and yaw rate saturated each on its own, then scaled jointly to
//   the wheel limit, each wheel's speed times the cosine of its remaining steering error;
// - screw, eq. (A2): the whole gained error scaled to the wheel limit at once, so that with equal
//   gains the robot runs the screw motion to the goal and heading and position arrive together,
//   and every wheel drives at its commanded speed while it steers (it slips meanwhile, as eq.
//   K11's optimum does) instead of waiting for its steer.
enum class AnalyticLaw { kProportional, kScrew };
std::string_view ToString(AnalyticLaw law);
bool Parse(std::string_view name, AnalyticLaw* law);  // false if not a ToString value

// Gains of the analytic pose controller (docs/control.md, eqs. A1 and A2).
struct AnalyticGains {
  double position_gain_per_s{1.0};  // k_p: CoM speed asked per metre of position error
  double heading_gain_per_s{1.0};   // k_θ: yaw rate asked per radian of heading error
  AnalyticLaw law{AnalyticLaw::kProportional};

  bool Validate(std::string* error) const;
};

// The analytic bar the paper never measured: with the goal in the robot frame
// e = X_WR⁻¹ X_WG = (e_x, e_y, e_θ),
//   v = sat_{v_max}(k_p (e_x, e_y)),  ω = sat_{ω_max}(k_θ e_θ),  (v, ω) ← (K4)       (A1)
// then the inverse kinematics with flip (K2), each wheel's speed scaled by the cosine of its
// remaining steering error; or, the screw law,
//   (v, ω) = K4(k_p e_x, k_p e_y, k_θ e_θ)                                            (A2)
// then K2 with flip, the speeds unscaled. (Stopping to steer first, as calibration logs do,
// measured slower on ODE — 4.45 s against 3.95 s median on test200 — and stalls residual RL, whose
// steering nudges would keep the robot stopped.) It uses the robot file it is given (nominal or
// calibrated) and the measured pose.
class AnalyticController {
 public:
  AnalyticController(const RobotParams& robot, const AnalyticGains& gains);

  // Eq. (A1) or (A2): the body twist toward the goal.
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
