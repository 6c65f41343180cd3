#pragma once

#include <string>
#include <vector>

#include "serl/kinematics/pose2.h"
#include "serl/kinematics/wheel.h"

namespace serl {

// One row of a calibration log (docs/file-formats.md "Calibration logs"): what the motors were
// told, what the wheel encoders and the pose sensor (motion capture, or the simulator) reported.
// The pose is the one at t_s; the encoder readings are means over the period (t_{k−1}, t_k] ending
// at this row, as encoders that report count differences give them; the commands are those sent at
// t_s, held until the next row.
struct MotionSample {
  double t_s{0.0};
  Pose2 pose;  // measured X_WR
  WheelCommands commanded;
  WheelStates measured;  // period means (the first row: the readings at t_s)
};

// A log from one drive: samples in strictly increasing time. `source` names it in messages.
struct MotionLog {
  std::string source;
  std::vector<MotionSample> samples;
};

}  // namespace serl
