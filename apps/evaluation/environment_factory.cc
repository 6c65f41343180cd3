#include "serl/evaluation/environment_factory.h"

#include "serl/dynamics/simulator_factory.h"
#include "serl/evaluation/analytic_policy.h"
#include "serl/io/data_paths.h"
#include "serl/io/robot_file.h"

namespace serl {

PoseRegulationEnv MakeEnvironment(const TrainConfig& config, const RobotParams& robot,
                                  SimKind sim) {
  const RobotParams plant_robot =
      config.plant.robot.empty() ? robot : LoadRobotFile(ResolveDataPath(config.plant.robot));
  PoseRegulationEnv env(MakeSimulator(sim, plant_robot, config.plant.options, config.ode), robot,
                        config.env);
  if (config.residual.enabled) {
    // Residual RL: every action is added, times the scale, to the analytic controller's.
    env.SetBaseController([base = AnalyticController(robot, config.analytic)](
                              const PoseRegulationEnv& e) { return AnalyticCommands(base, e); },
                          config.residual.scale);
  }
  return env;
}

}  // namespace serl
