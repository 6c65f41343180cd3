#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <string>

#include "serl/agents/action_noise.h"
#include "serl/agents/checkpoint.h"
#include "serl/agents/mlp.h"
#include "serl/dynamics/pose_regulation_env.h"
#include "serl/io/train_config.h"
#include "serl/training/time_split.h"

namespace serl {

// A trained agent to start a run from (serl train --init-from): a run's checkpoint, whose
// sections hold the agent with its critics and optimizer state, or a policy file's actor alone.
// `source` names it in errors.
struct InitialAgent {
  std::string source;
  const Sections* checkpoint{nullptr};
  const Mlp<float>* actor{nullptr};
};

// Per-episode means of what an algorithm learns by (docs/algorithms.md), for episodes.csv:
// td3: critic loss and Q1(s, π(s)); ppo: value loss and σ of the policy; ssrl: imitation
// loss and the mean return label in its buffer. Zero when nothing was learned.
struct LearnerDiagnostics {
  double loss{0.0};
  double statistic{0.0};
};

// What the training loop needs of a learning algorithm: exploring actions, learning from each
// step and each episode, the deterministic actor for evaluations and model files, and its
// checkpoint sections. Every learner owns the exploration noise and the exploration stream
// ("noise" and "explore" sections, as TD3 always had).
class Learner {
 public:
  Learner(const NoiseConfig& noise, std::uint64_t explore_seed);
  virtual ~Learner() = default;

  void StartEpisode() {
    noise_->StartEpisode(explore_);
    OnEpisodeStart();
  }
  // The action in [−1, 1] for `observation`; `env_steps` counts the steps taken before.
  virtual void Explore(const Eigen::VectorXd& observation, std::int64_t env_steps,
                       Action* action) = 0;
  // The step just taken from `observation` with that action; `env_steps` includes it.
  virtual void Learn(const Eigen::VectorXd& observation, const Action& action,
                     const StepResult& step, const Eigen::VectorXd& next_observation,
                     std::int64_t env_steps) = 0;
  virtual void EndEpisode(double /*episode_return*/) {}
  // The deterministic policy as a network reading raw observations.
  virtual const Mlp<float>& Actor() = 0;
  // The means since the last call, then reset.
  LearnerDiagnostics TakeDiagnostics();

  void Save(Sections* sections);
  void Restore(const Sections& sections, const std::string& name);
  // Takes the networks (and, from a checkpoint, the optimizer state and the exploration noise's
  // schedule) of `initial`, before the first episode; the replay buffer and the exploration
  // stream stay this run's. A ConfigError naming
  // the source when its networks do not fit, or for an algorithm that cannot (PPO, SSRL).
  virtual void StartFrom(const InitialAgent& initial);
  double noise_scale() const { return noise_->scale(); }
  // Where Learn's time goes, when the training loop is timed (none by default).
  void SetTimeSplit(TimeSplit* split) { time_split_ = split; }

 protected:
  virtual void OnEpisodeStart() {}
  virtual void SaveAgent(Sections* sections) = 0;
  virtual void RestoreAgent(const Sections& sections, const std::string& name) = 0;
  void AddDiagnostics(double loss, double statistic) {
    loss_sum_ += loss;
    statistic_sum_ += statistic;
    ++diagnostics_;
  }

  void Lap(TimeSplit::Part part) {
    if (time_split_) time_split_->Lap(part);
  }
  // A run started from a checkpoint explores as the source last did, when its noise is of the
  // same kind: a trained actor under a first episode's full noise drives off, and the critics
  // then learn from that.
  void ContinueNoiseFrom(const Sections& checkpoint, const std::string& source);

  std::unique_ptr<ActionNoise> noise_;
  Rng explore_;
  TimeSplit* time_split_{nullptr};
  Eigen::VectorXd eps_;  // one step's noise

 private:
  double loss_sum_{0.0}, statistic_sum_{0.0};
  std::int64_t diagnostics_{0};
};

// The learner of config.algorithm for `env` (which it may read, e.g. for goal relabeling, and
// must outlive it); seeds from the run's seed.
std::unique_ptr<Learner> MakeLearner(const TrainConfig& config, const PoseRegulationEnv& env);

std::unique_ptr<Learner> MakeTd3Learner(const TrainConfig& config, const PoseRegulationEnv& env);
std::unique_ptr<Learner> MakePpoLearner(const TrainConfig& config, int obs_dim);
std::unique_ptr<Learner> MakeSsrlLearner(const TrainConfig& config, int obs_dim);

}  // namespace serl
