#include "serl/agents/ppo.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "checkpoint_parts.h"
#include "serl/base/validate.h"

namespace serl {
namespace {

// ½ log(2π): the Gaussian's normalizing constant per dimension.
const double kHalfLogTwoPi = 0.5 * std::log(2.0 * std::numbers::pi);

}  // namespace

bool PpoConfig::Validate(std::string* error) const {
  return CheckHiddenSizes(error, "actor_hidden", actor_hidden) &&
         CheckHiddenSizes(error, "value_hidden", value_hidden) &&
         CheckPositive(error, "lr", optimizer.learning_rate) &&
         CheckInRange(error, "gamma", gamma, 0.0, 1.0) &&
         CheckInRange(error, "gae_lambda", gae_lambda, 0.0, 1.0) &&
         CheckInRange(error, "clip_range", clip_range, 1e-6, 1.0) &&
         CheckInRange(error, "rollout_steps", rollout_steps, 2, 1 << 24) &&
         CheckInRange(error, "minibatch_size", minibatch_size, 2, rollout_steps) &&
         CheckInRange(error, "epochs", epochs, 1, 1000) &&
         CheckNonNegative(error, "value_coef", value_coef) &&
         CheckNonNegative(error, "entropy_coef", entropy_coef) &&
         CheckPositive(error, "max_grad_norm", max_grad_norm) &&
         CheckInRange(error, "log_std_init", log_std_init, -10.0, 2.0) && caps.Validate(error);
}

template <typename S>
Ppo<S>::Ppo(int obs_dim, int act_dim, const PpoConfig& config, std::uint64_t seed)
    : config_(config),
      obs_dim_(obs_dim),
      act_dim_(act_dim),
      rng_(seed),
      actor_(LayerSizes(obs_dim, config.actor_hidden, act_dim), OutputActivation::kTanh),
      value_(LayerSizes(obs_dim, config.value_hidden, 1), OutputActivation::kLinear),
      log_std_(Vector::Constant(act_dim, S(config.log_std_init))),
      actor_adam_(actor_.parameter_count(), config.optimizer),
      log_std_adam_(act_dim, config.optimizer),
      value_adam_(value_.parameter_count(), config.optimizer),
      normalizer_(obs_dim),
      input_(obs_dim),
      advantages_(config.rollout_steps),
      returns_(config.rollout_steps),
      order_(config.rollout_steps),
      log_std_grad_(act_dim),
      sigma_(act_dim),
      residual_(act_dim) {
  actor_.InitPyTorchDefault(rng_);
  value_.InitPyTorchDefault(rng_);
  // Small last layer, as SB3's 0.01-gain policy head: the first means are near 0, so the
  // first rollouts explore by σ alone.
  const int last = static_cast<int>(actor_.sizes().size()) - 2;
  actor_.Weight(last) *= S(0.01);
  actor_.Bias(last) *= S(0.01);
  const int n = config.rollout_steps;
  rollout_.observations.resize(obs_dim, n);
  rollout_.actions.resize(act_dim, n);
  rollout_.offsets.resize(act_dim, n);
  for (Eigen::VectorXd* v :
       {&rollout_.log_probs, &rollout_.values, &rollout_.rewards, &rollout_.bootstrap_values})
    v->setZero(n);
  rollout_.terminated.setZero(n);
  rollout_.ended.setZero(n);
}

template <typename S>
double Ppo<S>::ValueOf(const Eigen::VectorXd& observation) {
  if (config_.normalize_observations) {
    normalizer_.Normalize(observation, input_);
  } else {
    input_ = observation.cast<S>();
  }
  return static_cast<double>(value_.Forward(input_)(0, 0));
}

template <typename S>
void Ppo<S>::Explore(const Eigen::VectorXd& observation, const Eigen::VectorXd& offset, Rng& rng,
                     Eigen::Ref<Eigen::VectorXd> action) {
  if (config_.normalize_observations) normalizer_.Update(observation);
  const double v = ValueOf(observation);  // normalizes into input_
  const auto mean = actor_.Forward(input_);
  double log_prob = 0.0;
  for (int j = 0; j < act_dim_; ++j) {
    const double sigma = std::exp(static_cast<double>(log_std_[j]));
    const double z = StandardNormal(rng);
    action[j] = static_cast<double>(mean(j, 0)) + offset[j] + sigma * z;
    log_prob += -0.5 * z * z - static_cast<double>(log_std_[j]) - kHalfLogTwoPi;
  }
  const int t = size_;
  rollout_.observations.col(t) = input_;
  rollout_.actions.col(t) = action.cast<S>();
  rollout_.offsets.col(t) = offset.cast<S>();
  rollout_.log_probs[t] = log_prob;
  rollout_.values[t] = v;
}

template <typename S>
void Ppo<S>::Record(double reward, bool terminated, bool truncated,
                    const Eigen::VectorXd& next_observation) {
  const int t = size_++;
  rollout_.rewards[t] = reward;
  rollout_.terminated[t] = terminated;
  rollout_.ended[t] = terminated || truncated;
  const bool needs_next_value = !terminated && (truncated || RolloutFull());
  rollout_.bootstrap_values[t] = needs_next_value ? ValueOf(next_observation) : 0.0;
}

template <typename S>
void Ppo<S>::ComputeAdvantages() {
  // δ_t = r_t + γ V(s_{t+1}) − V(s_t),  A_t = δ_t + γλ A_{t+1} within an episode.
  double next_advantage = 0.0;
  for (int t = size_ - 1; t >= 0; --t) {
    const bool last = rollout_.ended[t] || t == size_ - 1;
    const double next_value = last ? rollout_.bootstrap_values[t] : rollout_.values[t + 1];
    const double delta = rollout_.rewards[t] + config_.gamma * next_value - rollout_.values[t];
    next_advantage = delta + (last ? 0.0 : config_.gamma * config_.gae_lambda * next_advantage);
    advantages_[t] = static_cast<S>(next_advantage);
    returns_[t] = static_cast<S>(next_advantage + rollout_.values[t]);
  }
}

template <typename S>
double Ppo<S>::MinibatchLoss(std::span<const Eigen::Index> columns) {
  const Eigen::Index b = static_cast<Eigen::Index>(columns.size());
  batch_obs_.resize(obs_dim_, b);  // no-op when the size is unchanged
  batch_adv_.resize(b);
  grad_mean_.resize(act_dim_, b);
  grad_value_.resize(1, b);
  for (Eigen::Index i = 0; i < b; ++i) {
    batch_obs_.col(i) = rollout_.observations.col(columns[i]);
    batch_adv_[i] = advantages_[columns[i]];
  }
  // Advantages normalized over the minibatch (SB3), with the unbiased std as torch's.
  const double adv_mean = static_cast<double>(batch_adv_.sum()) / static_cast<double>(b);
  double adv_var = 0.0;
  for (Eigen::Index i = 0; i < b; ++i)
    adv_var +=
        std::pow(static_cast<double>(batch_adv_[i]) - adv_mean, 2) / std::max<double>(1, b - 1);
  const double adv_scale = 1.0 / (std::sqrt(adv_var) + 1e-8);

  // Clipped surrogate L = −(1/B) Σ min(r A, clip(r, 1 ± ε) A), r = exp(log π − log π_old).
  // With CAPS the actor also sees each sample's successor and its perturbation.
  const bool caps = config_.caps.enabled();
  // A sample's successor in the same episode; a sample without one is its own, so that its
  // temporal gap is zero.
  auto successor = [&](Eigen::Index i) {
    const Eigen::Index c = columns[i];
    return rollout_.observations.col(!rollout_.ended[c] && c + 1 < size_ ? c + 1 : c);
  };
  const auto mean =
      (caps ? actor_.Forward(caps_.Input(batch_obs_, successor)) : actor_.Forward(batch_obs_))
          .leftCols(b);
  log_std_grad_.setZero();
  double policy_loss = 0.0, approx_kl = 0.0, clipped = 0.0;
  const double eps = config_.clip_range;
  for (int j = 0; j < act_dim_; ++j) sigma_[j] = std::exp(static_cast<double>(log_std_[j]));
  for (Eigen::Index i = 0; i < b; ++i) {
    const Eigen::Index c = columns[i];
    double log_prob = 0.0;
    for (int j = 0; j < act_dim_; ++j) {
      const double d = static_cast<double>(rollout_.actions(j, c)) -
                       static_cast<double>(mean(j, i)) -
                       static_cast<double>(rollout_.offsets(j, c));
      residual_[j] = d;
      log_prob +=
          -0.5 * d * d / (sigma_[j] * sigma_[j]) - static_cast<double>(log_std_[j]) - kHalfLogTwoPi;
    }
    const double ratio = std::exp(log_prob - rollout_.log_probs[c]);
    const double adv = (static_cast<double>(batch_adv_[i]) - adv_mean) * adv_scale;
    const double unclipped_term = ratio * adv;
    const double clipped_term = std::clamp(ratio, 1.0 - eps, 1.0 + eps) * adv;
    policy_loss -= std::min(unclipped_term, clipped_term) / static_cast<double>(b);
    approx_kl += ((ratio - 1.0) - std::log(ratio)) / static_cast<double>(b);
    clipped += std::abs(ratio - 1.0) > eps ? 1.0 : 0.0;
    // The gradient flows through the unclipped term only where the min selects it.
    const double dloss_dlogp = unclipped_term <= clipped_term ? -adv * ratio / b : 0.0;
    for (int j = 0; j < act_dim_; ++j) {
      const double d = residual_[j], var = sigma_[j] * sigma_[j];
      grad_mean_(j, i) = static_cast<S>(dloss_dlogp * d / var);  // ∂log π/∂μ
      log_std_grad_[j] += static_cast<S>(dloss_dlogp * (d * d / var - 1.0));
    }
  }
  actor_.ZeroGradients();  // Backward adds; this loss sets the gradients
  if (caps) {
    policy_loss += caps_.Loss(config_.caps, actor_.Output(), grad_mean_);
    actor_.Backward(caps_.output_gradient(), Mlp<S>::Want::kParameters);
  } else {
    actor_.Backward(grad_mean_, Mlp<S>::Want::kParameters);
  }

  // Entropy of the diagonal Gaussian, H = Σ_j (log σ_j + ½ log 2πe).
  const double entropy = static_cast<double>(log_std_.sum()) + act_dim_ * (kHalfLogTwoPi + 0.5);
  log_std_grad_.array() -= static_cast<S>(config_.entropy_coef);

  // Value loss (1/B) Σ (V(s) − R)², R the GAE return.
  const auto v = value_.Forward(batch_obs_);
  double value_loss = 0.0;
  for (Eigen::Index i = 0; i < b; ++i) {
    const double e = static_cast<double>(v(0, i)) - static_cast<double>(returns_[columns[i]]);
    value_loss += e * e / static_cast<double>(b);
    grad_value_(0, i) = static_cast<S>(config_.value_coef * 2.0 * e / static_cast<double>(b));
  }
  value_.ZeroGradients();
  value_.Backward(grad_value_, Mlp<S>::Want::kParameters);

  last_policy_loss_ = policy_loss;
  last_value_loss_ = value_loss;
  last_approx_kl_ = approx_kl;
  last_clip_fraction_ = clipped / static_cast<double>(b);
  return policy_loss + config_.value_coef * value_loss - config_.entropy_coef * entropy;
}

template <typename S>
void Ppo<S>::DrawCapsNoise(Eigen::Index count) {
  caps_.DrawNoise(config_.caps, obs_dim_, count, rng_);
}

template <typename S>
PpoUpdateStats Ppo<S>::Update() {
  ComputeAdvantages();
  PpoUpdateStats stats;
  const Eigen::Index n = size_;
  for (Eigen::Index k = 0; k < n; ++k) order_[k] = k;
  int minibatches = 0;
  for (int epoch = 0; epoch < config_.epochs; ++epoch) {
    for (Eigen::Index k = n - 1; k > 0; --k)  // Fisher–Yates
      std::swap(order_[k], order_[UniformIndex(rng_, static_cast<std::uint64_t>(k) + 1)]);
    for (Eigen::Index start = 0; start + 1 < n; start += config_.minibatch_size) {
      const Eigen::Index count = std::min<Eigen::Index>(config_.minibatch_size, n - start);
      if (count < 2) break;  // a single sample has no advantage spread to normalize
      DrawCapsNoise(count);
      MinibatchLoss(std::span<const Eigen::Index>(order_.data() + start, count));
      // One clip of the global gradient norm over all parameters (SB3's max_grad_norm).
      const double norm = std::sqrt(static_cast<double>(actor_.gradients().squaredNorm()) +
                                    static_cast<double>(log_std_grad_.squaredNorm()) +
                                    static_cast<double>(value_.gradients().squaredNorm()));
      const S scale = static_cast<S>(std::min(1.0, config_.max_grad_norm / (norm + 1e-6)));
      actor_step_ = scale * actor_.gradients();
      log_std_step_ = scale * log_std_grad_;
      value_step_ = scale * value_.gradients();
      actor_adam_.Step(actor_.parameters(), actor_step_);
      log_std_adam_.Step(log_std_, log_std_step_);
      value_adam_.Step(value_.parameters(), value_step_);
      stats.policy_loss += last_policy_loss_;
      stats.value_loss += last_value_loss_;
      stats.approx_kl += last_approx_kl_;
      stats.clip_fraction += last_clip_fraction_;
      ++minibatches;
    }
  }
  if (minibatches > 0) {
    stats.policy_loss /= minibatches;
    stats.value_loss /= minibatches;
    stats.approx_kl /= minibatches;
    stats.clip_fraction /= minibatches;
  }
  stats.entropy = static_cast<double>(log_std_.sum()) + act_dim_ * (kHalfLogTwoPi + 0.5);
  size_ = 0;
  return stats;
}

template <typename S>
Mlp<S> Ppo<S>::DeterministicActor() const {
  Mlp<S> actor = actor_;
  if (!config_.normalize_observations) return actor;
  auto w = actor.Weight(0);
  auto bias = actor.Bias(0);
  for (int j = 0; j < obs_dim_; ++j) {
    w.col(j) /= static_cast<S>(normalizer_.StdDev(j));
    bias -= w.col(j) * static_cast<S>(normalizer_.mean()[j]);
  }
  return actor;
}

template <typename S>
void Ppo<S>::SaveTo(ByteWriter* w) const {
  PutAgentHead<S>(*w, obs_dim_, act_dim_);
  w->PutString(RngText(rng_));
  PutMlp(*w, actor_);
  PutMlp(*w, value_);
  w->PutMatrix(log_std_);
  for (const Adam<S>* adam : {&actor_adam_, &log_std_adam_, &value_adam_}) adam->SaveTo(w);
  normalizer_.SaveTo(w);
  w->Put<std::int32_t>(size_);
  w->PutMatrix(rollout_.observations);
  w->PutMatrix(rollout_.actions);
  w->PutMatrix(rollout_.offsets);
  for (const Eigen::VectorXd* v :
       {&rollout_.log_probs, &rollout_.values, &rollout_.rewards, &rollout_.bootstrap_values})
    w->PutMatrix(*v);
  w->PutMatrix(rollout_.terminated);
  w->PutMatrix(rollout_.ended);
}

template <typename S>
void Ppo<S>::RestoreFrom(ByteReader* r) {
  CheckAgentHead<S>(*r, obs_dim_, act_dim_);
  const Rng rng = ParseRng(*r, "shuffling generator");
  const auto actor = GetMlpParameters(*r, actor_, "actor");
  const auto value = GetMlpParameters(*r, value_, "value network");
  const auto log_std = GetShaped<S>(*r, log_std_, "log std");
  Adam<S>* adams[] = {&actor_adam_, &log_std_adam_, &value_adam_};
  std::vector<Adam<S>> optimizers;
  for (Adam<S>* adam : adams) optimizers.push_back(adam->ReadFrom(r, "optimizer"));
  ObservationNormalizer normalizer = normalizer_.ReadFrom(r);
  const auto size = r->Get<std::int32_t>("rollout size");
  if (size < 0 || size >= config_.rollout_steps)
    r->Fail("rollout size " + std::to_string(size) + " outside [0, rollout_steps)");
  Rollout read;
  read.observations = GetShaped<S>(*r, rollout_.observations, "rollout observations");
  read.actions = GetShaped<S>(*r, rollout_.actions, "rollout actions");
  read.offsets = GetShaped<S>(*r, rollout_.offsets, "rollout offsets");
  for (auto [into, from] : {std::pair{&read.log_probs, &rollout_.log_probs},
                            {&read.values, &rollout_.values},
                            {&read.rewards, &rollout_.rewards},
                            {&read.bootstrap_values, &rollout_.bootstrap_values}})
    *into = GetShaped<double>(*r, *from, "rollout values");
  read.terminated = GetShaped<std::uint8_t>(*r, rollout_.terminated, "rollout flags");
  read.ended = GetShaped<std::uint8_t>(*r, rollout_.ended, "rollout flags");
  if (!r->AtEnd()) r->Fail("trailing bytes");
  // Everything read and checked: now change the agent.
  rng_ = rng;
  actor_.parameters() = actor;
  value_.parameters() = value;
  log_std_ = log_std;
  for (int a = 0; a < 3; ++a) *adams[a] = std::move(optimizers[a]);
  normalizer_ = std::move(normalizer);
  rollout_ = std::move(read);
  size_ = size;
}

template class Ppo<float>;
template class Ppo<double>;

}  // namespace serl
