#include "serl/evaluation/analytic_policy.h"

namespace serl {

PolicyFn AnalyticPolicy(const AnalyticController& controller) {
  return [controller](const PoseRegulationEnv& env, Action* action) {
    const SimState& sensed = env.sensed_state();
    *action = AnalyticAction(controller, env.config(), sensed.pose, env.goal(), sensed.wheels);
  };
}

PolicyFn ControllerPolicy() {
  return [](const PoseRegulationEnv& env, Action* action) { env.ControllerAction(action); };
}

}  // namespace serl
