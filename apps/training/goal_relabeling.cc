#include "serl/training/goal_relabeling.h"

namespace serl {

GoalRelabeler::GoalRelabeler(const RelabelConfig& config, const PoseRegulationEnv& env,
                             std::uint64_t seed)
    : config_(config),
      env_(env),
      rng_(seed),
      snapshots_(static_cast<std::size_t>(env.config().max_steps) + 1),
      actions_(static_cast<std::size_t>(env.config().max_steps)),
      observation_(env.ObservationSize()),
      next_observation_(env.ObservationSize()) {}

void GoalRelabeler::StartEpisode() {
  steps_ = 0;
  snapshots_[0] = env_.Snapshot();
}

void GoalRelabeler::RecordStep(const Action& action, const StepResult& step) {
  // An unhealthy simulator's state means nothing; the episode ends there.
  if (step.truncation == Truncation::kUnhealthy || steps_ >= static_cast<int>(actions_.size()))
    return;
  actions_[steps_] = action;
  ++steps_;
  snapshots_[steps_] = env_.Snapshot();
}

void GoalRelabeler::AddRelabeled(ReplayBuffer<float>* replay) {
  if (steps_ == 0) return;
  for (int t = 0; t < steps_; ++t) {
    if (config_.strategy == RelabelStrategy::kFinal) {
      AddToward(t, snapshots_[steps_].state.pose, replay);
      continue;
    }
    // Future: the pose after one of the steps t..T−1, uniformly (the next state included).
    for (int k = 0; k < config_.ratio; ++k) {
      const auto later =
          static_cast<int>(UniformIndex(rng_, static_cast<std::uint64_t>(steps_ - t)));
      AddToward(t, snapshots_[t + 1 + later].state.pose, replay);
    }
  }
}

void GoalRelabeler::AddToward(int step, const Pose2& goal, ReplayBuffer<float>* replay) {
  const RelabeledStep r =
      env_.Relabel(snapshots_[step], snapshots_[step + 1], goal, &observation_, &next_observation_);
  replay->Add(observation_,
              Eigen::Map<const Eigen::Matrix<double, kActionSize, 1>>(actions_[step].data()),
              static_cast<float>(r.reward), next_observation_, r.terminated, false);
}

}  // namespace serl
