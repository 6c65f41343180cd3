// serl tune: tune the analytic controller's gains on a goal set with NLopt.
#include <cstdio>

#include "serl/cli/cli_options.h"
#include "serl/cli/command_steps.h"
#include "serl/io/data_paths.h"
#include "serl/io/gains_file.h"
#include "serl/io/goal_file.h"
#include "serl/io/robot_file.h"

namespace serl {
namespace {

namespace po = boost::program_options;

constexpr char kUsage[] =
    "usage: serl tune --controller analytic [--goals FILE] [--sim ode|kinematic]\n"
    "                 [--robot FILE] [--start GAINS.yaml] [--evaluations N] [--threads N]\n"
    "                 --out GAINS.yaml\n"
    "Tunes the analytic controller's gains (eq. A1, or A2 if the start's law is screw) to\n"
    "minimize the mean over the goals of t_end + 20 [missed] + 10 (d_lin + d_ang) (seconds), on\n"
    "the simulated robot of the robot file: a 5 x 5 grid log-spaced over [0.1, 10] /s, then\n"
    "NLopt's BOBYQA (derivative-free, bounded) from the best of the grid and the start. Writes\n"
    "the gains and the start's law. The goals' episodes run on --threads cores at once; the\n"
    "gains are the same for any number.";

static_assert(kTuningGridSteps == 5, "kUsage describes the grid");

}  // namespace

int RunTune(const CommandArgs& args) {
  return RunGuarded("tune", [&] {
    std::string controller, goals_path, sim, robot_path, start_path, out;
    int evaluations = 60, threads = 0;
    po::options_description options("options");
    options.add_options()("controller", po::value(&controller)->required(), "analytic")(
        "goals", po::value(&goals_path)->default_value(DataPath("goals/tune20.csv")), "goal file")(
        "sim", po::value(&sim)->default_value("ode"), "simulator: ode or kinematic")(
        "robot", po::value(&robot_path)->default_value(DataPath("robots/default.yaml")),
        "robot file")("start", po::value(&start_path), "gains to start from (default: 1, 1)")(
        "evaluations", po::value(&evaluations)->default_value(60),
        "runs of the goal set, the grid's included")(
        "threads", po::value(&threads)->default_value(0), "episodes run at once (0: all cores)")(
        "out", po::value(&out)->required(), "gains file to write");
    po::variables_map values;
    if (!ParseCommandLine(args, options, kUsage, &values)) return 0;
    RequireOutputFile("out", out);
    RequireOptionInRange("threads", threads, 0, 1024);
    if (controller != "analytic")
      throw ConfigError("--controller: only 'analytic' has gains to tune, got '" + controller +
                        "'");
    if (evaluations < kMinTuningEvaluations)
      throw ConfigError("--evaluations: expected at least " +
                        std::to_string(kMinTuningEvaluations) +
                        " (the start, the grid and one more), got " + std::to_string(evaluations));
    TuningStep step{robot_path,  goals_path,
                    sim,         start_path.empty() ? AnalyticGains{} : LoadGainsFile(start_path),
                    evaluations, out,
                    threads};
    RunTuningStep(LoadRobotFile(robot_path), LoadGoalFile(goals_path), step);
    return 0;
  });
}

}  // namespace serl
