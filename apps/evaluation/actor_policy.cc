#include "serl/evaluation/actor_policy.h"

#include "serl/io/config_error.h"

namespace serl {

void CheckActorFits(const Mlp<float>& actor, const PoseRegulationEnv& env,
                    const std::string& name) {
  if (actor.inputs() != env.ObservationSize() || actor.outputs() != kActionSize) {
    throw ConfigError(name + ": the actor takes " + std::to_string(actor.inputs()) +
                      " observations and gives " + std::to_string(actor.outputs()) +
                      " actions; the environment has " + std::to_string(env.ObservationSize()) +
                      " and " + std::to_string(kActionSize));
  }
}

}  // namespace serl
