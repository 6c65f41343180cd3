#pragma once

// The work of `serl calibrate` and `serl tune` after their options are parsed, for those commands
// and for `serl commission`, which runs them as its stages.
#include <optional>
#include <string>
#include <vector>

#include "serl/evaluation/gain_tuning.h"
#include "serl/kinematics/calibration.h"
#include "serl/kinematics/motion_log.h"

namespace serl {

struct CalibrationStep {
  std::string start_path;  // the start robot file, as named in the report
  std::vector<MotionLog> logs;
  std::optional<MotionLog> held_out;  // --validate
  CalibrationOptions options;
  bool strict{false};
  std::string out;  // the calibrated robot file; its report, tables and figures beside it
};
// Fits, then writes OUT, OUT.report.txt, OUT.residuals.csv (and the validation and coasting
// tables) together, then their figures; prints the report. A fit that does not explain the logs
// under `strict`, or logs that hold too little motion, are a ConfigError before anything is
// written.
CalibrationReport RunCalibrationStep(const RobotParams& start, const CalibrationStep& step);

struct TuningStep {
  std::string robot_path, goals_path, sim;
  AnalyticGains start;
  int evaluations{60};
  std::string out;  // the gains file
  int threads{0};   // the goal set's episodes run at once (0: all cores, up to 2)
};
// Tunes the analytic gains on the simulated robot of the robot file and writes them, with a
// comment saying how, to OUT; prints the outcome. The gains do not depend on `threads`.
TuningResult RunTuningStep(const RobotParams& robot, const std::vector<Pose2>& goals,
                           const TuningStep& step);

}  // namespace serl
