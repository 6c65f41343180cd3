#include "serl/cli/commission_report.h"

#include <algorithm>
#include <cstdio>

#include "serl/io/csv_table.h"

namespace serl {
namespace {

// The deploy targets the verdicts are read against (docs/commissioning.md).
constexpr double kNominalSuccess = 0.99;
constexpr double kScenarioSuccess = 0.97;
constexpr double kMostReversals = 20.0;
constexpr double kTimeOverAnalytic = 1.15;

std::string Fenced(const std::string& text) { return "```\n" + text + "```\n"; }

// One line per scenario: the learned controller against the targets and the analytic law.
std::string Verdicts(const std::string& csv) {
  const CsvTable table = CsvTable::Parse(csv, "compare/table.csv");
  std::string text =
      "| scenario | learned success | target | analytic success | steering reversals | median "
      "time / analytic's |\n|---|---|---|---|---|---|\n";
  for (std::size_t r = 0; r < table.rows(); ++r) {
    if (table.Text(r, "controller") != "learned") continue;
    const std::string& scenario = table.Text(r, "scenario");
    double analytic_success = 0.0, analytic_time = 0.0;
    for (std::size_t a = 0; a < table.rows(); ++a)
      if (table.Text(a, "controller") == "analytic" && table.Text(a, "scenario") == scenario) {
        analytic_success = table.Number(a, "success_rate");
        analytic_time = table.Number(a, "time_median_s");
      }
    const double success = table.Number(r, "success_rate");
    const double target = scenario == "nominal" ? kNominalSuccess : kScenarioSuccess;
    const double reversals = table.Number(r, "steering_reversals");
    const double time_ratio =
        analytic_time > 0.0 ? table.Number(r, "time_median_s") / analytic_time : 0.0;
    char line[400];
    std::snprintf(line, sizeof line, "| %s | %.1f%% %s | ≥ %.0f%% | %.1f%% | %.1f %s | %.2f %s |\n",
                  scenario.c_str(), 100.0 * success, success >= target ? "(met)" : "(**not met**)",
                  100.0 * target, 100.0 * analytic_success, reversals,
                  reversals <= kMostReversals ? "(met)" : "(**not met**)", time_ratio,
                  time_ratio <= kTimeOverAnalytic ? "(met)" : "(**not met**)");
    text += line;
  }
  return text;
}

}  // namespace

std::string CommissionReportMarkdown(const CommissionSummary& s) {
  std::string md = "# Commissioning report: " + s.robot_name + "\n\n";
  md += "From the start robot file `" + s.start_robot + "` and the logs\n\n";
  for (std::size_t k = 0; k < s.logs.size(); ++k) {
    char line[300];
    std::snprintf(line, sizeof line, "- `%s` (%.1f s)\n", s.logs[k].c_str(), s.log_seconds[k]);
    md += line;
  }
  md +=
      "\n`serl commission` calibrated the kinematic model (`robot.yaml`), tuned the analytic "
      "controller on it (`analytic.yaml`), trained a learned controller in the calibrated "
      "kinematic model only (`controller.policy`: no step of the ODE plant), and compared both "
      "on the ODE robot of the calibrated file in four scenarios (`compare/`).\n\n";

  md += "## 1. What was fitted, and how well\n\n";
  md += Fenced(s.calibration_report);
  md +=
      "\nResiduals per window before and after the fit (K7/K9 of kinematics/README.md):\n\n"
      "![calibration residuals](robot.residuals.png)\n\n";

  md += "## 2. The analytic controller, tuned for this robot\n\n";
  md += Fenced(s.analytic_gains);

  md += "\n## 3. What was trained\n\n";
  md +=
      "The preset below on the kinematic simulator of `robot.yaml`, its robot drawn anew every "
      "episode within the calibration's uncertainty and with the log's own sensor noise "
      "(`train.yaml`; the run in `train/`):\n\n";
  md += Fenced(s.training_config);
  md +=
      "\nOf each run's models tested on the goal set in the model (`train/tests.csv`), the "
      "most successful, and of those the one with the fewest steering reversals, is its "
      "candidate. It is deployed to stop only once the measured pose confirms its estimate "
      "inside the tolerance (`env.stop_checks_measurement`: the model's wheels never slip, a "
      "robot's do), its estimate stopping at a wider share of the tolerance than the preset's "
      "(the measured pose now guards what the narrower stop did; each candidate's line below "
      "gives it), and with the widest steering deadband that keeps its success in the model "
      "(and, for one that chatters there, a cross-speed band that keeps it too). A first run "
      "whose candidate misses the deploy targets as the model sees them, and which was short "
      "enough, or whose training episodes reached the goal too rarely over its first "
      "half (which stops it there; the first line below has the thresholds), is followed by "
      "one of the next seed (`train_2/`); the more successful candidate ships, then the "
      "nearer the targets (`controller_choice.txt`):\n\n";
  md += Fenced(s.controller_choice);
  md +=
      "\nTraining success and return over the episodes of each run, `train/` and `train_2/` if "
      "there is one (moving average):\n\n"
      "![learning curve](figures/learning_curve.png)\n\n";

  md += "## 4. How the two compare, on the ODE plant\n\n";
  md += Verdicts(s.comparison_csv);
  md += "\n";
  md += Fenced(s.comparison_table);
  md += "\n![success per scenario](compare/success.png)\n\n";

  md += "## Time\n\n| stage | seconds (this run; 0: done before) |\n|---|---|\n";
  double total = 0.0;
  for (std::size_t k = 0; k < s.stage_names.size(); ++k) {
    char line[160];
    std::snprintf(line, sizeof line, "| %s | %.1f |\n", s.stage_names[k].c_str(),
                  s.stage_seconds[k]);
    md += line;
    total += s.stage_seconds[k];
  }
  char line[160];
  std::snprintf(line, sizeof line, "| total | %.1f |\n", total);
  md += line;
  return md;
}

}  // namespace serl
