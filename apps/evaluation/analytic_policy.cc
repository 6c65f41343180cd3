#include "serl/evaluation/analytic_policy.h"

namespace serl {

WheelCommands AnalyticCommands(const AnalyticController& controller, const PoseRegulationEnv& env) {
  const SimState& measured = env.simulator().State();
  return controller.Command(measured.pose, env.goal(), measured.wheels);
}

PolicyFn AnalyticPolicy(const AnalyticController& controller) {
  return [controller](const PoseRegulationEnv& env, Action* action) {
    *action = env.EncodeAction(AnalyticCommands(controller, env));
  };
}

}  // namespace serl
