#pragma once

#include <string>

#include "serl/agents/mlp.h"
#include "serl/control/deployed_actor.h"
#include "serl/evaluation/episode_runner.h"

namespace serl {

// A trained actor as a PolicyFn: observation → network → action in [-1, 1], as the controller
// evaluates it (DeployedActor), so that a test of a model is of what ships.
// Copies the network, so it runs beside (and independently of) a training agent.
class ActorPolicy {
 public:
  explicit ActorPolicy(const Mlp<float>& actor) : actor_(actor) {}

  void operator()(const PoseRegulationEnv& env, Action* action) {
    actor_.Act(env.Observation().data(), action->data());
  }

  PolicyFn AsFunction() {
    return [this](const PoseRegulationEnv& env, Action* a) { (*this)(env, a); };
  }

 private:
  DeployedActor actor_;
};

// Throws ConfigError (naming `name`) unless the actor's sizes fit the environment's
// observation and action.
void CheckActorFits(const Mlp<float>& actor, const PoseRegulationEnv& env, const std::string& name);

}  // namespace serl
