// serl calibrate: fit the kinematic model's wheel parameters to logs (Ceres, NLopt --global).
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <optional>

#include "serl/cli/cli_options.h"
#include "serl/figures/calibration_report.h"
#include "serl/figures/gnuplot.h"
#include "serl/io/atomic_file.h"
#include "serl/io/data_paths.h"
#include "serl/io/motion_log_file.h"
#include "serl/io/robot_file.h"

namespace serl {
namespace {

namespace po = boost::program_options;
namespace fs = std::filesystem;

constexpr char kUsage[] =
    "usage: serl calibrate --log FILE [--log FILE ...] [--robot FILE] --out CALIBRATED.yaml\n"
    "                      [--fit radius,position,steer_offset]\n"
    "                      [--residual auto|coast|wheel|body|both] [--lateral-slip M]\n"
    "                      [--global] [--window S] [--validate LOG] [--strict]\n"
    "                      [--columns serl=theirs[*factor],...]\n"
    "Fits the wheel radii, positions and steering offsets of the robot file to the logs\n"
    "with Ceres: each wheel's track against the pose log (wheel, kinematics/README.md K9),\n"
    "the body's motion from all four wheels (body, K7), both, or only the tracks of wheels\n"
    "while they coast (coast: logs of serl log --excitation trail; on a robot that slips the\n"
    "one residual a wrong file does not bias); auto: coast where the logs have coasting\n"
    "wheels, else both. --global first searches a start with NLopt.\n"
    "Writes the calibrated robot file and, beside it, OUT.report.txt (also printed),\n"
    "OUT.residuals.csv and OUT.residuals.png (residuals before and after over time).\n"
    "--validate LOG: odometry drift over a held-out log with the start and the calibrated\n"
    "file, first in the report, and OUT.validation.png. --strict: a fit that does not explain\n"
    "the logs (residual > 3x what their pose noise explains) exits 1 and writes nothing.\n"
    "--columns: where an exported log keeps serl's columns, and the factor to serl's unit,\n"
    "e.g. time_s=stamp,theta_rad=yaw_deg*0.0174533 (docs/file-formats.md).";

}  // namespace

int RunCalibrate(const CommandArgs& args) {
  return RunGuarded("calibrate", [&] {
    std::vector<std::string> log_paths;
    std::string robot_path, out, fit_text, residual_text, validate_path, columns_text;
    bool strict = false;
    CalibrationOptions calibration;
    po::options_description options("options");
    options.add_options()("log", po::value(&log_paths)->required(),
                          "calibration log (CSV); repeat for several")(
        "robot", po::value(&robot_path)->default_value(DataPath("robots/default.yaml")),
        "start robot file")("out", po::value(&out)->required(), "calibrated robot file to write")(
        "fit", po::value(&fit_text)->default_value("radius,position,steer_offset"),
        "parameters to fit")(
        "residual",
        po::value(&residual_text)->default_value(std::string(ToString(calibration.residual))),
        "auto, coast (K9 of coasting wheels), wheel (K9), body (K7) or both")(
        "lateral-slip",
        po::value(&calibration.lateral_slip_m)->default_value(calibration.lateral_slip_m),
        "a wheel's sideways slip per window, 1 sigma (m; K9)")(
        "global", po::bool_switch(&calibration.global),
        "search a start with NLopt (GN_CRS2_LM) before Ceres")(
        "window", po::value(&calibration.window_s)->default_value(calibration.window_s),
        "window over which motion is compared (s)")(
        "seed", po::value(&calibration.seed)->default_value(calibration.seed),
        "seed of the global search")("validate", po::value(&validate_path),
                                     "held-out log: odometry drift before and after")(
        "strict", po::bool_switch(&strict), "refuse a fit that does not explain the logs")(
        "columns", po::value(&columns_text), "column map of the logs: serl=theirs[*factor],...");
    po::variables_map values;
    if (!ParseCommandLine(args, options, kUsage, &values)) return 0;
    RequireOutputFile("out", out, OutputParent::kCreated);  // its directory is made
    calibration.fit = ParseCalibrationFit(fit_text);
    if (!Parse(residual_text, &calibration.residual))
      throw ConfigError("--residual: expected auto, coast, wheel, body or both, got '" +
                        residual_text + "'");

    const RobotParams start = LoadRobotFile(robot_path);
    std::vector<MotionLog> logs;
    const LogColumnMap columns = ParseLogColumnMap(columns_text, "--columns");
    for (const std::string& path : log_paths) logs.push_back(LoadMotionLog(path, columns));
    const std::optional<MotionLog> held_out =
        validate_path.empty() ? std::nullopt : std::optional(LoadMotionLog(validate_path, columns));
    const auto t0 = std::chrono::steady_clock::now();
    CalibrationReport report;
    std::optional<OdometryDrift> drift_before;
    try {
      if (held_out) drift_before = DriftOf(start, *held_out);  // checks it before the fit
      report = Calibrate(start, logs, calibration);
    } catch (const std::invalid_argument& e) {
      throw ConfigError(e.what());
    }
    const double fit_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (strict && !report.explains_logs)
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
    text += CalibrationReportText(report, robot_path, logs, fit_seconds);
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
    return 0;
  });
}

}  // namespace serl
