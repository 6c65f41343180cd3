#pragma once

#include "serl/dynamics/pose_regulation_env.h"
#include "serl/io/sim_kind.h"
#include "serl/io/train_config.h"
#include "serl/kinematics/robot_params.h"

namespace serl {

// The environment a policy was trained in, on `sim`, the controller believing `robot`; the
// simulated robot is the config's plant (by default `robot` itself, without mismatch). With
// config.residual the policy's action is a residual on the analytic controller's (the one
// place residual control is set up; the sum itself is PoseRegulationEnv::SetBaseController's).
PoseRegulationEnv MakeEnvironment(const TrainConfig& config, const RobotParams& robot, SimKind sim);

}  // namespace serl
