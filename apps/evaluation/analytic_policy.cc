#include "serl/evaluation/analytic_policy.h"

namespace serl {

WheelCommands AnalyticCommands(const AnalyticController& controller, const PoseRegulationEnv& env) {
  const SimState& sensed = env.sensed_state();
  return controller.Command(sensed.pose, env.goal(), sensed.wheels);
}

PolicyFn AnalyticPolicy(const AnalyticController& controller) {
  return [controller](const PoseRegulationEnv& env, Action* action) {
    *action = env.EncodeAction(AnalyticCommands(controller, env));
  };
}

}  // namespace serl
