// SSRL in the training loop: the policy plus the exploration noise acts; the episode's
// (observation, executed action) pairs go, labelled with its return, into the return-sorted
// buffer after the episode, then the policy imitates the buffer.
#include <algorithm>

#include "serl/agents/ssrl.h"
#include "serl/evaluation/episode_runner.h"
#include "serl/training/learner.h"
#include "serl/training/run_streams.h"

namespace serl {
namespace {

class SsrlLearner final : public Learner {
 public:
  SsrlLearner(const TrainConfig& config, int obs_dim)
      : Learner(config.noise, StreamSeed(config.seed, kExploreStream)),
        ssrl_(obs_dim, kActionSize, config.ssrl, StreamSeed(config.seed, kAgentStream)),
        input_(obs_dim),
        // The environment truncates every episode at max_steps.
        episode_obs_(obs_dim, config.env.max_steps),
        episode_act_(kActionSize, config.env.max_steps) {}

  void OnEpisodeStart() override { steps_ = 0; }

  void Explore(const Eigen::VectorXd& obs, std::int64_t, Action* action) override {
    input_ = obs.cast<float>();
    const auto out = ssrl_.Act(input_);
    noise_->Sample(explore_, eps_);
    for (int j = 0; j < kActionSize; ++j)
      (*action)[j] = std::clamp(static_cast<double>(out(j, 0)) + eps_[j], -1.0, 1.0);
  }

  void Learn(const Eigen::VectorXd& obs, const Action& action, const StepResult&,
             const Eigen::VectorXd&, std::int64_t) override {
    episode_obs_.col(steps_) = obs.cast<float>();
    for (int j = 0; j < kActionSize; ++j) episode_act_(j, steps_) = static_cast<float>(action[j]);
    ++steps_;
  }

  void EndEpisode(double episode_return) override {
    const double loss = ssrl_.EndEpisode(episode_obs_.leftCols(steps_),
                                         episode_act_.leftCols(steps_), episode_return);
    const ReturnSortedBuffer<float>& buffer = ssrl_.buffer();
    double mean_return = 0.0;
    for (int k = 0; k < buffer.size(); ++k) mean_return += buffer.ReturnAt(k) / buffer.size();
    AddDiagnostics(loss, mean_return);
  }

  const Mlp<float>& Actor() override { return ssrl_.policy(); }

 private:
  void SaveAgent(Sections* sections) override { SaveSection(ssrl_, sections); }
  void RestoreAgent(const Sections& sections, const std::string& name) override {
    RestoreSection(sections, name, &ssrl_);
  }

  Ssrl<float> ssrl_;
  Eigen::VectorXf input_;
  Eigen::MatrixXf episode_obs_, episode_act_;
  Eigen::Index steps_{0};
};

}  // namespace

std::unique_ptr<Learner> MakeSsrlLearner(const TrainConfig& config, int obs_dim) {
  return std::make_unique<SsrlLearner>(config, obs_dim);
}

}  // namespace serl
