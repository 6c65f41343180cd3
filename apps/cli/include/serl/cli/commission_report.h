#pragma once

// DIR/report.md of `serl commission` (docs/commissioning.md "The report").
#include <string>
#include <vector>

#include "serl/kinematics/calibration.h"

namespace serl {

// What the report says, gathered by the stages. Paths are relative to DIR, as the report links
// them.
struct CommissionSummary {
  std::string robot_name;
  std::vector<std::string> logs;    // the log files, as given
  std::vector<double> log_seconds;  // each log's length
  std::string start_robot;          // the start robot file, as given
  std::string calibration_report;   // DIR/robot.report.txt's text
  std::string analytic_gains;       // DIR/analytic.yaml's text
  std::string training_config;      // DIR/train.yaml's text
  // DIR/controller_choice.txt: each run's shipped candidate in the model, and which shipped.
  std::string controller_choice;
  std::string comparison_table;  // DIR/compare/table.txt's text
  std::string comparison_csv;    // DIR/compare/table.csv's text (for the verdicts)
  std::vector<std::string> stage_names;
  std::vector<double> stage_seconds;  // this invocation's (0: done before, skipped)
};

// Markdown: what was fitted and how well, the gains, what was trained (in the model only), and
// how the two controllers compare on the ODE robot of the calibrated file, against the deploy
// targets (success ≥ 99% nominal and ≥ 97% in the other scenarios, ≤ 20 steering reversals,
// median time ≤ 1.15 × the analytic law's), with the figures.
std::string CommissionReportMarkdown(const CommissionSummary& summary);

}  // namespace serl
