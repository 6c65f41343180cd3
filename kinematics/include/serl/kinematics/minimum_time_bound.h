#pragma once

#include "serl/kinematics/pose2.h"
#include "serl/kinematics/robot_params.h"

namespace serl {

// The goal set of pose regulation: within `distance_m` of the goal position and `angle_rad` of
// its heading.
struct GoalTolerance {
  double distance_m{0.0};
  double angle_rad{0.0};
};

// A lower bound on the time any controller needs to take the robot from X_WS into the goal set
// around X_WG, kinematics/README.md eq. (K10): rolling without slip, a wheel's contact point
// moves at most at the wheel speed limit, so it needs at least the straight-line distance to the
// nearest place the goal set lets it end at, over v_max. Acceleration, steering transients and
// the coupling between the wheels are ignored, so every real controller needs longer.
double MinimumTimeBoundS(const RobotParams& robot, const Pose2& X_WS, const Pose2& X_WG,
                         const GoalTolerance& tolerance);

}  // namespace serl
