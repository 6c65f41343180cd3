#include "serl/training/goal_relabeling.h"

#include <catch2/catch.hpp>

#include "serl/dynamics/simulator_factory.h"
#include "serl/io/train_config.h"
#include "support/allocation_counter.h"

namespace serl {
namespace {

PoseRegulationEnv SmallEnv(int max_steps) {
  EnvConfig config = TrainingEnvDefaults();
  config.max_steps = max_steps;
  const RobotParams robot;
  return PoseRegulationEnv(MakeSimulator(SimKind::kKinematic, robot), robot, config);
}

ReplayConfig Uniform() {
  ReplayConfig c;
  c.prioritized = false;
  c.capacity = 10000;
  return c;
}

// One episode (to the time limit) of a slow crab toward a far goal, recorded; the poses after
// each step into `poses`, if given.
void DriveEpisode(PoseRegulationEnv& env, GoalRelabeler& relabeler,
                  std::vector<Pose2>* poses = nullptr) {
  env.Reset(Pose2{3.0, 2.0, 1.0}, 1);
  relabeler.StartEpisode();
  for (int t = 0;; ++t) {
    Action a;
    for (std::size_t i = 0; i < kNumWheels; ++i) {
      a[3 * i] = 0.3;
      a[3 * i + 1] = std::sin(0.02 * t);
      a[3 * i + 2] = std::cos(0.02 * t);
    }
    const StepResult& step = env.Step(a);
    relabeler.RecordStep(a, step);
    if (poses != nullptr) poses->push_back(env.Snapshot().state.pose);
    if (step.terminated || step.truncated) return;
  }
}

TEST_CASE("Future relabeling stores k copies of each step toward later poses",
          "[apps][training][relabel]") {
  PoseRegulationEnv env = SmallEnv(20);
  RelabelConfig config;
  config.strategy = RelabelStrategy::kFuture;
  config.ratio = 3;
  GoalRelabeler relabeler(config, env, 5);
  ReplayBuffer<float> replay(env.ObservationSize(), kActionSize, Uniform(), 6);
  DriveEpisode(env, relabeler);
  relabeler.AddRelabeled(&replay);
  REQUIRE(replay.size() == 20 * 3);
  const auto s = replay.Save();
  // Each copy's goal is a pose reached at or after its next state, so the robot's normalized
  // distance to it (observation 0) never grows past its start, and the copies of the last step
  // are all toward the pose it ended in: terminated, with a zero distance.
  for (int k = 0; k < 3; ++k) {
    const int last = 19 * 3 + k;
    CHECK(s.terminated[last] == 1);
    CHECK(s.next_observations(0, last) == 0.0f);
  }
  int terminated = 0;
  for (std::int64_t i = 0; i < replay.size(); ++i) {
    terminated += s.terminated[i];
    CHECK(s.observations(0, i) <= 1.0f + 1e-6f);
    CHECK(std::isfinite(s.rewards[i]));
  }
  // Goals a step or a few ahead terminate, those farther on do not.
  CHECK(terminated >= 3);
  CHECK(terminated < replay.size());
}

TEST_CASE("Final relabeling stores one copy of each step toward the episode's last pose",
          "[apps][training][relabel]") {
  PoseRegulationEnv env = SmallEnv(12);
  RelabelConfig config;
  config.strategy = RelabelStrategy::kFinal;
  config.ratio = 5;  // not used by final
  GoalRelabeler relabeler(config, env, 5);
  ReplayBuffer<float> replay(env.ObservationSize(), kActionSize, Uniform(), 6);
  std::vector<Pose2> poses;
  DriveEpisode(env, relabeler, &poses);
  const Pose2 end = poses.back();
  relabeler.AddRelabeled(&replay);
  REQUIRE(replay.size() == 12);
  const auto s = replay.Save();
  // Every copy's goal is the last pose: a step terminates exactly when it ends within the
  // goal tolerances of it, the last one at distance 0.
  for (int t = 0; t < 12; ++t) {
    const bool near = LinearDistance(poses[t], end) < 0.05 && AngularDistance(poses[t], end) < 0.05;
    CHECK(s.terminated[t] == (near ? 1 : 0));
  }
  CHECK(s.terminated[5] == 0);
  CHECK(s.next_observations(0, 11) == 0.0f);
  CHECK(s.observations(0, 0) == 1.0f);         // the start, at its own initial distance
  CHECK(std::hypot(end.x_m, end.y_m) > 0.05);  // the robot did move past the tolerance
}

TEST_CASE("Relabeling an episode allocates nothing", "[apps][training][relabel]") {
  PoseRegulationEnv env = SmallEnv(30);
  RelabelConfig config;
  config.strategy = RelabelStrategy::kFuture;
  GoalRelabeler relabeler(config, env, 5);
  ReplayBuffer<float> replay(env.ObservationSize(), kActionSize, Uniform(), 6);
  DriveEpisode(env, relabeler);
  testing::AllocationCounter counter;
  relabeler.AddRelabeled(&replay);
  DriveEpisode(env, relabeler);
  relabeler.AddRelabeled(&replay);
  CHECK(counter.count() == 0);
}

}  // namespace
}  // namespace serl
