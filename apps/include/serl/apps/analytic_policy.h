#pragma once

#include <string>

#include "serl/agents/analytic_controller.h"
#include "serl/apps/config_visitor.h"
#include "serl/apps/episode_runner.h"

namespace serl {

// The analytic controller as a PolicyFn: it reads the measured pose and wheels and the goal.
PolicyFn AnalyticPolicy(const AnalyticController& controller);

// The same as the base controller of a residual environment.
PoseRegulationEnv::BaseController AnalyticBase(const AnalyticController& controller);

// Gains files (data/controllers/*.yaml, written by serl tune): position_gain_per_s,
// heading_gain_per_s, both optional over the defaults. Errors name file, line and key.
void VisitAnalyticGains(ConfigVisitor& v, AnalyticGains* gains);
AnalyticGains LoadGainsFile(const std::string& path);
std::string GainsFileText(const AnalyticGains& gains, const std::string& comment);

}  // namespace serl
