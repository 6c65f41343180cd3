// serl compare: learned and analytic controllers on the same goals, in robustness scenarios.
#include <algorithm>
#include <filesystem>
#include <iostream>

#include "serl/agents/checkpoint.h"
#include "serl/agents/lane_pool.h"
#include "serl/cli/cli_options.h"
#include "serl/evaluation/actor_policy.h"
#include "serl/evaluation/comparison_run.h"
#include "serl/evaluation/environment_factory.h"
#include "serl/figures/comparison_figures.h"
#include "serl/figures/gnuplot.h"
#include "serl/io/atomic_file.h"
#include "serl/io/data_paths.h"
#include "serl/io/directory_lock.h"
#include "serl/io/gains_file.h"
#include "serl/io/goal_file.h"
#include "serl/io/policy_provenance.h"
#include "serl/io/robot_file.h"
#include "serl/io/train_config.h"

namespace serl {
namespace {

namespace po = boost::program_options;
namespace fs = std::filesystem;

constexpr char kUsage[] =
    "usage: serl compare [--controller SPEC ...] [--goals FILE]\n"
    "                    [--scenario nominal|mismatch|wheel-fault|noise ...] [--sim "
    "ode|kinematic]\n"
    "                    [--robot FILE] [--plant-robot FILE] [--out DIR] [--plot-goals N]\n"
    "                    [--env NAME=ENV.yaml ...] [--threads N] [--no-minimum-time]\n"
    "SPEC is analytic (the shipped tuned gains), analytic=GAINS.yaml, NAME=analytic=GAINS.yaml\n"
    "(e.g. screw=analytic=data/controllers/screw.yaml), NAME=analytic:CONFIG (the gains and env\n"
    "keys of a preset or config file, e.g. a residual preset's base alone), or NAME=POLICY (a\n"
    "trained policy file; its environment comes from its provenance). Every\n"
    "controller believes the robot file; each scenario changes the simulated robot (default:\n"
    "all four). Prints the table and writes DIR/table.csv, DIR/goals.csv (per goal: time, eq.\n"
    "K10's bound, eq. K11's minimum time), DIR/ccdf.png, DIR/trajectories.png, DIR/success.png.\n"
    "--env NAME=ENV.yaml puts the env: section of ENV.yaml on top of controller NAME's\n"
    "environment (e.g. a steering deadband or a stop tolerance tried on a trained policy).\n"
    "--no-minimum-time skips eq. K11 (about 1 s a goal): no t/opt, no optimum_s.";

ComparedController ParseContender(const std::string& spec) {
  const std::size_t eq = spec.find('=');
  const std::string name = spec.substr(0, eq);
  const std::string file = eq == std::string::npos ? "" : spec.substr(eq + 1);
  ComparedController c;
  c.name = name;
  if (name == "analytic") {
    c.analytic = LoadGainsFile(file.empty() ? DataPath("controllers/analytic.yaml") : file);
    return c;
  }
  if (name.empty() || file.empty())
    throw ConfigError(
        "--controller: expected analytic, analytic=GAINS, NAME=analytic=GAINS, "
        "NAME=analytic:CONFIG or NAME=POLICY, got '" +
        spec + "'");
  constexpr std::string_view kAnalyticGains = "analytic=";
  if (file.rfind(kAnalyticGains, 0) == 0) {
    c.analytic = LoadGainsFile(file.substr(kAnalyticGains.size()));
    return c;
  }
  constexpr std::string_view kAnalyticOn = "analytic:";
  if (file.rfind(kAnalyticOn, 0) == 0) {
    // The analytic controller as a config runs it (e.g. a residual preset's base alone): the
    // config's gains, and its env keys (pose estimate, stop tolerance).
    const std::string config = file.substr(kAnalyticOn.size());
    const std::vector<std::string> presets = ShippedPresets();
    c.config = std::find(presets.begin(), presets.end(), config) != presets.end()
                   ? LoadPreset(config)
                   : LoadPresetWithConfig("ours", false, ResolveDataPath(config));
    c.analytic = c.config.analytic;
    c.config.residual.enabled = false;  // the controller alone, not added to itself as a base
    return c;
  }
  const Policy policy = ParsePolicyFile(ReadFile(file), file);
  c.config = PolicyTrainConfig(policy, file);
  c.actor = policy.actor;
  return c;
}

// --env NAME=FILE: the env: keys of FILE on top of controller NAME's environment, so that what
// surrounds a policy on the robot can be tried without retraining it.
void ApplyEnvOverride(const std::string& spec, std::vector<ComparedController>* contenders) {
  const std::size_t eq = spec.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == spec.size())
    throw ConfigError("--env: expected NAME=ENV.yaml, got '" + spec + "'");
  const std::string name = spec.substr(0, eq);
  const auto c = std::find_if(contenders->begin(), contenders->end(),
                              [&](const ComparedController& x) { return x.name == name; });
  if (c == contenders->end())
    throw ConfigError("--env: no --controller is named '" + name + "' (NAME=ENV.yaml)");
  ApplyEnvAfterTraining(spec.substr(eq + 1), &c->config);
}

}  // namespace

