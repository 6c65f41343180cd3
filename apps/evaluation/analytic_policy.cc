#include "serl/evaluation/analytic_policy.h"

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

}  // namespace serl
