// serl: learn and compare pose-regulation controllers for a 4WS4WD robot.
#include <cstdio>
#include <string>
#include <string_view>

#include "serl/agents/float_environment.h"
#include "serl/cli/command.h"

namespace {

struct Subcommand {
  std::string_view name;
  int (*run)(const serl::CommandArgs&);
  std::string_view summary;
};

constexpr Subcommand kSubcommands[] = {
    {"train", serl::RunTrain,
     "train an agent (preset ours, bl, bl_dm, bl_epn, paper, residual) into a run dir"},
    {"eval", serl::RunEval, "run a policy file on a goal set (the test protocol)"},
    {"goals", serl::RunGoals, "make a test goal set"},
    {"plot", serl::RunPlot, "render a run's figures (PNG, gnuplot), several runs compared"},
    {"sweep", serl::RunSweep, "many training runs (presets x seeds) from a sweep file, a table"},
    {"compare", serl::RunCompare,
     "learned vs analytic controllers on the same goals, in robustness scenarios"},
    {"commission", serl::RunCommission,
     "a new robot from its logs: calibrate, tune, train in the model, verify on ODE, report"},
    {"tune", serl::RunTune, "tune the analytic controller's gains on a goal set (NLopt)"},
    {"log", serl::RunLog,
     "drive a simulated robot with exciting commands, record a calibration log"},
    {"calibrate", serl::RunCalibrate,
     "fit the robot file's wheel parameters to logs (Ceres, NLopt)"},
    {"drive", serl::RunDrive, "drive the robot with a constant body twist through the IK"},
    {"export", serl::RunExport, "write a policy as an ONNX model or a plain C++ header"},
    {"act", serl::RunAct, "a policy's actions for rows of observations (batch inference)"},
    {"check-env", serl::RunCheckEnv, "check the pose-regulation environment (like check_env)"},
};

void PrintHelp() {
  std::printf(
      "usage: serl <command> [options]   (serl <command> --help for its options)\n\n"
      "Learns and compares pose-regulation controllers for a four-wheel-steering,\n"
      "four-wheel-driving robot (TD3 with Episodic Noise and a Difficulty Manager).\n\n"
      "commands:\n");
  for (const Subcommand& c : kSubcommands)
    std::printf("  %-12s %.*s\n", std::string(c.name).c_str(), static_cast<int>(c.summary.size()),
                c.summary.data());
}

}  // namespace

int main(int argc, char** argv) {
  serl::FlushSubnormalsOnThisThread();  // before any thread starts: they inherit it
  if (argc < 2) {
    PrintHelp();
    return 2;
  }
  const std::string_view name = argv[1];
  if (name == "--help" || name == "-h" || name == "help") {
    PrintHelp();
    return 0;
  }
  for (const Subcommand& c : kSubcommands) {
    if (c.name == name) return c.run(serl::CommandArgs(argv + 2, argv + argc));
  }
  std::fprintf(stderr, "serl: unknown command '%s'\n\n", argv[1]);
  PrintHelp();
  return 2;
}
