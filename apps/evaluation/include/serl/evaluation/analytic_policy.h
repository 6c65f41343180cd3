#pragma once

#include "serl/agents/analytic_controller.h"
#include "serl/evaluation/episode_runner.h"

namespace serl {

// The analytic controller as a PolicyFn: it reads the measured pose and wheels and the goal.
PolicyFn AnalyticPolicy(const AnalyticController& controller);

// The same as the base controller of a residual environment.
PoseRegulationEnv::BaseController AnalyticBase(const AnalyticController& controller);

}  // namespace serl
