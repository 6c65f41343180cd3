#include "serl/evaluation/environment_factory.h"

#include "serl/dynamics/simulator_factory.h"
#include "serl/io/data_paths.h"
#include "serl/io/robot_file.h"

namespace serl {

ControlPolicy ConfigPolicy(const TrainConfig& config, std::optional<Mlp<float>> actor) {
  ControlPolicy policy;
  policy.actor = std::move(actor);
  if (config.residual.enabled) policy.analytic = config.analytic;
  policy.residual = config.residual.enabled;
  policy.residual_scale = config.residual.scale;
  return policy;
}

PoseRegulationEnv MakeEnvironment(const TrainConfig& config, const RobotParams& robot, SimKind sim,
                                  std::optional<ControlPolicy> policy) {
  const RobotParams plant_robot =
      config.plant.robot.empty() ? robot : LoadRobotFile(ResolveDataPath(config.plant.robot));
  return PoseRegulationEnv(MakeSimulator(sim, plant_robot, config.plant.options, config.ode), robot,
                           config.env,
                           policy ? std::move(*policy) : ConfigPolicy(config, std::nullopt));
}

}  // namespace serl
