#pragma once

#include <vector>

#include "serl/dynamics/simulator.h"
#include "serl/kinematics/steer_then_drive.h"
#include "serl/kinematics/swerve_kinematics.h"

namespace serl {

struct DriveSample {
  double t_s{0.0};
  SimState state;
  WheelCommands commands;
};

// Drives `simulator` from rest at the origin with body twist V for `seconds`, re-solving
// SteerThenDrive every control period. Returns one sample per control period, the first at
// t = 0.
std::vector<DriveSample> DriveTwist(Simulator& simulator, const SwerveKinematics& kinematics,
                                    const Twist2& V, double seconds, double control_dt_s);

}  // namespace serl
