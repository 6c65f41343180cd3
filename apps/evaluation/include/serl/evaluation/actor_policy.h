#pragma once

#include <string>

#include "serl/agents/mlp.h"
#include "serl/evaluation/episode_runner.h"

namespace serl {

// A trained actor as a PolicyFn: observation (double) → float network → action in [-1, 1].
// Copies the network, so it runs beside (and independently of) a training agent.
class ActorPolicy {
 public:
  explicit ActorPolicy(const Mlp<float>& actor) : actor_(actor), input_(actor.inputs()) {}

  void operator()(const PoseRegulationEnv& env, Action* action) {
    input_ = env.Observation().cast<float>();
    const auto out = actor_.Forward(input_);
    for (int j = 0; j < kActionSize; ++j) (*action)[j] = static_cast<double>(out(j, 0));
  }

  PolicyFn AsFunction() {
    return [this](const PoseRegulationEnv& env, Action* a) { (*this)(env, a); };
  }

 private:
  Mlp<float> actor_;
  Eigen::VectorXf input_;
};

// Throws ConfigError (naming `name`) unless the actor's sizes fit the environment's
// observation and action.
void CheckActorFits(const Mlp<float>& actor, const PoseRegulationEnv& env, const std::string& name);

}  // namespace serl
