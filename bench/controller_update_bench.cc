// serl::Controller::Update per call, as a robot's loop runs it: each shipped policy (and the
// analytic controller) loaded from its files, closing the loop on the kinematic simulator from
// (0, 0, 0) to test200's goals, one core. Prints p50 / p99 / max per update in µs.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include "bench_args.h"
#include "serl/agents/float_environment.h"
#include "serl/dynamics/kinematic_simulator.h"
#include "serl/io/controller_file.h"
#include "serl/io/data_paths.h"
#include "serl/io/goal_file.h"
#include "serl/io/robot_file.h"

namespace {

using Clock = std::chrono::steady_clock;

void Measure(const std::string& name, serl::Controller controller, const serl::RobotParams& robot,
             const std::vector<serl::Pose2>& goals, int updates) {
  serl::KinematicSimulator sim(robot);
  controller.Activate();
  std::vector<double> us;
  us.reserve(static_cast<std::size_t>(updates));
  std::size_t g = 0;
  int k = 0;
  while (static_cast<int>(us.size()) < updates) {
    const serl::Pose2 goal = goals[g++ % goals.size()];
    sim.Reset(serl::Pose2{}, g);
    controller.Reset(goal);
    for (k = 0; k < 400 && static_cast<int>(us.size()) < updates; ++k) {
      const serl::SimState& s = sim.State();
      const serl::Measurement m{0.05 * k, s.pose, s.wheels};
      serl::WheelCommands commands;
      const auto start = Clock::now();
      const bool driving = controller.Update(m, &commands);
      us.push_back(std::chrono::duration<double, std::micro>(Clock::now() - start).count());
      if (!driving) break;
      sim.Command(commands);
      sim.Advance(0.05);
    }
  }
  std::sort(us.begin(), us.end());
  std::printf("%-16s updates %7d  p50 %6.2f us  p99 %6.2f us  max %7.2f us\n", name.c_str(),
              updates, us[us.size() / 2], us[us.size() * 99 / 100], us.back());
}

}  // namespace

int main(int argc, char** argv) {
  const serl::BenchArgs args(argc, argv,
                             "usage: controller_update_bench [updates per controller (20000)]");
  const int updates = args.Integer(1, "updates", 20000, 100, 100000000);
  serl::FlushSubnormalsOnThisThread();
  const std::string robot_path = serl::DataPath("robots/default.yaml");
  const serl::RobotParams robot = serl::LoadRobotFile(robot_path);
  const std::vector<serl::Pose2> goals = serl::LoadGoalFile(serl::DataPath("goals/test200.csv"));
  for (const char* name : {"ours", "ours_deploy", "residual_deploy"})
    Measure(name,
            serl::LoadPolicyController(serl::DataPath(std::string("policies/") + name + ".policy"),
                                       robot_path),
            robot, goals, updates);
  Measure("analytic",
          serl::LoadAnalyticController(serl::DataPath("controllers/analytic.yaml"), robot_path),
          robot, goals, updates);
  return 0;
}
