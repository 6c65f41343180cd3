#pragma once

#include "serl/kinematics/pose2.h"
#include "serl/kinematics/swerve_kinematics.h"

namespace serl {

// The "ideal" unicycle motion of paper §II-D/E, kinematics/README.md eq. (K6).
struct IdealReferenceConfig {
  // Below this distance (m) the CoM speed falls linearly to zero, so the ideal motion stops at
  // the goal instead of oscillating around it.
  double slow_down_distance_m{0.5};
  // Below this heading error (rad) the yaw rate falls linearly to zero, for the same reason.
  double slow_down_angle_rad{0.5};

  bool Validate(std::string* error) const;
};

// Ideal CoM velocity (V_x^CoM, V_y^CoM, body frame) and ideal yaw rate ω^i, as one twist.
Twist2 IdealTwist(const Pose2& X_WR, const Pose2& X_WG, const SwerveKinematics& kinematics,
                  const IdealReferenceConfig& config);

// Largest yaw rate the wheels allow when the CoM stands still: v_max / max_i b_i.
double MaxYawRate(const RobotParams& robot);

}  // namespace serl
