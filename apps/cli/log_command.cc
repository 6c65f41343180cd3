// serl log: drive a simulated robot with exciting wheel commands and record a calibration log.
#include <cstdio>

#include "serl/cli/cli_options.h"
#include "serl/dynamics/excitation.h"
#include "serl/io/atomic_file.h"
#include "serl/io/data_paths.h"
#include "serl/io/motion_log_file.h"
#include "serl/io/plant_file.h"
#include "serl/io/robot_file.h"
#include "serl/io/sim_kind.h"

namespace serl {
namespace {

namespace po = boost::program_options;

constexpr char kUsage[] =
    "usage: serl log [--sim ode|kinematic] [--robot FILE] [--plant-robot FILE] [--mismatch FILE]\n"
    "                [--excitation sweep|icr|trail|random] [--seconds T] [--seed N] --out LOG.csv\n"
    "Drives the robot of the robot file (or of --plant-robot, the simulated robot's own file),\n"
    "as the mismatch file alters it, from rest with exciting wheel commands computed from the\n"
    "robot file, and records the calibration log\n"
    "(docs/file-formats.md \"Calibration logs\") at 20 Hz. sweep: consistent twists, gentle\n"
    "enough for a real robot; icr: consistent rotations about many centres (the robot's, each\n"
    "wheel's, points around it) and crabs; trail: each wheel in turn coasts, steered 30° off\n"
    "its motion, while the others drive: its encoder shows its true direction where a robot\n"
    "that slips hides it (it scrubs sideways); random: wheels that disagree on purpose, which\n"
    "determines all 16 wheel parameters on the kinematic simulator (a real or ODE robot slips).";

}  // namespace

int RunLog(const CommandArgs& args) {
  return RunGuarded("log", [&] {
    std::string sim_name, robot_path, plant_robot_path, mismatch_path, excitation_name, out;
    double seconds = 120.0;
    std::uint64_t seed = 1;
    po::options_description options("options");
    options.add_options()("sim", po::value(&sim_name)->default_value("ode"),
                          "simulator: ode or kinematic")(
        "robot", po::value(&robot_path)->default_value(DataPath("robots/default.yaml")),
        "robot file the commands are computed from")(
        "plant-robot", po::value(&plant_robot_path),
        "the simulated robot's own file (default: --robot); e.g. the truth, with --robot a "
        "calibrated file")("mismatch", po::value(&mismatch_path),
                           "mismatch file: how the simulated robot differs")(
        "excitation", po::value(&excitation_name)->default_value("sweep"),
        "sweep, icr, trail or random")("seconds", po::value(&seconds)->default_value(120.0),
                                       "log length (s)")("seed", po::value(&seed)->default_value(1),
                                                         "seed of the excitation and sensor noise")(
        "out", po::value(&out)->required(), "log file to write (CSV)");
    po::variables_map values;
    if (!ParseCommandLine(args, options, kUsage, &values)) return 0;
    RequireOutputFile("out", out);
    Excitation excitation;
    if (!Parse(excitation_name, &excitation))
      throw ConfigError("--excitation: expected sweep, icr, trail or random, got '" +
                        excitation_name + "'");
    RequireOptionInRange("seconds", seconds, 1.0, 86400.0);

    const RobotParams robot = LoadRobotFile(robot_path);
    const RobotParams plant_robot =
        plant_robot_path.empty() ? robot : LoadRobotFile(plant_robot_path);
    const PlantOptions plant =
        mismatch_path.empty() ? PlantOptions{} : LoadPlantFile(mismatch_path);
    const OdeConfig ode;
    const std::unique_ptr<Simulator> simulator =
        MakeSimulator(ParseSimKind(sim_name), plant_robot, plant, ode);
    const SwerveKinematics kinematics(robot);
    constexpr double kControlDt_s = 0.05;
    const MotionLog log =
        RecordMotionLog(*simulator, ExcitationSchedule(excitation, kinematics, seconds, seed),
                        seconds, kControlDt_s, ode.physics_dt_s, seed);
    WriteFileAtomically(out, MotionLogText(log));
    std::printf("%s: %zu rows, %.1f s on the %s robot (%s%s%s), %s excitation, seed %llu\n",
                out.c_str(), log.samples.size(), log.samples.back().t_s, sim_name.c_str(),
                (plant_robot_path.empty() ? robot_path : plant_robot_path).c_str(),
                mismatch_path.empty() ? "" : " + ", mismatch_path.c_str(), excitation_name.c_str(),
                static_cast<unsigned long long>(seed));
    return 0;
  });
}

}  // namespace serl
