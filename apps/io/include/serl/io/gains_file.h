#pragma once

#include <string>

#include "serl/agents/analytic_controller.h"
#include "serl/base/config_visitor.h"

namespace serl {

// Gains files (data/controllers/*.yaml, written by serl tune): position_gain_per_s,
// heading_gain_per_s and law (proportional or screw), each optional over the defaults. Errors
// name file, line and key.
void VisitAnalyticGains(ConfigVisitor& v, AnalyticGains* gains);
AnalyticGains LoadGainsFile(const std::string& path);
std::string GainsFileText(const AnalyticGains& gains, const std::string& comment);

}  // namespace serl
