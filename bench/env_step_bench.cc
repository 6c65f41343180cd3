// Control steps per second of PoseRegulationEnv on each simulator (20 Hz control, 5 ms physics),
// one line per simulator for scripts:
//   env_step sim=ode steps_per_s=N us_per_step=M
// plus, for reference, a bare ODE world of the same robot stepped without the environment.
#include <chrono>
#include <cstdio>
#include <random>
#include <vector>

#include "bench_args.h"
#include "serl/agents/float_environment.h"
#include "serl/control/action_codec.h"
#include "serl/dynamics/kinematic_simulator.h"
#include "serl/dynamics/ode_simulator.h"
#include "serl/dynamics/pose_regulation_env.h"
#include "serl/dynamics/simulator_factory.h"

namespace serl {
namespace {

using Clock = std::chrono::steady_clock;

// Actions drawn ahead of time so the timing holds the environment only. "random": each of the
// 12 values uniform in [-1, 1], so the wheels fight each other (early exploration); "ik": the
// inverse kinematics of a random body twist, so the wheels agree (a policy that drives well).
std::vector<Action> MakeActions(int count, bool consistent, const RobotParams& robot) {
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const SwerveKinematics kinematics(robot);
  std::vector<Action> actions(count);
  for (Action& a : actions) {
    if (!consistent) {
      for (double& x : a) x = u(rng);
      continue;
    }
    const Twist2 V = kinematics.Desaturate({u(rng), u(rng), u(rng)});
    for (std::size_t i = 0; i < kNumWheels; ++i) {
      const Eigen::Vector2d v = kinematics.ContactVelocity(V, i);
      a[3 * i] = v.norm() / robot.limits.wheel_speed_mps;
      a[3 * i + 1] = v.y() / std::max(v.norm(), 1e-9);
      a[3 * i + 2] = v.x() / std::max(v.norm(), 1e-9);
    }
  }
  return actions;
}

// Episodes of random actions toward random goals; a new action every 20 steps, as an exploring
// policy's actions stay correlated.
double MeasureEnv(PoseRegulationEnv& env, int total_steps, bool consistent) {
  const std::vector<Action> actions =
      MakeActions(total_steps / 20 + 1, consistent, env.kinematics().robot());
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> goal(-3.0, 3.0);
  int steps = 0;
  const auto start = Clock::now();
  while (steps < total_steps) {
    env.Reset(Pose2{goal(rng), goal(rng), goal(rng)}, steps);
    for (;;) {
      const StepResult& r = env.Step(actions[steps / 20]);
      if (++steps >= total_steps || r.terminated || r.truncated) break;
    }
  }
  return std::chrono::duration<double>(Clock::now() - start).count();
}

void Report(const char* what, const char* sim, const char* actions, int steps, double seconds) {
  std::printf("%s sim=%s actions=%s steps_per_s=%.0f us_per_step=%.2f\n", what, sim, actions,
              steps / seconds, 1e6 * seconds / steps);
}

}  // namespace
}  // namespace serl

int main(int argc, char** argv) {
  using namespace serl;
  const BenchArgs args(argc, argv, "usage: env_step_bench [steps (40000)]");
  const int steps = args.Integer(1, "steps", 40000, 100, 100000000);
  FlushSubnormalsOnThisThread();
  const RobotParams robot;
  for (const bool consistent : {false, true}) {
    const char* load = consistent ? "ik" : "random";
    {
      // The bare simulator under the same commands: what the environment adds is the difference.
      OdeSimulator sim(robot);
      const auto actions = MakeActions(steps / 20 + 1, consistent, robot);
      std::vector<WheelCommands> commands;
      for (const Action& a : actions)
        commands.push_back(DecodeAction(a, robot, 1.0, WheelStates{}));
      const auto start = Clock::now();
      for (int k = 0; k < steps; ++k) {
        if (k % 400 == 0) sim.Reset(Pose2{}, k);
        sim.Command(commands[k / 20]);
        sim.Advance(0.05);
      }
      Report("sim_step", "ode", load, steps,
             std::chrono::duration<double>(Clock::now() - start).count());
    }
    for (const bool ode : {true, false}) {
      std::unique_ptr<Simulator> sim =
          MakeSimulator(ode ? SimKind::kOde : SimKind::kKinematic, robot);
      PoseRegulationEnv env(std::move(sim), robot, EnvConfig{});
      Report("env_step", ode ? "ode" : "kinematic", load, steps,
             MeasureEnv(env, steps, consistent));
    }
  }
  return 0;
}
