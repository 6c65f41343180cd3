// The analytic controller (eq. A1) closed-loop on the test protocol, its gain tuning, and
// residual RL's wrapper.
#include "serl/evaluation/analytic_policy.h"

#include <catch2/catch.hpp>
#include <cstdio>

#include "serl/evaluation/environment_factory.h"
#include "serl/evaluation/gain_tuning.h"
#include "serl/evaluation/test_protocol.h"
#include "serl/io/gains_file.h"
#include "serl/io/goal_file.h"
#include "serl/io/train_config.h"

namespace serl {
namespace {

std::vector<Pose2> Test200() {
  return LoadGoalFile(std::string(SERL_TEST_DATA_DIR) + "/goals/test200.csv");
}

AnalyticGains ShippedGains() {
  return LoadGainsFile(std::string(SERL_TEST_DATA_DIR) + "/controllers/analytic.yaml");
}

}  // namespace

TEST_CASE("the analytic controller reaches at least 99% of test200 on both simulators",
          "[apps][analytic]") {
  const RobotParams robot;
  const TrainConfig config;
  for (SimKind sim : {SimKind::kKinematic, SimKind::kOde}) {
    PoseRegulationEnv env = MakeEnvironment(config, robot, sim);
    const TestReport report =
        RunTestProtocol(env, Test200(), AnalyticPolicy(AnalyticController(robot, ShippedGains())),
                        config.Classifier(), false);
    std::printf("analytic on %s: %.1f%% of test200, median %.0f steps to the goal\n",
                sim == SimKind::kOde ? "ode" : "kinematic", 100.0 * report.success_rate,
                report.median_steps_success);
    CHECK(report.success_rate >= 0.99);
  }
}

TEST_CASE("a residual agent that outputs zero drives exactly like the analytic controller",
          "[apps][analytic]") {
  const RobotParams robot;
  TrainConfig config;
  config.analytic = ShippedGains();
  const std::vector<Pose2> goals = {{1.0, 0.5, 1.0}, {-2.0, 1.0, -2.5}};
  PoseRegulationEnv plain = MakeEnvironment(config, robot, SimKind::kOde);
  const TestReport analytic =
      RunTestProtocol(plain, goals, AnalyticPolicy(AnalyticController(robot, config.analytic)),
                      config.Classifier(), true);
  config.residual.enabled = true;
  PoseRegulationEnv residual = MakeEnvironment(config, robot, SimKind::kOde);
  const TestReport zero = RunTestProtocol(
      residual, goals, [](const PoseRegulationEnv&, Action* a) { a->fill(0.0); },
      config.Classifier(), true);
  for (std::size_t g = 0; g < goals.size(); ++g) {
    REQUIRE(zero.trajectories[g].size() == analytic.trajectories[g].size());
    for (std::size_t k = 0; k < zero.trajectories[g].size(); ++k) {
      REQUIRE(zero.trajectories[g][k].x_m == analytic.trajectories[g][k].x_m);
      REQUIRE(zero.trajectories[g][k].theta_rad == analytic.trajectories[g][k].theta_rad);
    }
  }
  CHECK(zero.success_rate == 1.0);
  // A non-zero residual changes the motion.
  const TestReport pushed = RunTestProtocol(
      residual, goals, [](const PoseRegulationEnv&, Action* a) { a->fill(0.5); },
      config.Classifier(), true);
  CHECK(pushed.trajectories[0][5].x_m != analytic.trajectories[0][5].x_m);
}

TEST_CASE("tuning lowers the analytic controller's cost on a small goal set, either law",
          "[apps][analytic]") {
  const RobotParams robot;
  const TrainConfig config;
  PoseRegulationEnv env = MakeEnvironment(config, robot, SimKind::kKinematic);
  const std::vector<Pose2> goals = {{1.5, -1.0, 2.0}, {-1.0, 2.0, -1.0}, {2.5, 0.5, 0.3}};
  const AnalyticLaw law = GENERATE(AnalyticLaw::kProportional, AnalyticLaw::kScrew);
  const AnalyticGains slow{0.3, 0.3, law};
  const TuningResult result =
      TuneAnalyticGains({&env, 1}, goals, config.Classifier(), slow, kMinTuningEvaluations + 10);
  CHECK(result.evaluations <= kMinTuningEvaluations + 10);
  CHECK(result.best_cost < 0.8 * result.start_cost);
  CHECK(result.gains.law == law);  // the gains of the start's law
  auto cost = [&](const AnalyticGains& gains) {
    const TestReport report = RunTestProtocol(
        env, goals, AnalyticPolicy(AnalyticController(robot, gains)), config.Classifier(), false);
    return TuningCost(report, config.env.control_dt_s);
  };
  // The reported cost is the cost of the reported gains.
  CHECK(cost(result.gains) == Approx(result.best_cost));
  // No point of the coarse grid is better: the local search starts from the best of them.
  CHECK(TuningGridGain(0) == Approx(0.1));
  CHECK(TuningGridGain(kTuningGridSteps - 1) == Approx(10.0));
  for (int i = 0; i < kTuningGridSteps; ++i) {
    for (int j = 0; j < kTuningGridSteps; ++j)
      CHECK(result.best_cost <= cost({TuningGridGain(i), TuningGridGain(j), law}));
  }
  CHECK_THROWS_AS(
      TuneAnalyticGains({&env, 1}, goals, config.Classifier(), slow, kMinTuningEvaluations - 1),
      std::invalid_argument);
  CHECK_THROWS_AS(TuneAnalyticGains({}, goals, config.Classifier(), slow, kMinTuningEvaluations),
                  std::invalid_argument);
}

TEST_CASE(
    "episodes spread over two ODE environments are the ones a single one runs, and so are "
    "the tuned gains",
    "[apps][analytic]") {
  const RobotParams robot;
  const TrainConfig config;
  std::vector<PoseRegulationEnv> envs;
  for (int t = 0; t < 2; ++t) envs.push_back(MakeEnvironment(config, robot, SimKind::kOde));
  const std::vector<Pose2> goals = {
      {1.5, -1.0, 2.0}, {-1.0, 2.0, -1.0}, {0.4, 0.1, 0.3}, {2.5, 0.5, -2.8}, {-0.3, -0.6, 1.2}};
  const PolicyFn policy = AnalyticPolicy(AnalyticController(robot, AnalyticGains{}));
  // After other episodes in both, so that neither starts from a fresh environment.
  RunTestProtocol(envs[0], {goals[3]}, policy, config.Classifier(), false);
  const TestReport serial = RunTestProtocol(envs[0], goals, policy, config.Classifier(), false);
  const std::vector<EpisodeResult> spread =
      RunEpisodesAcross(envs, goals, policy, config.Classifier());
  REQUIRE(spread.size() == goals.size());
  for (std::size_t k = 0; k < goals.size(); ++k) {
    INFO("goal " << k);
    CHECK(spread[k].steps == serial.episodes[k].steps);
    CHECK(spread[k].label == serial.episodes[k].label);
    CHECK(spread[k].distances.final_linear_m == serial.episodes[k].distances.final_linear_m);
    CHECK(spread[k].distances.final_angular_rad == serial.episodes[k].distances.final_angular_rad);
  }
  CHECK_THROWS_AS(RunEpisodesAcross({}, goals, policy, config.Classifier()), std::invalid_argument);

  const AnalyticGains slow{0.3, 0.3, AnalyticLaw::kProportional};
  const int evaluations = kMinTuningEvaluations + 2;
  const TuningResult one =
      TuneAnalyticGains({envs.data(), 1}, goals, config.Classifier(), slow, evaluations);
  const TuningResult two = TuneAnalyticGains(envs, goals, config.Classifier(), slow, evaluations);
  CHECK(two.evaluations == one.evaluations);
  CHECK(two.best_cost == one.best_cost);
  CHECK(two.gains.position_gain_per_s == one.gains.position_gain_per_s);
  CHECK(two.gains.heading_gain_per_s == one.gains.heading_gain_per_s);
}

TEST_CASE("the residual presets' base gains are the shipped tuned gains", "[apps][analytic]") {
  for (const char* name : {"residual", "residual_deploy"}) {
    INFO(name);
    const TrainConfig residual = LoadPreset(name);
    CHECK(residual.residual.enabled);
    CHECK(residual.td3.actor_zero_last_layer);
    CHECK(residual.analytic.position_gain_per_s == ShippedGains().position_gain_per_s);
    CHECK(residual.analytic.heading_gain_per_s == ShippedGains().heading_gain_per_s);
  }
}

}  // namespace serl
