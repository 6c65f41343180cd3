// serl calibrate: fit the kinematic model's wheel parameters to logs (Ceres, NLopt --global).
#include <cstdio>

#include "serl/cli/cli_options.h"
#include "serl/cli/command_steps.h"
#include "serl/figures/calibration_report.h"
#include "serl/io/data_paths.h"
#include "serl/io/motion_log_file.h"
#include "serl/io/robot_file.h"

namespace serl {
namespace {

namespace po = boost::program_options;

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

    CalibrationStep step;
    step.start_path = robot_path;
    step.options = calibration;
    step.strict = strict;
    step.out = out;
    const RobotParams start = LoadRobotFile(robot_path);
    const LogColumnMap columns = ParseLogColumnMap(columns_text, "--columns");
    for (const std::string& path : log_paths) step.logs.push_back(LoadMotionLog(path, columns));
    if (!validate_path.empty()) step.held_out = LoadMotionLog(validate_path, columns);
    RunCalibrationStep(start, step);
    return 0;
  });
}

}  // namespace serl
