#pragma once

#include <string>

#include "serl/kinematics/motion_log.h"

namespace serl {

// Calibration logs (docs/file-formats.md "Calibration logs"): CSV with a header naming at least the
// columns time_s, x_m, y_m, theta_rad and, per wheel w in fl, fr, rl, rr, w_steer_cmd_rad,
// w_spin_cmd_radps, w_steer_rad, w_spin_radps (other columns are ignored). Errors are
// ConfigErrors naming the file, the line and the column: a missing column, a value that is not
// a finite number, time that does not increase, fewer than kMinLogRows rows.
inline constexpr int kMinLogRows = 20;

MotionLog LoadMotionLog(const std::string& path);
std::string MotionLogText(const MotionLog& log);

}  // namespace serl
