// The work of serl calibrate and serl tune after their options (command_steps.h).
#include "serl/cli/command_steps.h"

#include <chrono>
#include <cstdio>
#include <filesystem>

#include "serl/agents/lane_pool.h"
#include "serl/evaluation/environment_factory.h"
#include "serl/figures/calibration_report.h"
#include "serl/figures/gnuplot.h"
#include "serl/io/atomic_file.h"
#include "serl/io/config_error.h"
#include "serl/io/gains_file.h"
#include "serl/io/robot_file.h"
#include "serl/io/train_config.h"

namespace serl {

namespace fs = std::filesystem;

CalibrationReport RunCalibrationStep(const RobotParams& start, const CalibrationStep& step) {
  const std::vector<MotionLog>& logs = step.logs;
  const std::optional<MotionLog>& held_out = step.held_out;
  const std::string& out = step.out;
  const auto t0 = std::chrono::steady_clock::now();
  CalibrationReport report;
  std::optional<OdometryDrift> drift_before;
  try {
    if (held_out) drift_before = DriftOf(start, *held_out);  // checks it before the fit
    report = Calibrate(start, logs, step.options);
  } catch (const std::invalid_argument& e) {
    throw ConfigError(e.what());
  }
  const double fit_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (step.strict && !report.explains_logs)
    throw ConfigError(report.warnings.back() + " (--strict: nothing written)");

  if (fs::path(out).has_parent_path()) fs::create_directories(fs::path(out).parent_path());
  RobotParams calibrated = report.calibrated;
  calibrated.name = start.name + "_calibrated";
  const std::string stem = (fs::path(out).parent_path() / fs::path(out).stem()).string();
  // The robot file, its report and its tables appear together or not at all; the figures are
  // drawn from them after.
  std::vector<OutputFile> files = {{out, RobotFileText(calibrated)}};
  std::string text;
  if (held_out) {
    const OdometryDrift& before = *drift_before;
    const OdometryDrift after = DriftOf(report.calibrated, *held_out);
    text = ValidationText(*held_out, before, after);
    files.push_back({stem + ".validation.csv", ValidationCsv(*held_out, before, after)});
  }
  text += CalibrationReportText(report, step.start_path, logs, fit_seconds);
  files.push_back({stem + ".report.txt", text});
  files.push_back({stem + ".residuals.csv", ResidualCsv(report)});
  if (!report.coasting_tracks.empty())
    files.push_back({stem + ".coasting.csv", CoastingCsv(report)});
  WriteFilesAtomically(files);
  if (held_out)
    RenderWithGnuplot(stem + ".validation.gp",
                      ValidationPlotScript(stem + ".validation.csv", stem + ".validation.png"),
                      stem + ".gnuplot.log");
  RenderWithGnuplot(stem + ".residuals.gp",
                    ResidualPlotScript(stem + ".residuals.csv", stem + ".residuals.png"),
                    stem + ".gnuplot.log");
  std::string coasting_figure;
  if (!report.coasting_tracks.empty()) {
    RenderWithGnuplot(stem + ".coasting.gp",
                      CoastingPlotScript(stem + ".coasting.csv", stem + ".coasting.png"),
                      stem + ".gnuplot.log");
    coasting_figure = ", coasting wheels: " + stem + ".coasting.png";
  }
  std::printf(
      "%s\ncalibrated robot file: %s\nreport: %s.report.txt, residuals: "
      "%s.residuals.png%s\n",
      text.c_str(), out.c_str(), stem.c_str(), stem.c_str(), coasting_figure.c_str());
  return report;
}

TuningResult RunTuningStep(const RobotParams& robot, const std::vector<Pose2>& goals,
                           const TuningStep& step) {
  TrainConfig config;
  config.sim = step.sim;
  std::vector<PoseRegulationEnv> envs;
  for (int t = 0; t < ResolveThreads(step.threads); ++t)
    envs.push_back(MakeEnvironment(config, robot, ParseSimKind(step.sim)));
  const TuningResult result =
      TuneAnalyticGains(envs, goals, config.Classifier(), step.start, step.evaluations);
  char comment[600];
  std::snprintf(comment, sizeof comment,
                "# Analytic controller gains (eq. %s), from: serl tune --goals %s --sim %s "
                "--robot %s\n# cost %.4f s -> %.4f s over %zu goals in %d evaluations\n",
                result.gains.law == AnalyticLaw::kScrew ? "A2" : "A1", step.goals_path.c_str(),
                step.sim.c_str(), step.robot_path.c_str(), result.start_cost, result.best_cost,
                goals.size(), result.evaluations);
  WriteFileAtomically(step.out, GainsFileText(result.gains, comment));
  std::printf("%sposition_gain_per_s %.4f, heading_gain_per_s %.4f -> %s\n", comment,
              result.gains.position_gain_per_s, result.gains.heading_gain_per_s, step.out.c_str());
  return result;
}

}  // namespace serl
