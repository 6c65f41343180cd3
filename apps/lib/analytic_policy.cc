#include "serl/apps/analytic_policy.h"

#include "serl/apps/yaml_config.h"

namespace serl {

PoseRegulationEnv::BaseController AnalyticBase(const AnalyticController& controller) {
  return [controller](const PoseRegulationEnv& env) {
    const SimState& measured = env.simulator().State();
    return controller.Command(measured.pose, env.goal(), measured.wheels);
  };
}

PolicyFn AnalyticPolicy(const AnalyticController& controller) {
  return [base = AnalyticBase(controller)](const PoseRegulationEnv& env, Action* action) {
    *action = env.EncodeAction(base(env));
  };
}

void VisitAnalyticGains(ConfigVisitor& v, AnalyticGains* gains) {
  v.Field("position_gain_per_s", &gains->position_gain_per_s);
  v.Field("heading_gain_per_s", &gains->heading_gain_per_s);
}

AnalyticGains LoadGainsFile(const std::string& path) {
  AnalyticGains gains;
  ReadValidated(YamlReader::FromFile(path), YamlReader::Presence::kOptional, VisitAnalyticGains,
                &gains);
  return gains;
}

std::string GainsFileText(const AnalyticGains& gains, const std::string& comment) {
  return comment + ConfigText(VisitAnalyticGains, gains);
}

}  // namespace serl
