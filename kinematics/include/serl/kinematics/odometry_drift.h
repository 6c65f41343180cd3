#pragma once

#include <vector>

#include "serl/kinematics/motion_log.h"
#include "serl/kinematics/robot_params.h"

namespace serl {

// How far odometry from a robot file drifts over a log: the encoders' (K3) twists integrated
// open-loop by (K5) from the log's first measured pose, against the measured poses. What a
// calibration bought is this drift over a held-out log, before and after (serl calibrate
// --validate).
struct OdometryDrift {
  double final_m{0.0}, final_rad{0.0};  // at the log's last row
  double rms_m{0.0}, rms_rad{0.0};      // over all rows
  std::vector<Pose2> path;              // the odometry's pose at every row
};

// Throws std::invalid_argument, naming the log and the time, if a wheel coasts in it: (K3) of
// four driven wheels does not describe a coasting one.
OdometryDrift DriftOf(const RobotParams& robot, const MotionLog& log);

}  // namespace serl
