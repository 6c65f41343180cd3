#pragma once

#include <vector>

#include "serl/dynamics/simulator.h"
#include "serl/kinematics/swerve_kinematics.h"

namespace serl {

struct DriveSample {
  double t_s{0.0};
  SimState state;
  WheelCommands commands;
};

// Stop, steer, then drive: while any wheel is more than 0.1 rad from its commanded steer every
// spin rate is zero, and the wheels hold their steer until all have stopped rolling; once
// aligned, each spin rate is scaled by the cosine of its wheel's remaining steering error.
WheelCommands AlignBeforeDriving(WheelCommands commands, const WheelStates& measured);

// Eq. (K2) commands for V from the measured steer, through AlignBeforeDriving.
WheelCommands SteerThenDrive(const SwerveKinematics& kinematics, const Twist2& V,
                             const WheelStates& measured);

// Drives `simulator` from rest at the origin with body twist V for `seconds`, re-solving
// SteerThenDrive every control period. Returns one sample per control period, the first at
// t = 0.
std::vector<DriveSample> DriveTwist(Simulator& simulator, const SwerveKinematics& kinematics,
                                    const Twist2& V, double seconds, double control_dt_s);

}  // namespace serl
