// serl eval: run a policy file on a goal set and report the test protocol's metrics.
#include <cstdio>
#include <filesystem>
#include <optional>

#include "serl/agents/checkpoint.h"
#include "serl/cli/cli_options.h"
#include "serl/evaluation/actor_policy.h"
#include "serl/evaluation/analytic_policy.h"
#include "serl/evaluation/environment_factory.h"
#include "serl/evaluation/test_protocol.h"
#include "serl/io/atomic_file.h"
#include "serl/io/data_paths.h"
#include "serl/io/directory_lock.h"
#include "serl/io/goal_file.h"
#include "serl/io/robot_file.h"

namespace serl {
namespace {

namespace po = boost::program_options;

constexpr char kUsage[] =
    "usage: serl eval --policy FILE [--goals FILE] [--sim ode|kinematic] [--robot FILE]\n"
    "                 [--out DIR]\n"
    "Runs the policy from (0, 0, 0) to every goal (default data/goals/test200.csv) in the\n"
    "environment it was trained in (read from the policy's provenance), prints the success\n"
    "rate and final distances, and writes DIR/summary.json, DIR/goals.csv (per goal),\n"
    "DIR/ccdf.csv (Fig. 5) and DIR/trajectories.csv.";

}  // namespace

int RunEval(const CommandArgs& args) {
  return RunGuarded("eval", [&] {
    std::string policy_path, goals_path, sim, robot_path, out;
    po::options_description options("options");
    options.add_options()("policy", po::value(&policy_path)->required(),
                          "policy file (a run's best.model)")(
        "goals", po::value(&goals_path)->default_value(DataPath("goals/test200.csv")), "goal file")(
        "sim", po::value(&sim), "simulator: ode or kinematic (default: the policy's)")(
        "robot", po::value(&robot_path), "robot file (default: the policy's)")(
        "out", po::value(&out), "write the results into this directory");
    po::variables_map values;
    if (!ParseCommandLine(args, options, kUsage, &values)) return 0;

    const Policy policy = ParsePolicyFile(ReadFile(policy_path), policy_path);
    TrainConfig config = PolicyTrainConfig(policy, policy_path);
    if (values.count("sim")) config.sim = sim;
    const RobotParams robot =
        LoadRobotFile(values.count("robot") ? robot_path : ResolveDataPath(config.robot));
    const std::vector<Pose2> goals = LoadGoalFile(goals_path);
    PoseRegulationEnv env = MakeEnvironment(config, robot, ParseSimKind(config.sim),
                                            ConfigPolicy(config, policy.actor));
    CheckActorFits(policy.actor, env, policy_path);
    const ClassifierConfig classifier = config.Classifier();
    std::optional<DirectoryLock> lock;  // one evaluation per output directory
    if (!out.empty()) lock.emplace(out);
    const TestReport report = RunTestProtocol(env, goals, ControllerPolicy(), classifier, true);

    std::printf("%s on %s (%zu goals, %s simulator)\n", policy_path.c_str(), goals_path.c_str(),
                goals.size(), config.sim.c_str());
    std::printf("  %-28s %8s\n", "metric", "value");
    std::printf("  %-28s %7.1f%%\n", "success (0.05 m, 0.05 rad)", 100 * report.success_rate);
    std::printf("  %-28s %7.1f%%\n", "success at 0.1", 100 * report.success_at_0_1);
    std::printf("  %-28s %7.1f%%\n", "success at 0.2", 100 * report.success_at_0_2);
    std::printf("  %-28s %8.3f\n", "median final linear (m)", report.median_final_lin);
    std::printf("  %-28s %8.3f\n", "p95 final linear (m)", report.p95_final_lin);
    std::printf("  %-28s %8.3f\n", "median final angular (rad)", report.median_final_ang);
    std::printf("  %-28s %8.3f\n", "p95 final angular (rad)", report.p95_final_ang);
    std::printf("  %-28s %8.2f\n", "median time to goal (s)",
                report.median_steps_success * config.env.control_dt_s);
    std::printf("  %-28s %8.3f\n", "effort", report.mean_effort);
    std::printf("  %-28s %8.1f\n", "steering reversals/episode",
                report.steering_reversals_per_episode);
    if (!out.empty()) {
      WriteFilesAtomically(
          {{out + "/summary.json", SummaryJson(report, "  \"policy\": \"" + policy_path + "\"")},
           {out + "/goals.csv", TestEpisodesCsv(report, classifier)},
           {out + "/ccdf.csv", CcdfCsv(report, classifier)},
           {out + "/trajectories.csv", TrajectoriesCsv(report)}});
      std::printf("results in %s/\n", out.c_str());
    }
    return 0;
  });
}

}  // namespace serl
