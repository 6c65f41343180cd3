// The evaluation phase's episodes on several threads: the bits of one.
#include "serl/training/episodes_in_order.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <stdexcept>

#include "serl/evaluation/environment_factory.h"
#include "serl/io/train_config.h"

namespace serl {
namespace {

// A policy whose commands depend on everything it observes (so on goal and seed), and that
// reaches some goals and drifts off others: the labels vary.
void Squash(const PoseRegulationEnv& env, Action* action) {
  const Eigen::VectorXd& obs = env.Observation();
  for (int j = 0; j < kActionSize; ++j) (*action)[j] = std::tanh(obs[j % obs.size()] - 0.3);
}

struct Phase {
  std::vector<EpisodeResult> results;
  std::uint64_t next_draw;  // the rng's next value after the phase
};

// Episodes on `lane_count` kinematic environments until `stop_after` have been recorded.
Phase RunPhase(int lane_count, int stop_after) {
  TrainConfig config;
  config.env.max_steps = 60;
  std::vector<PoseRegulationEnv> envs;
  for (int k = 0; k < lane_count; ++k)
    envs.push_back(MakeEnvironment(config, RobotParams{}, SimKind::kKinematic));
  std::vector<EpisodeLane> lanes;
  for (PoseRegulationEnv& env : envs) lanes.push_back({&env, Squash});
  Rng rng(42);
  Phase phase;
  RunEpisodesInOrder(
      lanes, rng,
      [](Rng& r) {
        std::uniform_real_distribution<double> u(-1.0, 1.0);
        const double x = u(r), y = u(r), theta = u(r);
        return Pose2{x, y, theta};
      },
      config.Classifier(),
      [&](const EpisodeResult& r) {
        phase.results.push_back(r);
        return static_cast<int>(phase.results.size()) < stop_after;
      });
  phase.next_draw = rng();
  return phase;
}

}  // namespace

TEST_CASE(
    "Episodes run in order on several threads are the bits of one thread, the draws of "
    "those past the end given back",
    "[apps][training]") {
  const int stop_after = GENERATE(1, 2, 3, 5);
  const int lane_count = GENERATE(2, 3);
  CAPTURE(stop_after, lane_count);
  const Phase one = RunPhase(1, stop_after);
  const Phase many = RunPhase(lane_count, stop_after);
  REQUIRE(one.results.size() == static_cast<std::size_t>(stop_after));
  REQUIRE(many.results.size() == one.results.size());
  for (std::size_t k = 0; k < one.results.size(); ++k) {
    CAPTURE(k);
    CHECK(many.results[k].goal.x_m == one.results[k].goal.x_m);
    CHECK(many.results[k].goal.theta_rad == one.results[k].goal.theta_rad);
    CHECK(many.results[k].steps == one.results[k].steps);
    CHECK(many.results[k].label == one.results[k].label);
    CHECK(many.results[k].distances.final_linear_m == one.results[k].distances.final_linear_m);
    CHECK(many.results[k].episode_return == one.results[k].episode_return);
  }
  CHECK(many.next_draw == one.next_draw);
  // The goals differ from one episode to the next (the test would not see a mix-up otherwise).
  if (stop_after > 1) CHECK(one.results[0].goal.x_m != one.results[1].goal.x_m);
}

TEST_CASE("An episode that throws on another thread stops the phase with its error",
          "[apps][training]") {
  TrainConfig config;
  std::vector<PoseRegulationEnv> envs;
  for (int k = 0; k < 2; ++k)
    envs.push_back(MakeEnvironment(config, RobotParams{}, SimKind::kKinematic));
  const PolicyFn fails = [](const PoseRegulationEnv&, Action*) {
    throw std::runtime_error("policy failed");
  };
  const std::vector<EpisodeLane> lanes{{&envs[0], Squash}, {&envs[1], fails}};
  Rng rng(1);
  int recorded = 0;
  CHECK_THROWS_WITH(RunEpisodesInOrder(
                        lanes, rng,
                        [](Rng&) {
                          return Pose2{1.0, 0.0, 0.0};
                        },
                        config.Classifier(),
                        [&](const EpisodeResult&) {
                          ++recorded;
                          return true;
                        }),
                    "policy failed");
  CHECK(recorded == 0);
  CHECK_THROWS_AS(RunEpisodesInOrder(
                      {}, rng, [](Rng&) { return Pose2{}; }, config.Classifier(),
                      [](const EpisodeResult&) { return false; }),
                  std::invalid_argument);
}

}  // namespace serl
