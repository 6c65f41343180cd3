#pragma once

#include "serl/agents/analytic_controller.h"
#include "serl/evaluation/episode_runner.h"

namespace serl {

// The analytic controller as a PolicyFn: the action that makes the environment's chain send its
// commands (AnalyticAction), from the controller's estimate and the measured wheels.
PolicyFn AnalyticPolicy(const AnalyticController& controller);

// The environment's controller's own policy (its actor or analytic law) as a PolicyFn.
PolicyFn ControllerPolicy();

}  // namespace serl