int RunCompare(const CommandArgs& args) {
  return RunGuarded("compare", [&] {
    std::vector<std::string> specs, env_specs, scenario_names;
    std::string goals_path, sim, robot_path, plant_robot_path, out;
    int plot_goals = 6;
    int threads = 0;
    bool no_minimum_time = false;
    po::options_description options("options");
    options.add_options()("controller", po::value(&specs),
                          "analytic[=GAINS], NAME=analytic=GAINS, NAME=analytic:CONFIG or "
                          "NAME=POLICY; repeat "
                          "(default: analytic and the shipped ours_deploy and residual_deploy "
                          "policies, data/policies/)")(
        "goals", po::value(&goals_path)->default_value(DataPath("goals/test200.csv")), "goal file")(
        "scenario", po::value(&scenario_names), "nominal, mismatch, wheel-fault, noise; repeat")(
        "sim", po::value(&sim)->default_value("ode"), "simulator: ode or kinematic")(
        "robot", po::value(&robot_path)->default_value(DataPath("robots/default.yaml")),
        "robot file every controller believes")(
        "plant-robot", po::value(&plant_robot_path),
        "robot file of the simulated robot, which the scenario then alters (default: --robot)")(
        "out", po::value(&out)->default_value("compare"), "output directory")(
        "plot-goals", po::value(&plot_goals)->default_value(6), "goals on the trajectory page")(
        "env", po::value(&env_specs),
        "NAME=ENV.yaml: ENV.yaml's env: keys on top of controller NAME's environment; repeat")(
        "threads", po::value(&threads)->default_value(0),
        "controller and scenario cells run at once (0: all cores)")(
        "no-minimum-time", po::bool_switch(&no_minimum_time), "skip eq. K11's minimum time");
    po::variables_map values;
    if (!ParseCommandLine(args, options, kUsage, &values)) return 0;
    if (specs.empty())
      specs = {"analytic", "ours_deploy=" + DataPath("policies/ours_deploy.policy"),
               "residual_deploy=" + DataPath("policies/residual_deploy.policy")};
    if (scenario_names.empty()) scenario_names = {"nominal", "mismatch", "wheel-fault", "noise"};
    std::vector<Scenario> scenarios;
    for (const std::string& name : scenario_names) {
      Scenario s;
      if (!Parse(name, &s))
        throw ConfigError("--scenario: expected nominal, mismatch, wheel-fault or noise, got '" +
                          name + "'");
      scenarios.push_back(s);
    }
    if (plot_goals < 1) throw ConfigError("--plot-goals: expected a positive number");
    if (threads < 0 || threads > 1024)
      throw ConfigError("--threads: expected 0 (all cores) to 1024, got " +
                        std::to_string(threads));
    ComparisonSetup setup;
    setup.scenarios = std::move(scenarios);
    setup.robot = LoadRobotFile(robot_path);
    setup.goals = LoadGoalFile(goals_path);
    setup.plant_robot_path = plant_robot_path;
    setup.sim = ParseSimKind(sim);
    setup.threads = threads > 0 ? threads : HardwareThreads();
    setup.minimum_time = !no_minimum_time;
    std::vector<std::string> names;
    for (const std::string& spec : specs) {
      setup.controllers.push_back(ParseContender(spec));
      if (std::find(names.begin(), names.end(), setup.controllers.back().name) != names.end())
        throw ConfigError("--controller: the name '" + setup.controllers.back().name +
                          "' is given twice (NAME=FILE names a policy)");
      names.push_back(setup.controllers.back().name);
    }
    for (const std::string& spec : env_specs) ApplyEnvOverride(spec, &setup.controllers);
    // A policy must still read what its environment gives, checked before any cell runs.
    for (const ComparedController& c : setup.controllers)
      if (c.actor)
        CheckActorFits(*c.actor, MakeEnvironment(c.config, setup.robot, setup.sim), c.name);

    const DirectoryLock lock(out);  // one comparison per output directory
    const ComparisonResult result = RunComparison(setup, std::cout);
    const std::string text = ComparisonTableText(result.rows) + TimeReferencesText(result);
    std::cout << "\n" << out << " on " << goals_path << ", " << sim << " simulator\n" << text;
    WriteFilesAtomically(
        {{(fs::path(out) / "table.csv").string(), ComparisonTableCsv(result.rows)},
         {(fs::path(out) / "goals.csv").string(),
          GoalsCsv(result.rows, setup.goals, result.bound_s, result.optimum.time_s)},
         {(fs::path(out) / "table.txt").string(), text}});
    RenderWithGnuplot((fs::path(out) / "figures.gp").string(),
                      ComparisonFigures(result.rows, names, scenario_names, setup.goals, plot_goals,
                                        setup.robot, out),
                      (fs::path(out) / "gnuplot.log").string());
    std::cout << "figures: " << out << "/ccdf.png, trajectories.png, success.png\n";
    return 0;
  });
}

}  // namespace serl
