// PPO in the training loop: the Gaussian policy explores, its mean shifted by the episodic
// noise's scale·ρ when noise.kind is episodic (none: no shift); an update every rollout_steps
// steps, mid-episode too.
#include <algorithm>
#include <cmath>

#include "serl/agents/ppo.h"
#include "serl/evaluation/episode_runner.h"
#include "serl/training/learner.h"
#include "serl/training/run_streams.h"

namespace serl {
namespace {

class PpoLearner final : public Learner {
 public:
  PpoLearner(const TrainConfig& config, int obs_dim)
      : Learner(config.noise, StreamSeed(config.seed, kExploreStream)),
        ppo_(obs_dim, kActionSize, config.ppo, StreamSeed(config.seed, kAgentStream)),
        offset_(kActionSize),
        drawn_(kActionSize),
        actor_(ppo_.DeterministicActor()) {}

  void Explore(const Eigen::VectorXd& obs, std::int64_t, Action* action) override {
    noise_->Mean(offset_);
    ppo_.Explore(obs, offset_, explore_, drawn_);
    for (int j = 0; j < kActionSize; ++j) (*action)[j] = std::clamp(drawn_[j], -1.0, 1.0);
  }

  void Learn(const Eigen::VectorXd&, const Action&, const StepResult& step,
             const Eigen::VectorXd& next_obs, std::int64_t) override {
    ppo_.Record(step.reward, step.terminated, step.truncated, next_obs);
    if (!ppo_.RolloutFull()) return;
    const PpoUpdateStats stats = ppo_.Update();
    AddDiagnostics(stats.value_loss, std::exp(ppo_.log_std().cast<double>().mean()));
  }

  const Mlp<float>& Actor() override {
    actor_ = ppo_.DeterministicActor();
    return actor_;
  }

 private:
  void SaveAgent(Sections* sections) override { SaveSection(ppo_, sections); }
  void RestoreAgent(const Sections& sections, const std::string& name) override {
    RestoreSection(sections, name, &ppo_);
  }

  Ppo<float> ppo_;
  Eigen::VectorXd offset_, drawn_;
  Mlp<float> actor_;
};

}  // namespace

std::unique_ptr<Learner> MakePpoLearner(const TrainConfig& config, int obs_dim) {
  return std::make_unique<PpoLearner>(config, obs_dim);
}

}  // namespace serl
