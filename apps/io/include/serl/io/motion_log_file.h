#pragma once

#include <map>
#include <string>

#include "serl/kinematics/motion_log.h"

namespace serl {

// Calibration logs (docs/file-formats.md "Calibration logs"): CSV with a header naming at least the
// columns time_s, x_m, y_m, theta_rad and, per wheel w in fl, fr, rl, rr, w_steer_rad,
// w_spin_radps (optionally w_steer_cmd_rad, w_spin_cmd_radps; other columns are ignored). Errors
// are ConfigErrors naming the file, the line and the column: a missing column, a value that is not
// a finite number, time that does not increase, a pose that jumps faster than 50 m/s or
// 20 rad/s between two rows, fewer than kMinLogRows rows.
inline constexpr int kMinLogRows = 20;

// Where a log exported by another program keeps serl's columns: serl's name → the file's column
// and the factor that turns its unit into serl's (`--columns theta_rad=yaw_deg*0.0174533,...`).
struct LogColumnMap {
  struct Source {
    std::string column;
    double factor{1.0};
  };
  std::map<std::string, Source> sources;
};

// "serl_name=their_name[*factor],..." → LogColumnMap; ConfigError naming `option` for a name
// that is not one of serl's log columns, a name given twice, or a factor that is not a finite
// non-zero number.
LogColumnMap ParseLogColumnMap(const std::string& text, const std::string& option);

// The command columns (w_steer_cmd_rad, w_spin_cmd_radps) are only for inspection: a log
// without them reads with zeros there.
MotionLog LoadMotionLog(const std::string& path, const LogColumnMap& columns = {});
std::string MotionLogText(const MotionLog& log);

}  // namespace serl
