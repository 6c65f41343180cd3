// serl check-env: Gymnasium-style checks of the pose-regulation environment.
#include <cstdio>

#include "serl/cli/cli_options.h"
#include "serl/dynamics/env_checker.h"
#include "serl/io/data_paths.h"
#include "serl/io/robot_file.h"
#include "serl/io/sim_kind.h"

namespace serl {
namespace {

namespace po = boost::program_options;

constexpr char kUsage[] =
    "usage: serl check-env [--sim ode|kinematic] [--robot FILE] [--seed N] [--episodes N]\n"
    "                      [--wheel-reference com|ik] [--observation paper|paper_steer]\n"
    "Checks the environment as Gymnasium's check_env would: sizes, action decoding, finite and\n"
    "bounded observations and rewards over random rollouts, determinism for a seed, success\n"
    "termination and truncation at the step limit. Exits 1 if any check fails.";

}  // namespace

int RunCheckEnv(const CommandArgs& args) {
  return RunGuarded("check-env", [&] {
    std::string sim_name, robot_path, reference_name, layout_name;
    EnvCheckerOptions checker;
    po::options_description options("options");
    options.add_options()("sim", po::value(&sim_name)->default_value("ode"),
                          "simulator: ode or kinematic")(
        "robot", po::value(&robot_path)->default_value(DataPath("robots/default.yaml")),
        "robot file")("seed", po::value(&checker.seed)->default_value(1),
                      "seed of goals, actions and noise")(
        "episodes", po::value(&checker.random_episodes)->default_value(3),
        "random-action episodes")("wheel-reference",
                                  po::value(&reference_name)->default_value("com"),
                                  "wheel reference of observation and reward: com or ik")(
        "observation", po::value(&layout_name)->default_value("paper"),
        "observation layout: paper (14) or paper_steer (22)");
    po::variables_map values;
    if (!ParseCommandLine(args, options, kUsage, &values)) return 0;
    RequireOptionInRange("episodes", checker.random_episodes, 1, 10000);

    EnvConfig config;
    if (!Parse(reference_name, &config.wheel_reference))
      throw ConfigError("--wheel-reference: expected com or ik, got '" + reference_name + "'");
    if (!Parse(layout_name, &config.observation))
      throw ConfigError("--observation: expected paper or paper_steer, got '" + layout_name + "'");
    const RobotParams robot = LoadRobotFile(robot_path);
    PoseRegulationEnv env(MakeSimulator(ParseSimKind(sim_name), robot), robot, config);

    bool all_passed = true;
    std::printf("%-34s %-6s %s\n", "check", "result", "detail");
    for (const EnvCheck& check : CheckEnvironment(env, checker)) {
      std::printf("%-34s %-6s %s\n", check.name.c_str(), check.passed ? "ok" : "FAIL",
                  check.detail.c_str());
      all_passed = all_passed && check.passed;
    }
    std::printf("%s\n", all_passed ? "all checks passed" : "some checks FAILED");
    return all_passed ? 0 : 1;
  });
}

}  // namespace serl
