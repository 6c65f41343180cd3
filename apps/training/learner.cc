#include "serl/training/learner.h"

#include "serl/evaluation/episode_runner.h"

namespace serl {

Learner::Learner(const NoiseConfig& noise, std::uint64_t explore_seed)
    : noise_(MakeActionNoise(kActionSize, noise)), explore_(explore_seed), eps_(kActionSize) {}

LearnerDiagnostics Learner::TakeDiagnostics() {
  LearnerDiagnostics d;
  if (diagnostics_ > 0) d = {loss_sum_ / diagnostics_, statistic_sum_ / diagnostics_};
  loss_sum_ = statistic_sum_ = 0.0;
  diagnostics_ = 0;
  return d;
}

void Learner::Save(Sections* sections) {
  SaveAgent(sections);
  SaveNoise(*noise_, sections);
  SaveRng("explore", explore_, sections);
}

void Learner::Restore(const Sections& sections, const std::string& name) {
  RestoreAgent(sections, name);
  RestoreNoise(sections, name, noise_.get());
  RestoreRng(sections, name, "explore", &explore_);
}

std::unique_ptr<Learner> MakeLearner(const TrainConfig& config, const PoseRegulationEnv& env) {
  const int obs_dim = env.ObservationSize();
  switch (config.algorithm) {
    case Algorithm::kTd3:
      return MakeTd3Learner(config, env);
    case Algorithm::kPpo:
      return MakePpoLearner(config, obs_dim);
    case Algorithm::kSsrl:
      break;
  }
  return MakeSsrlLearner(config, obs_dim);
}

}  // namespace serl
