#include "serl/dynamics/env_checker.h"

#include <cmath>
#include <random>
#include <sstream>

#include "serl/control/action_codec.h"
#include "serl/kinematics/angle.h"

namespace serl {
namespace {

struct Rollout {
  std::vector<Eigen::VectorXd> observations;
  std::vector<double> rewards;
  bool finite{true};
  double max_abs_observation{0.0};
  int steps{0};
};

Action RandomAction(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  Action a;
  for (double& x : a) x = uniform(rng);
  return a;
}

Pose2 RandomGoal(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> position(-3.0, 3.0);
  std::uniform_real_distribution<double> heading(-kPi, kPi);
  const double x = position(rng), y = position(rng);
  return {x, y, heading(rng)};
}

// One episode of actions drawn from `action_seed`, recording everything it returns.
Rollout Run(PoseRegulationEnv& env, const Pose2& goal, std::uint64_t seed,
            std::uint64_t action_seed) {
  std::mt19937_64 rng(action_seed);
  Rollout r;
  auto record = [&r](const Eigen::VectorXd& o) {
    r.observations.push_back(o);
    r.finite = r.finite && o.allFinite();
    r.max_abs_observation = std::max(r.max_abs_observation, o.cwiseAbs().maxCoeff());
  };
  record(env.Reset(goal, seed));
  for (;;) {
    const StepResult& step = env.Step(RandomAction(rng));
    ++r.steps;
    record(env.Observation());
    r.rewards.push_back(step.reward);
    r.finite = r.finite && std::isfinite(step.reward);
    if (step.terminated || step.truncated) break;
  }
  return r;
}

EnvCheck Check(std::string name, bool passed, const std::string& detail) {
  return {std::move(name), passed, detail};
}

}  // namespace

std::vector<EnvCheck> CheckEnvironment(PoseRegulationEnv& env, const EnvCheckerOptions& options) {
  std::vector<EnvCheck> checks;
  std::mt19937_64 rng(options.seed);
  const int expected_size = env.config().observation == ObservationLayout::kPaper ? 14 : 22;

  const Eigen::VectorXd& first = env.Reset(RandomGoal(rng), options.seed);
  checks.push_back(Check("observation size",
                         first.size() == expected_size && env.ObservationSize() == expected_size,
                         "reset returned " + std::to_string(first.size()) + " values, layout " +
                             std::string(ToString(env.config().observation)) + " has " +
                             std::to_string(expected_size)));
  checks.push_back(Check("action size", env.ActionSize() == 12,
                         std::to_string(env.ActionSize()) + " = 4 wheels x (speed, sin, cos)"));

  // Decoded commands stay within the motor limits, also for actions outside [-1, 1].
  {
    const RobotParams& robot = env.kinematics().robot();
    bool within = true;
    for (int k = 0; k < 200 && within; ++k) {
      Action a = RandomAction(rng);
      for (double& x : a) x *= 3.0;
      const WheelCommands commands =
          DecodeAction(a, robot, env.config().action_speed_gain, env.sensed_state().wheels);
      for (std::size_t i = 0; i < kNumWheels; ++i) {
        within = within &&
                 std::abs(commands[i].spin_rate_radps * robot.wheels[i].radius_m) <=
                     robot.limits.wheel_speed_mps * (1 + 1e-12) &&
                 commands[i].steer_rad >= -kPi && commands[i].steer_rad < kPi;
      }
    }
    checks.push_back(
        Check("action decoding within limits", within, "200 random actions scaled to [-3, 3]"));
  }

  // Random rollouts: finite and bounded.
  {
    bool finite = true;
    double max_abs = 0.0;
    int steps = 0;
    for (int e = 0; e < options.random_episodes; ++e) {
      const Rollout r = Run(env, RandomGoal(rng), options.seed + e, rng());
      finite = finite && r.finite;
      max_abs = std::max(max_abs, r.max_abs_observation);
      steps += r.steps;
    }
    std::ostringstream detail;
    detail << steps << " random steps, max |observation| " << max_abs << " (clip "
           << env.config().observation_clip << ")";
    checks.push_back(Check("finite observations and rewards", finite, detail.str()));
    checks.push_back(Check("observations within bounds", max_abs <= env.config().observation_clip,
                           detail.str()));
  }

  // Same goal, seed and actions give the same trajectory, bit for bit, also after other episodes.
  {
    const Pose2 goal = RandomGoal(rng);
    const std::uint64_t action_seed = rng();
    const Rollout a = Run(env, goal, options.seed, action_seed);
    Run(env, RandomGoal(rng), options.seed + 7, rng());
    const Rollout b = Run(env, goal, options.seed, action_seed);
    const bool same = a.observations == b.observations && a.rewards == b.rewards;
    checks.push_back(Check(
        "reset/step determinism", same,
        std::to_string(a.steps) + " and " + std::to_string(b.steps) + " steps from the same seed"));
  }

  // A goal at the start pose is reached at once: terminated, not truncated.
  {
    env.Reset(Pose2{}, options.seed);
    const StepResult& step = env.Step(Action{});
    checks.push_back(Check("success terminates", step.terminated && !step.truncated,
                           "goal at the start pose, one zero action"));
  }

  // Standing still toward a far goal is truncated exactly at the step limit.
  {
    env.Reset(Pose2{3.0, 3.0, 1.0}, options.seed);
    Action stand_still{};
    for (std::size_t i = 0; i < kNumWheels; ++i) stand_still[3 * i + 2] = 1.0;  // β = 0, speed 0
    int steps = 0;
    StepResult last;
    do {
      last = env.Step(stand_still);
      ++steps;
    } while (!last.terminated && !last.truncated && steps <= env.config().max_steps);
    checks.push_back(Check("truncation at the step limit",
                           last.truncation == Truncation::kTimeLimit && !last.terminated &&
                               steps == env.config().max_steps,
                           "truncated after " + std::to_string(steps) + " steps, limit " +
                               std::to_string(env.config().max_steps)));
  }
  return checks;
}

}  // namespace serl
