#pragma once

#include "serl/agents/analytic_controller.h"
#include "serl/evaluation/episode_runner.h"

namespace serl {

// The analytic controller's motor commands in `env`: from the measured pose and wheels, toward
// the environment's goal.
WheelCommands AnalyticCommands(const AnalyticController& controller, const PoseRegulationEnv& env);

// The analytic controller as a PolicyFn: the action that makes the environment send them.
PolicyFn AnalyticPolicy(const AnalyticController& controller);

}  // namespace serl
