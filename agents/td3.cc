#include "serl/agents/td3.h"

#include <algorithm>
#include <cmath>

#include "checkpoint_parts.h"
#include "serl/agents/cache_lines.h"
#include "serl/base/validate.h"

namespace serl {
bool Td3Config::Validate(std::string* error) const {
  return CheckHiddenSizes(error, "actor_hidden", actor_hidden) &&
         CheckHiddenSizes(error, "critic_hidden", critic_hidden) &&
         CheckPositive(error, "actor_lr", actor_optimizer.learning_rate) &&
         CheckPositive(error, "critic_lr", critic_optimizer.learning_rate) &&
         CheckInRange(error, "gamma", gamma, 0.0, 1.0) &&
         // τ = 0 would freeze the targets at their initial networks.
         CheckPositive(error, "tau", tau) && CheckInRange(error, "tau", tau, 0.0, 1.0) &&
         CheckInRange(error, "batch_size", batch_size, 1, 1 << 16) &&
         CheckInRange(error, "policy_delay", policy_delay, 1, 1 << 20) &&
         CheckInRange(error, "n_step", n_step, 1, 100) &&
         CheckNonNegative(error, "target_noise", target_noise) &&
         CheckNonNegative(error, "target_noise_clip", target_noise_clip) && caps.Validate(error);
}

template <typename S>
Td3<S>::Td3(int obs_dim, int act_dim, const Td3Config& config, std::uint64_t seed, int threads,
            SharedLines shared_lines)
    : config_(config),
      obs_dim_(obs_dim),
      act_dim_(act_dim),
      rng_(seed),
      actor_(LayerSizes(obs_dim, config.actor_hidden, act_dim), OutputActivation::kTanh),
      actor_target_(actor_),
      critic1_(LayerSizes(obs_dim + act_dim, config.critic_hidden, 1), OutputActivation::kLinear,
               config.critic_layer_norm ? HiddenNorm::kLayerNorm : HiddenNorm::kNone),
      critic2_(critic1_),
      critic1_target_(critic1_),
      critic2_target_(critic2_),
      actor_adam_(actor_.parameter_count(), config.actor_optimizer),
      critic1_adam_(critic1_.parameter_count(), config.critic_optimizer),
      critic2_adam_(critic1_.parameter_count(), config.critic_optimizer),
      lanes_(std::make_unique<LanePool>(threads, shared_lines)) {
  gamma_powers_[0] = S(1);
  for (std::size_t n = 1; n < gamma_powers_.size(); ++n)
    gamma_powers_[n] = static_cast<S>(std::pow(config.gamma, static_cast<double>(n)));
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
  // Target policy smoothing: a' = clip(π'(s') + clip(N(0, σ), −c, c), −1, 1). The noise's
  // uniforms are drawn here, in the stream's order; each lane turns its samples' into normals
  // (the expensive part: a log, a square root and a cosine each) after its forward pass.
  smoothing_uniforms_.resize(2, act_dim_ * b);
  for (Eigen::Index k = 0; k < smoothing_uniforms_.cols(); ++k) {
    const std::array<double, 2> u = BoxMullerUniforms(rng_);
    smoothing_uniforms_.col(k) << u[0], u[1];
  }
  next_action_.resize(act_dim_, b);
  critic_input_.resize(obs_dim_ + act_dim_, b);
  const double clip = config_.target_noise_clip;
  actor_target_.SetInput(batch.next_observation);
  RunOnSamples(actor_target_, [&](LaneRange samples) {
    actor_target_.ForwardSamples(samples);
    for (Eigen::Index k = samples.begin * act_dim_; k < samples.end * act_dim_; ++k) {
      const double normal = BoxMuller(smoothing_uniforms_(0, k), smoothing_uniforms_(1, k));
      const double noise = std::clamp(config_.target_noise * normal, -clip, clip);
      next_action_.data()[k] =
          std::clamp(actor_target_.Output().data()[k] + static_cast<S>(noise), S(-1), S(1));
    }
    critic_input_.topRows(obs_dim_).middleCols(samples.begin, samples.size()) =
        batch.next_observation.middleCols(samples.begin, samples.size());
    critic_input_.bottomRows(act_dim_).middleCols(samples.begin, samples.size()) =
        next_action_.middleCols(samples.begin, samples.size());
  });
  // Clipped double Q: the smaller target critic; only termination stops the bootstrap.
  lanes_->Run([&](int k) { critic_target(k).Forward(critic_input_); });
  targets_ = critic1_target_.Output().row(0).transpose();
  targets_ = targets_.cwiseMin(critic2_target_.Output().row(0).transpose());
  // y = r + γⁿ (1 − terminated) min Q', n the transition's horizon (1 unless n-step returns).
  if (discounts_.size() < b) discounts_.resize(b);
  for (Eigen::Index k = 0; k < b; ++k) discounts_[k] = gamma_powers_[batch.horizon[k]];
  targets_ = batch.reward.array() +
             discounts_.head(b).array() * (S(1) - batch.terminated.array()) * targets_.array();
  return targets_;
}

template <typename S>
void Td3<S>::SetCriticInputs(const TransitionBatch<S>& batch) {
  critic_input_.resize(obs_dim_ + act_dim_, batch.size());
  critic_input_.topRows(obs_dim_) = batch.observation;
  critic_input_.bottomRows(act_dim_) = batch.action;
}

template <typename S>
void Td3<S>::CriticLossLane(int k, const TransitionBatch<S>& batch, const Vector& targets,
                            bool with_weight_gradients) {
  // dL/dQ_i = 2 w_i (Q_i − y_i) / B.
  Matrix& grad_q = grad_q_[k];
  grad_q = critic(k).Forward(critic_input_) - targets.transpose();
  half_td_[k] = S(0.5) * grad_q.row(0).transpose().cwiseAbs();
  critic_loss_[k] =
      static_cast<double>((batch.weight.transpose().array() * grad_q.array().square()).sum());
  grad_q.array() *= S(2.0 / static_cast<double>(batch.size())) * batch.weight.transpose().array();
  if (with_weight_gradients) {
    critic(k).Backward(grad_q, Mlp<S>::Want::kParameters);
  } else {
    const LaneRange all = critic(k).LaneSamples(Mlp<S>::kAllSamples);
    critic(k).SetOutputGradient(grad_q, all);
    critic(k).BackpropagateSamples(all, 1);
  }
}

template <typename S>
double Td3<S>::FinishCriticLoss(Eigen::Index batch) {
  td_errors_ = half_td_[0] + half_td_[1];
  return (critic_loss_[0] + critic_loss_[1]) / static_cast<double>(batch);
}

template <typename S>
double Td3<S>::CriticLoss(const TransitionBatch<S>& batch, const Vector& targets) {
  SetCriticInputs(batch);
  lanes_->Run([&](int k) { CriticLossLane(k, batch, targets, true); });
  return FinishCriticLoss(batch.size());
}

template <typename S>
void Td3<S>::StepCritic(int k, bool with_targets) {
  const PolyakTarget<S> target{&critic_target(k).parameters(), config_.tau};
  critic_optimizer(k).StepAndClear(critic(k).parameters(), critic(k).mutable_gradients(),
                                   with_targets ? &target : nullptr);
}

// Algorithm 1 of Fujimoto et al. (2018), one iteration after sampling the batch.
template <typename S>
Td3UpdateStats Td3<S>::ReferenceUpdate(const TransitionBatch<S>& batch) {
  Td3UpdateStats stats;
  // ã ← π_φ'(s') + clip(ε, −c, c);  y ← r + γ min_{k=1,2} Q_θ'k(s', ã)
  ComputeTargets(batch);
  ++updates_;
  const bool actor_update = updates_ % config_.policy_delay == 0;
  // θ_k ← argmin_θk N⁻¹ Σ (y − Q_θk(s, a))², one Adam step each. If t mod d = 0, the critics'
  // targets θ'_k ← τ θ_k + (1 − τ) θ'_k follow in the same pass (the actor loss below reads
  // the online critics only, so the order does not matter).
  stats.critic_loss = CriticLoss(batch, targets_);
  for (int k = 0; k < 2; ++k) StepCritic(k, actor_update);
  if (!actor_update) return stats;
  // If t mod d = 0: ∇_φ J(φ) = N⁻¹ Σ ∇_a Q_θ1(s, a)|_{a=π_φ(s)} ∇_φ π_φ(s) (with CAPS' terms
  // when weighted), one Adam step, then φ' ← τ φ + (1 − τ) φ' in the same pass.
  DrawSpatialNoise(batch.size());
  stats.actor_loss = ActorLoss(batch);
  stats.actor_q = last_actor_q_;
  const PolyakTarget<S> target{&actor_target_.parameters(), config_.tau};
  actor_adam_.StepAndClear(actor_.parameters(), actor_.mutable_gradients(), &target);
  stats.actor_updated = true;
  return stats;
}

template <typename S>
void Td3<S>::EvictShared(const Mlp<S>& net, int lane) {
  if (!lanes_->evicts_shared_lines() || !SplitsSamples(net)) return;
  const LaneRange part = AdamLaneRange(net.parameter_count(), lane);
  EvictFromCaches(net.parameters().data() + part.begin,
                  sizeof(S) * static_cast<std::size_t>(part.size()));
}

template <typename S>
void Td3<S>::DrawSpatialNoise(Eigen::Index batch) {
  caps_.DrawNoise(config_.caps, obs_dim_, batch, rng_);
}

template <typename S>
void Td3<S>::PrepareActorLoss(const TransitionBatch<S>& batch) {
  const Eigen::Index b = batch.size();
  actor_grad_q_.setConstant(1, b, S(-1.0 / static_cast<double>(b)));
  if (config_.caps.enabled()) {
    actor_.SetInput(caps_.Input(batch.observation,
                                [&](Eigen::Index i) { return batch.next_observation.col(i); }));
  } else {
    actor_.SetInput(batch.observation);
  }
  critic1_.SetBatch(b);
}

template <typename S>
void Td3<S>::CriticInputGradient(const TransitionBatch<S>& batch, LaneRange samples) {
  // Critic 1's input [s; π(s)] for the samples among the first B (with CAPS the actor's batch
  // is 3B), then dQ1/da at a = π(s): the critic is only differentiated with respect to its
  // input, never updated here.
  const Eigen::Index end = std::min(samples.end, critic1_.batch());
  if (end <= samples.begin) return;
  const LaneRange own{samples.begin, end};
  auto input = critic1_.Input().middleCols(own.begin, own.size());
  input.topRows(obs_dim_) = batch.observation.middleCols(own.begin, own.size());
  input.bottomRows(act_dim_) = actor_.Output().middleCols(own.begin, own.size());
  critic1_.ForwardSamples(own);
  critic1_.SetOutputGradient(actor_grad_q_, own);
  critic1_.BackpropagateSamples(own, 0);
}

template <typename S>
void Td3<S>::SetActorOutputGradient(LaneRange samples) {
  if (config_.caps.enabled()) {
    actor_.SetOutputGradient(caps_.output_gradient(), samples);
  } else {
    actor_.SetOutputGradient(critic1_.InputGradient().bottomRows(act_dim_), samples);
  }
}

template <typename S>
void Td3<S>::BackpropagateActor(LaneRange samples) {
  SetActorOutputGradient(samples);
  actor_.BackpropagateSamples(samples, 1);
}

template <typename S>
double Td3<S>::CapsLoss() {
  if (!config_.caps.enabled()) return 0.0;
  return caps_.Loss(config_.caps, actor_.Output(), critic1_.InputGradient().bottomRows(act_dim_));
}

template <typename S>
double Td3<S>::MeanActorQ() {
  last_actor_q_ =
      static_cast<double>(critic1_.Output().sum()) / static_cast<double>(critic1_.batch());
  return last_actor_q_;
}

template <typename S>
double Td3<S>::ActorLoss(const TransitionBatch<S>& batch) {
  PrepareActorLoss(batch);
  if (!config_.caps.enabled() && SplitsAlike(actor_, critic1_)) {
    // Without CAPS each sample's way from s to dL/dθ_π is its own: a lane goes all of it
    // without waiting for the other between the networks.
    RunOnSamples(actor_, [&](LaneRange samples) {
      actor_.ForwardSamples(samples);
      CriticInputGradient(batch, samples);
      BackpropagateActor(samples);
    });
    return FinishActorLoss();
  }
  RunOnSamples(actor_, [&](LaneRange samples) { actor_.ForwardSamples(samples); });
  RunOnSamples(critic1_, [&](LaneRange samples) { CriticInputGradient(batch, samples); });
  const double caps_loss = CapsLoss();
  RunOnSamples(actor_, [&](LaneRange samples) { BackpropagateActor(samples); });
  return caps_loss + FinishActorLoss();
}

template <typename S>
double Td3<S>::FinishActorLoss() {
  lanes_->Run([&](int lane) {
    actor_.AccumulateParameterGradients(lane);
    // Both lanes have read critic 1 in this step; the next update's optimizer writes it on lane 0.
    EvictShared(critic1_, lane);
  });
  return -MeanActorQ();
}

template <typename S>
void Td3<S>::SaveTo(ByteWriter* w) const {
  PutAgentHead<S>(*w, obs_dim_, act_dim_);
  w->Put<std::int64_t>(updates_);
  w->PutString(RngText(rng_));
  for (const Mlp<S>* net :
       {&actor_, &actor_target_, &critic1_, &critic1_target_, &critic2_, &critic2_target_})
    PutMlp(*w, *net);
  for (const Adam<S>* adam : {&actor_adam_, &critic1_adam_, &critic2_adam_}) adam->SaveTo(w);
}

template <typename S>
void Td3<S>::RestoreFrom(ByteReader* r) {
  CheckAgentHead<S>(*r, obs_dim_, act_dim_);
  const auto updates = r->Get<std::int64_t>("update count");
  const Rng rng = ParseRng(*r, "target-noise generator");
  Mlp<S>* nets[] = {&actor_,          &actor_target_, &critic1_,
                    &critic1_target_, &critic2_,      &critic2_target_};
  const char* names[] = {"actor",           "actor target", "critic 1",
                         "critic target 1", "critic 2",     "critic target 2"};
  std::vector<Vector> parameters;
  for (int k = 0; k < 6; ++k) parameters.push_back(GetMlpParameters(*r, *nets[k], names[k]));
  Adam<S>* adams[] = {&actor_adam_, &critic1_adam_, &critic2_adam_};
  std::vector<Adam<S>> optimizers;
  for (Adam<S>* adam : adams) optimizers.push_back(adam->ReadFrom(r, "optimizer"));
  if (!r->AtEnd()) r->Fail("trailing bytes");
  // Everything read and checked: now change the agent.
  updates_ = updates;
  rng_ = rng;
  for (int k = 0; k < 6; ++k) nets[k]->parameters() = parameters[k];
  for (int a = 0; a < 3; ++a) *adams[a] = std::move(optimizers[a]);
}

template class Td3<float>;
template class Td3<double>;

}  // namespace serl
