#include "serl/kinematics/ideal_reference.h"

#include <algorithm>
#include <cmath>

#include "serl/base/validate.h"

namespace serl {

bool IdealReferenceConfig::Validate(std::string* error) const {
  return CheckPositive(error, "slow_down_distance_m", slow_down_distance_m) &&
         CheckPositive(error, "slow_down_angle_rad", slow_down_angle_rad);
}

double MaxYawRate(const RobotParams& robot) {
  double max_offset = 0.0;  // max_i b_i
  for (const WheelGeometry& w : robot.wheels)
    max_offset = std::max(max_offset, w.position_m.norm());
  return robot.limits.wheel_speed_mps / max_offset;
}

Twist2 IdealTwist(const Pose2& X_WR, const Pose2& X_WG, const SwerveKinematics& kinematics,
                  const IdealReferenceConfig& config) {
  // Eq. (K6): in the robot frame the goal is at p_RG with heading error θ_RG.
  const Pose2 X_RG = Between(X_WR, X_WG);
  const double distance = std::hypot(X_RG.x_m, X_RG.y_m);
  const double v_max = kinematics.robot().limits.wheel_speed_mps;
  Twist2 V;
  if (distance > 0.0) {
    const double speed = v_max * std::min(1.0, distance / config.slow_down_distance_m);
    V.vx_mps = speed * X_RG.x_m / distance;
    V.vy_mps = speed * X_RG.y_m / distance;
  }
  V.omega_radps = MaxYawRate(kinematics.robot()) *
                  std::clamp(X_RG.theta_rad / config.slow_down_angle_rad, -1.0, 1.0);
  // Translation and rotation share the wheels' speed: one scale keeps every wheel in range.
  return kinematics.Desaturate(V);
}

}  // namespace serl
