#pragma once

#include "serl/kinematics/pose2.h"
#include "serl/kinematics/wheel.h"

namespace serl {

// What the controller reads of the robot at one instant: the time, the pose as the pose sensor
// reads it, and each wheel's steering angle and spin rate as its encoders read them (fl, fr, rl,
// rr).
struct Measurement {
  double time_s{0.0};
  Pose2 pose;
  WheelStates wheels{};
};

}  // namespace serl
