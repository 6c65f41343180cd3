#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "serl/agents/adam.h"
#include "serl/agents/caps.h"
#include "serl/agents/mlp.h"
#include "serl/agents/observation_normalizer.h"
#include "serl/agents/random.h"

namespace serl {

// PPO (Schulman et al. 2017) with the clipped surrogate. Defaults: Stable-Baselines3's PPO
// (MlpPolicy 64×64, n_steps 2048, batch 64, 10 epochs, clip 0.2, GAE λ 0.95, value coefficient
// 0.5, gradient norm 0.5, Adam ε 1e-5, log σ starting at 0), except γ = 0.95, the task's
// discount in Table I, so that every algorithm sees one return.
struct PpoConfig {
  std::vector<int> actor_hidden{64, 64};
  std::vector<int> value_hidden{64, 64};
  AdamConfig optimizer{3e-4, 0.9, 0.999, 1e-5};
  double gamma{0.95};
  double gae_lambda{0.95};
  double clip_range{0.2};
  int rollout_steps{2048};  // environment steps per update
  int minibatch_size{64};
  int epochs{10};
  double value_coef{0.5};
  double entropy_coef{0.0};
  double max_grad_norm{0.5};  // of all parameters' gradients together
  double log_std_init{0.0};
  bool normalize_observations{true};
  // CAPS on the policy mean μ: s' = s_{t+1} within an episode, σ_s in normalized observation
  // units. Off by default.
  CapsConfig caps{};

  bool Validate(std::string* error) const;
};

struct PpoUpdateStats {
  double policy_loss{0.0};  // means over the minibatches
  double value_loss{0.0};
  double approx_kl{0.0};      // E[(r − 1) − log r], r the probability ratio
  double clip_fraction{0.0};  // share of samples with |r − 1| > clip_range
  double entropy{0.0};        // of the Gaussian after the update
};

// Gaussian policy a ~ N(μ(s) + offset, diag σ²): μ a tanh MLP of the normalized observation,
// log σ one learned parameter per action (state-independent), `offset` a per-step shift of the
// mean that the caller chooses (the episodic noise's scaled ρ, paper §III-B; zero without it)
// and that is stored with the sample, so the ratio compares N(a; μ_θ(s) + offset, σ_θ) with
// the distribution the sample was drawn from. A value network V(s) of the same input, GAE(λ)
// advantages (truncated episodes bootstrap from V(s'), terminated ones do not).
// Explore, Record and Update do not allocate after the first rollout.
template <typename S>
class Ppo {
 public:
  using Matrix = Eigen::Matrix<S, Eigen::Dynamic, Eigen::Dynamic>;
  using Vector = Eigen::Matrix<S, Eigen::Dynamic, 1>;

  Ppo(int obs_dim, int act_dim, const PpoConfig& config, std::uint64_t seed);

  // Updates the observation statistics with `observation`, draws an action into `action`
  // (unclipped: the environment clips to [−1, 1]) and starts the rollout's next sample.
  void Explore(const Eigen::VectorXd& observation, const Eigen::VectorXd& offset, Rng& rng,
               Eigen::Ref<Eigen::VectorXd> action);
  // Completes the sample started by Explore. `next_observation` is read only when V(s') is
  // needed: the episode was truncated, or the rollout ends before the episode does.
  void Record(double reward, bool terminated, bool truncated,
              const Eigen::VectorXd& next_observation);
  bool RolloutFull() const { return size_ == config_.rollout_steps; }
  int rollout_size() const { return size_; }

  // `epochs` passes of shuffled minibatches over the full rollout, then a new rollout.
  PpoUpdateStats Update();

  // The deterministic policy μ: a copy of the actor with the observation normalization folded
  // into its first layer (W' = W diag(1/σ_obs), b' = b − W' mean_obs), so that it reads raw
  // observations like any other actor.
  Mlp<S> DeterministicActor() const;

  // The pieces of Update, public so that tests can check them.
  // GAE(λ) over the rollout: advantages() and returns() = advantages + values.
  void ComputeAdvantages();
  // The loss of the rollout samples `columns`, L = L_clip + c_v L_V − c_e H (+ CAPS), with
  // advantages normalized over the minibatch; sets the gradients of actor, log σ and value
  // network. CAPS' spatial term uses the perturbations of the last DrawCapsNoise.
  double MinibatchLoss(std::span<const Eigen::Index> columns);
  // The observation perturbations of CAPS' spatial term for a minibatch of `count` samples.
  void DrawCapsNoise(Eigen::Index count);

  const PpoConfig& config() const { return config_; }
  int obs_dim() const { return obs_dim_; }
  int act_dim() const { return act_dim_; }
  const Vector& advantages() const { return advantages_; }
  const Vector& returns() const { return returns_; }
  const Vector& log_std_gradient() const { return log_std_grad_; }
  // Of the last MinibatchLoss: the share of samples whose ratio left [1 − ε, 1 + ε].
  double last_clip_fraction() const { return last_clip_fraction_; }

  Mlp<S>& actor() { return actor_; }
  Mlp<S>& value() { return value_; }
  Vector& log_std() { return log_std_; }
  const ObservationNormalizer& normalizer() const { return normalizer_; }

  // Its checkpoint section (checkpoint.h): the shuffling generator, the networks, log σ, the
  // optimizers, the observation statistics and the rollout so far.
  static constexpr char kSection[] = "ppo";
  void SaveTo(ByteWriter* w) const;
  void RestoreFrom(ByteReader* r);

 private:
  // The rollout so far: one column (or entry) per sample, the first rollout_size() valid.
  struct Rollout {
    Matrix observations;  // normalized, obs_dim × N
    Matrix actions;       // as drawn, act_dim × N
    Matrix offsets;       // act_dim × N
    Eigen::VectorXd log_probs, values, rewards, bootstrap_values;
    Eigen::Matrix<std::uint8_t, Eigen::Dynamic, 1> terminated, ended;
  };
  double ValueOf(const Eigen::VectorXd& observation);

  PpoConfig config_;
  int obs_dim_;
  int act_dim_;
  Rng rng_;
  Mlp<S> actor_, value_;
  Vector log_std_;
  Adam<S> actor_adam_, log_std_adam_, value_adam_;
  ObservationNormalizer normalizer_;
  Rollout rollout_;
  int size_{0};
  // Workspaces.
  Vector input_;
  Vector advantages_, returns_;
  std::vector<Eigen::Index> order_;
  Matrix batch_obs_, grad_mean_, grad_value_;
  CapsTerms<S> caps_;
  Vector batch_adv_;
  Vector log_std_grad_, actor_step_, log_std_step_, value_step_;
  Eigen::VectorXd sigma_, residual_;  // per action: σ, and a − μ − offset of one sample
  double last_approx_kl_{0.0}, last_clip_fraction_{0.0}, last_policy_loss_{0.0},
      last_value_loss_{0.0};
};

extern template class Ppo<float>;
extern template class Ppo<double>;

}  // namespace serl
