// serl calibrate: fit the kinematic model's wheel parameters to logs (Ceres, NLopt --global).
#include <chrono>
#include <cstdio>
#include <filesystem>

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
    "                      [--fit radius,position,steer_offset] [--global] [--window S]\n"
    "Fits the wheel radii, positions and steering offsets of the robot file to the logs\n"
    "(kinematics/README.md eq. K7) with Ceres; --global first searches a start with NLopt.\n"
    "Writes the calibrated robot file and, beside it, OUT.report.txt (also printed),\n"
    "OUT.residuals.csv and OUT.residuals.png (residuals before and after over time).";

}  // namespace

int RunCalibrate(const CommandArgs& args) {
  return RunGuarded("calibrate", [&] {
    std::vector<std::string> log_paths;
    std::string robot_path, out, fit_text;
    CalibrationOptions calibration;
    po::options_description options("options");
    options.add_options()("log", po::value(&log_paths)->required(),
                          "calibration log (CSV); repeat for several")(
        "robot", po::value(&robot_path)->default_value(DataPath("robots/default.yaml")),
        "start robot file")("out", po::value(&out)->required(), "calibrated robot file to write")(
        "fit", po::value(&fit_text)->default_value("radius,position,steer_offset"),
        "parameters to fit")("global", po::bool_switch(&calibration.global),
                             "search a start with NLopt (GN_CRS2_LM) before Ceres")(
        "window", po::value(&calibration.window_s)->default_value(calibration.window_s),
        "window over which motion is compared (s)")(
        "seed", po::value(&calibration.seed)->default_value(calibration.seed),
        "seed of the global search");
    po::variables_map values;
    if (!ParseCommandLine(args, options, kUsage, &values)) return 0;
    calibration.fit = ParseCalibrationFit(fit_text);

    const RobotParams start = LoadRobotFile(robot_path);
    std::vector<MotionLog> logs;
    for (const std::string& path : log_paths) logs.push_back(LoadMotionLog(path));
    const auto t0 = std::chrono::steady_clock::now();
    CalibrationReport report;
    try {
      report = Calibrate(start, logs, calibration);
    } catch (const std::invalid_argument& e) {
      throw ConfigError(e.what());
    }
    const double fit_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

    if (fs::path(out).has_parent_path()) fs::create_directories(fs::path(out).parent_path());
    RobotParams calibrated = report.calibrated;
    calibrated.name = start.name + "_calibrated";
    WriteFileAtomically(out, RobotFileText(calibrated));
    const std::string stem = (fs::path(out).parent_path() / fs::path(out).stem()).string();
    const std::string text = CalibrationReportText(report, robot_path, logs, fit_seconds);
    WriteFileAtomically(stem + ".report.txt", text);
    WriteFileAtomically(stem + ".residuals.csv", ResidualCsv(report));
    RenderWithGnuplot(stem + ".residuals.gp",
                      ResidualPlotScript(stem + ".residuals.csv", stem + ".residuals.png"),
                      stem + ".gnuplot.log");
    std::printf(
        "%s\ncalibrated robot file: %s\nreport: %s.report.txt, residuals: "
        "%s.residuals.png\n",
        text.c_str(), out.c_str(), stem.c_str(), stem.c_str());
    return 0;
  });
}

}  // namespace serl
