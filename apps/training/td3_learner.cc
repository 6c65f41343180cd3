// TD3 in the training loop: uniform random actions for the first random_steps, then the actor
// plus the exploration noise; each step into the replay (as an n-step transition when
// td3.n_step > 1), an episode's relabeled steps after it (relabel); every train_every_steps
// steps, gradient_steps updates on replay.
#include <algorithm>
#include <optional>
#include <stdexcept>

#include "serl/agents/n_step_returns.h"
#include "serl/agents/replay_buffer.h"
#include "serl/agents/td3.h"
#include "serl/evaluation/episode_runner.h"
#include "serl/io/config_error.h"
#include "serl/training/goal_relabeling.h"
#include "serl/training/learner.h"
#include "serl/training/run_streams.h"

namespace serl {
namespace {

class Td3Learner final : public Learner {
 public:
  Td3Learner(const TrainConfig& config, const PoseRegulationEnv& env)
      : Learner(config.noise, StreamSeed(config.seed, kExploreStream)),
        loop_(config.training),
        td3_(env.ObservationSize(), kActionSize, config.td3, StreamSeed(config.seed, kAgentStream),
             ResolveThreads(config.training.threads)),
        replay_(env.ObservationSize(), kActionSize, config.replay,
                StreamSeed(config.seed, kReplayStream)),
        n_step_(env.ObservationSize(), kActionSize, config.td3.n_step, config.td3.gamma),
        input_(env.ObservationSize()) {
    if (config.relabel.strategy != RelabelStrategy::kNone)
      relabeler_.emplace(config.relabel, env, StreamSeed(config.seed, kRelabelStream));
  }

  void Explore(const Eigen::VectorXd& obs, std::int64_t env_steps, Action* action) override {
    if (env_steps < loop_.random_steps) {
      for (double& a : *action) a = 2.0 * Uniform01(explore_) - 1.0;
      return;
    }
    input_ = obs.cast<float>();
    const auto out = td3_.Act(input_);
    noise_->Sample(explore_, eps_);
    for (int j = 0; j < kActionSize; ++j)
      (*action)[j] = std::clamp(static_cast<double>(out(j, 0)) + eps_[j], -1.0, 1.0);
  }

  void Learn(const Eigen::VectorXd& obs, const Action& action, const StepResult& step,
             const Eigen::VectorXd& next_obs, std::int64_t env_steps) override {
    n_step_.Add(obs, Eigen::Map<const Eigen::Matrix<double, kActionSize, 1>>(action.data()),
                step.reward, next_obs, step.terminated, step.truncated, &replay_);
    if (relabeler_) {
      relabeler_->RecordStep(action, step);
      if (step.terminated || step.truncated) relabeler_->AddRelabeled(&replay_);
    }
    if (replay_.size() < loop_.learning_starts || env_steps % loop_.train_every_steps != 0) return;
    for (int k = 0; k < loop_.gradient_steps; ++k) {
      replay_.Sample(td3_.config().batch_size, &batch_);
      Lap(TimeSplit::kReplay);
      const Td3UpdateStats stats = td3_.Update(batch_, time_split_);
      replay_.UpdatePriorities(batch_.indices, td3_.td_errors());
      Lap(TimeSplit::kReplay);
      critic_loss_sum_ += stats.critic_loss;
      ++critic_updates_;
      if (stats.actor_updated) {
        actor_q_sum_ += stats.actor_q;
        ++actor_updates_;
      }
    }
  }

  void EndEpisode(double) override {
    if (critic_updates_ > 0)
      AddDiagnostics(critic_loss_sum_ / critic_updates_,
                     actor_updates_ > 0 ? actor_q_sum_ / actor_updates_ : 0.0);
    critic_loss_sum_ = actor_q_sum_ = 0.0;
    critic_updates_ = actor_updates_ = 0;
  }

  const Mlp<float>& Actor() override { return td3_.actor(); }

 private:
  void OnEpisodeStart() override {
    if (relabeler_) relabeler_->StartEpisode();
  }
  void SaveAgent(Sections* sections) override {
    // Checkpoints are taken between episodes, when no step waits for its n-step return.
    if (n_step_.pending() != 0)
      throw std::logic_error("TD3 checkpoint in the middle of an episode");
    SaveSection(td3_, sections);
    SaveSection(replay_, sections);
    if (relabeler_) SaveRng("relabel", relabeler_->rng(), sections);
  }
  void StartFrom(const InitialAgent& initial) override {
    if (initial.checkpoint != nullptr) {
      // Actor, critics, their targets and Adam's moments, every shape checked first.
      RestoreSection(*initial.checkpoint, initial.source, &td3_);
      ContinueNoiseFrom(*initial.checkpoint, initial.source);
      return;
    }
    const Mlp<float>& actor = *initial.actor;
    if (actor.sizes() != td3_.actor().sizes())
      throw ConfigError("--init-from " + initial.source + ": its actor has layers " +
                        ShapeText(actor.sizes()) + ", this run's " +
                        ShapeText(td3_.actor().sizes()) +
                        " (the same observation, hidden layers and action are needed)");
    td3_.actor().parameters() = actor.parameters();
    td3_.actor_target().parameters() = actor.parameters();
  }
  void RestoreAgent(const Sections& sections, const std::string& name) override {
    RestoreSection(sections, name, &td3_);
    RestoreSection(sections, name, &replay_);
    if (relabeler_) RestoreRng(sections, name, "relabel", &relabeler_->rng());
  }

  TrainingLoopConfig loop_;
  Td3<float> td3_;
  ReplayBuffer<float> replay_;
  NStepReturns<float> n_step_;
  std::optional<GoalRelabeler> relabeler_;
  TransitionBatch<float> batch_;
  Eigen::VectorXf input_;
  double critic_loss_sum_{0.0}, actor_q_sum_{0.0};
  std::int64_t critic_updates_{0}, actor_updates_{0};
};

}  // namespace

std::unique_ptr<Learner> MakeTd3Learner(const TrainConfig& config, const PoseRegulationEnv& env) {
  return std::make_unique<Td3Learner>(config, env);
}

}  // namespace serl
