#include "serl/agents/ssrl.h"

#include <algorithm>

#include "checkpoint_parts.h"
#include "serl/base/validate.h"

namespace serl {

bool SsrlConfig::Validate(std::string* error) const {
  return CheckHiddenSizes(error, "hidden", hidden) &&
         CheckPositive(error, "lr", optimizer.learning_rate) &&
         CheckInRange(error, "buffer_transitions", buffer_transitions, 1, 1 << 24) &&
         CheckInRange(error, "updates_per_episode", updates_per_episode, 0, 1 << 20) &&
         CheckInRange(error, "batch_size", batch_size, 1, 1 << 16);
}

template <typename S>
ReturnSortedBuffer<S>::ReturnSortedBuffer(int obs_dim, int act_dim, int capacity)
    : observations_(obs_dim, capacity),
      actions_(act_dim, capacity),
      returns_(Eigen::VectorXd::Zero(capacity)) {}

template <typename S>
void ReturnSortedBuffer<S>::AddEpisode(const Eigen::Ref<const Matrix>& observations,
                                       const Eigen::Ref<const Matrix>& actions,
                                       double episode_return) {
  const int cap = capacity();
  // Rank: after every stored transition whose return is ≥ this one's.
  const int at =
      static_cast<int>(std::upper_bound(returns_.data(), returns_.data() + size_, episode_return,
                                        [](double r, double stored) { return r > stored; }) -
                       returns_.data());
  if (at >= cap) return;  // worse than a full buffer's worst
  const int length = static_cast<int>(observations.cols());
  const int kept = std::min(length, cap - at);
  const int new_size = std::min(cap, size_ + length);
  // Shift the worse transitions down by `length` (from the end: the ranges overlap).
  for (int k = new_size - 1; k >= at + kept; --k) {
    observations_.col(k) = observations_.col(k - length);
    actions_.col(k) = actions_.col(k - length);
    returns_[k] = returns_[k - length];
  }
  observations_.middleCols(at, kept) = observations.leftCols(kept);
  actions_.middleCols(at, kept) = actions.leftCols(kept);
  returns_.segment(at, kept).setConstant(episode_return);
  size_ = new_size;
}

template <typename S>
void ReturnSortedBuffer<S>::Sample(int batch_size, Rng& rng, Matrix* observations,
                                   Matrix* actions) const {
  observations->resize(observations_.rows(), batch_size);  // no-op when unchanged
  actions->resize(actions_.rows(), batch_size);
  for (int i = 0; i < batch_size; ++i) {
    const auto k = static_cast<Eigen::Index>(UniformIndex(rng, static_cast<std::uint64_t>(size_)));
    observations->col(i) = observations_.col(k);
    actions->col(i) = actions_.col(k);
  }
}

template <typename S>
Ssrl<S>::Ssrl(int obs_dim, int act_dim, const SsrlConfig& config, std::uint64_t seed)
    : config_(config),
      rng_(seed),
      policy_(LayerSizes(obs_dim, config.hidden, act_dim), OutputActivation::kTanh),
      adam_(policy_.parameter_count(), config.optimizer),
      buffer_(obs_dim, act_dim, config.buffer_transitions) {
  policy_.InitPyTorchDefault(rng_);
}

template <typename S>
double Ssrl<S>::ImitationLoss(const Matrix& observations, const Matrix& actions) {
  const auto predicted = policy_.Forward(observations);
  grad_ = predicted - actions;
  const double n = static_cast<double>(grad_.size());
  const double loss = static_cast<double>(grad_.squaredNorm()) / n;
  grad_ *= S(2.0 / n);
  policy_.ZeroGradients();  // Backward adds; this loss sets the gradients
  policy_.Backward(grad_, Mlp<S>::Want::kParameters);
  return loss;
}

template <typename S>
double Ssrl<S>::EndEpisode(const Eigen::Ref<const Matrix>& observations,
                           const Eigen::Ref<const Matrix>& actions, double episode_return) {
  buffer_.AddEpisode(observations, actions, episode_return);
  double loss = 0.0;
  for (int k = 0; k < config_.updates_per_episode; ++k) {
    buffer_.Sample(config_.batch_size, rng_, &batch_obs_, &batch_act_);
    loss += ImitationLoss(batch_obs_, batch_act_);
    adam_.Step(policy_.parameters(), policy_.gradients());
  }
  return config_.updates_per_episode > 0 ? loss / config_.updates_per_episode : 0.0;
}

template <typename S>
void ReturnSortedBuffer<S>::SaveTo(ByteWriter* w) const {
  w->Put<std::int32_t>(size_);
  w->PutMatrix(observations_);
  w->PutMatrix(actions_);
  w->PutMatrix(returns_);
}

template <typename S>
ReturnSortedBuffer<S> ReturnSortedBuffer<S>::ReadFrom(ByteReader* r) const {
  ReturnSortedBuffer read = *this;
  read.size_ = r->Get<std::int32_t>("buffer size");
  if (read.size_ < 0 || read.size_ > capacity())
    r->Fail("buffer size " + std::to_string(read.size_) + " outside [0, " +
            std::to_string(capacity()) + "]");
  read.observations_ = GetShaped<S>(*r, observations_, "buffer observations");
  read.actions_ = GetShaped<S>(*r, actions_, "buffer actions");
  read.returns_ = GetShaped<double>(*r, returns_, "buffer returns");
  for (int k = 1; k < read.size_; ++k)
    if (read.returns_[k] > read.returns_[k - 1]) r->Fail("buffer returns are not sorted");
  return read;
}

template <typename S>
void Ssrl<S>::SaveTo(ByteWriter* w) const {
  PutAgentHead<S>(*w, obs_dim(), act_dim());
  w->PutString(RngText(rng_));
  PutMlp(*w, policy_);
  adam_.SaveTo(w);
  buffer_.SaveTo(w);
}

template <typename S>
void Ssrl<S>::RestoreFrom(ByteReader* r) {
  CheckAgentHead<S>(*r, obs_dim(), act_dim());
  const Rng rng = ParseRng(*r, "sampling generator");
  const auto policy = GetMlpParameters(*r, policy_, "policy");
  Adam<S> optimizer = adam_.ReadFrom(r, "optimizer");
  ReturnSortedBuffer<S> buffer = buffer_.ReadFrom(r);
  if (!r->AtEnd()) r->Fail("trailing bytes");
  // Everything read and checked: now change the agent.
  rng_ = rng;
  policy_.parameters() = policy;
  adam_ = std::move(optimizer);
  buffer_ = std::move(buffer);
}

template class ReturnSortedBuffer<float>;
template class ReturnSortedBuffer<double>;
template class Ssrl<float>;
template class Ssrl<double>;

}  // namespace serl
