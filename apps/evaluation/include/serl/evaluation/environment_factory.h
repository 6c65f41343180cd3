#pragma once

#include <optional>

#include "serl/dynamics/pose_regulation_env.h"
#include "serl/io/sim_kind.h"
#include "serl/io/train_config.h"
#include "serl/kinematics/robot_params.h"

namespace serl {

// The controller's policy for a config: `actor` (none in training, where the learner acts) and,
// with config.residual, the config's analytic gains as its base (the one place residual control
// is set up; the sum itself is the residual_base stage's).
ControlPolicy ConfigPolicy(const TrainConfig& config, std::optional<Mlp<float>> actor);

// The environment a policy was trained in, on `sim`, the controller believing `robot` and
// holding `policy` (default: the config's, without an actor); the simulated robot is the
// config's plant (by default `robot` itself, without mismatch).
PoseRegulationEnv MakeEnvironment(const TrainConfig& config, const RobotParams& robot, SimKind sim,
                                  std::optional<ControlPolicy> policy = std::nullopt);

}  // namespace serl
