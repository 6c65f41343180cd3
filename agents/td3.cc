#include "serl/agents/td3.h"

#include <algorithm>
#include <cmath>

#include "serl/kinematics/validate.h"

namespace serl {
bool Td3Config::Validate(std::string* error) const {
  return CheckHiddenSizes(error, "actor_hidden", actor_hidden) &&
         CheckHiddenSizes(error, "critic_hidden", critic_hidden) &&
         CheckPositive(error, "actor_lr", actor_optimizer.learning_rate) &&
         CheckPositive(error, "critic_lr", critic_optimizer.learning_rate) &&
         CheckInRange(error, "gamma", gamma, 0.0, 1.0) &&
         CheckInRange(error, "tau", tau, 0.0, 1.0) &&
         CheckInRange(error, "batch_size", batch_size, 1, 1 << 16) &&
         CheckInRange(error, "policy_delay", policy_delay, 1, 1 << 20) &&
         CheckNonNegative(error, "target_noise", target_noise) &&
         CheckNonNegative(error, "target_noise_clip", target_noise_clip);
}

template <typename S>
Td3<S>::Td3(int obs_dim, int act_dim, const Td3Config& config, std::uint64_t seed)
    : config_(config),
      obs_dim_(obs_dim),
      act_dim_(act_dim),
      rng_(seed),
      actor_(LayerSizes(obs_dim, config.actor_hidden, act_dim), OutputActivation::kTanh),
      actor_target_(actor_),
      critic1_(LayerSizes(obs_dim + act_dim, config.critic_hidden, 1), OutputActivation::kLinear),
      critic2_(critic1_),
      critic1_target_(critic1_),
      critic2_target_(critic1_),
      actor_adam_(actor_.parameter_count(), config.actor_optimizer),
      critic1_adam_(critic1_.parameter_count(), config.critic_optimizer),
      critic2_adam_(critic1_.parameter_count(), config.critic_optimizer) {
  actor_.InitPyTorchDefault(rng_);
  if (config_.actor_zero_last_layer) {
    const int last = static_cast<int>(actor_.sizes().size()) - 2;
    actor_.Weight(last).setZero();
    actor_.Bias(last).setZero();
  }
  critic1_.InitPyTorchDefault(rng_);
  critic2_.InitPyTorchDefault(rng_);
  actor_target_.parameters() = actor_.parameters();
  critic1_target_.parameters() = critic1_.parameters();
  critic2_target_.parameters() = critic2_.parameters();
}

template <typename S>
const typename Td3<S>::Vector& Td3<S>::ComputeTargets(const TransitionBatch<S>& batch) {
  const Eigen::Index b = batch.size();
  // Target policy smoothing: a' = clip(π'(s') + clip(N(0, σ), −c, c), −1, 1).
  next_action_.resize(act_dim_, b);
  next_action_ = actor_target_.Forward(batch.next_observation);
  const double c = config_.target_noise_clip;
  for (Eigen::Index k = 0; k < next_action_.size(); ++k) {
    const double noise = std::clamp(config_.target_noise * StandardNormal(rng_), -c, c);
    next_action_.data()[k] =
        std::clamp(next_action_.data()[k] + static_cast<S>(noise), S(-1), S(1));
  }
  // Clipped double Q: the smaller target critic; only termination stops the bootstrap.
  critic_input_.resize(obs_dim_ + act_dim_, b);
  critic_input_.topRows(obs_dim_) = batch.next_observation;
  critic_input_.bottomRows(act_dim_) = next_action_;
  targets_ = critic1_target_.Forward(critic_input_).row(0).transpose();
  targets_ = targets_.cwiseMin(critic2_target_.Forward(critic_input_).row(0).transpose());
  targets_ = batch.reward.array() +
             S(config_.gamma) * (S(1) - batch.terminated.array()) * targets_.array();
  return targets_;
}

template <typename S>
double Td3<S>::CriticLoss(const TransitionBatch<S>& batch, const Vector& targets) {
  const Eigen::Index b = batch.size();
  critic_input_.resize(obs_dim_ + act_dim_, b);
  critic_input_.topRows(obs_dim_) = batch.observation;
  critic_input_.bottomRows(act_dim_) = batch.action;
  double loss = 0.0;
  td_errors_.setZero(b);
  for (Mlp<S>* critic : {&critic1_, &critic2_}) {
    // dL/dQ_i = 2 w_i (Q_i − y_i) / B.
    grad_q_ = critic->Forward(critic_input_) - targets.transpose();
    td_errors_ += S(0.5) * grad_q_.row(0).transpose().cwiseAbs();
    loss +=
        static_cast<double>((batch.weight.transpose().array() * grad_q_.array().square()).sum());
    grad_q_.array() *= S(2.0 / static_cast<double>(b)) * batch.weight.transpose().array();
    critic->Backward(grad_q_, Mlp<S>::Want::kParameters);
  }
  return loss / static_cast<double>(b);
}

template <typename S>
Td3UpdateStats Td3<S>::Update(const TransitionBatch<S>& batch) {
  Td3UpdateStats stats;
  ComputeTargets(batch);
  stats.critic_loss = CriticLoss(batch, targets_);
  critic1_adam_.Step(critic1_.parameters(), critic1_.gradients());
  critic2_adam_.Step(critic2_.parameters(), critic2_.gradients());
  ++updates_;
  if (updates_ % config_.policy_delay == 0) {
    stats.actor_loss = ActorLoss(batch.observation);
    actor_adam_.Step(actor_.parameters(), actor_.gradients());
    PolyakUpdate(actor_.parameters(), config_.tau, actor_target_.parameters());
    PolyakUpdate(critic1_.parameters(), config_.tau, critic1_target_.parameters());
    PolyakUpdate(critic2_.parameters(), config_.tau, critic2_target_.parameters());
    stats.actor_updated = true;
  }
  return stats;
}

template class Td3<float>;
template class Td3<double>;

}  // namespace serl
