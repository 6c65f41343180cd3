#include "serl/agents/replay_buffer.h"

#include <cmath>
#include <sstream>

#include "checkpoint_parts.h"
#include "serl/base/validate.h"

namespace serl {

bool ReplayConfig::Validate(std::string* error) const {
  return CheckInRange(error, "capacity", static_cast<double>(capacity), 1, 1e8) &&
         CheckInRange(error, "alpha", alpha, 0.0, 1.0) &&
         CheckInRange(error, "beta", beta, 0.0, 1.0) &&
         CheckInRange(error, "beta_anneal_samples", static_cast<double>(beta_anneal_samples), 1,
                      1e12) &&
         CheckPositive(error, "priority_epsilon", priority_epsilon);
}

template <typename S>
void TransitionBatch<S>::Resize(int obs_dim, int act_dim, int batch) {
  if (size() == batch && observation.rows() == obs_dim && action.rows() == act_dim) return;
  observation.resize(obs_dim, batch);
  action.resize(act_dim, batch);
  reward.resize(batch);
  next_observation.resize(obs_dim, batch);
  terminated.resize(batch);
  horizon.resize(batch);
  weight.resize(batch);
  indices.resize(batch);
}

template <typename S>
ReplayBuffer<S>::ReplayBuffer(int obs_dim, int act_dim, const ReplayConfig& config,
                              std::uint64_t seed)
    : config_(config),
      observations_(obs_dim, config.capacity),
      actions_(act_dim, config.capacity),
      rewards_(config.capacity),
      next_observations_(obs_dim, config.capacity),
      terminated_(config.capacity),
      truncated_(config.capacity),
      horizons_(config.capacity),
      rng_(seed) {
  if (config.prioritized) tree_.emplace(config.capacity);
}

template <typename S>
void ReplayBuffer<S>::SetPriority(std::int64_t index, double priority) {
  max_priority_ = std::max(max_priority_, priority);
  tree_->Set(index, std::pow(priority, config_.alpha));
}

template <typename S>
double ReplayBuffer<S>::beta() const {
  const double progress = std::min(
      1.0, static_cast<double>(samples_) / static_cast<double>(config_.beta_anneal_samples));
  return config_.beta + (1.0 - config_.beta) * progress;
}

template <typename S>
double ReplayBuffer<S>::Probability(std::int64_t index) const {
  if (!tree_) return 1.0 / static_cast<double>(size_);
  return tree_->Get(index) / tree_->Total();
}

template <typename S>
void ReplayBuffer<S>::Sample(int batch_size, TransitionBatch<S>* batch) {
  batch->Resize(obs_dim(), act_dim(), batch_size);
  const double b = beta();
  ++samples_;
  // Largest weight in the buffer, from its smallest priority: (N P_min)^−β.
  const double n = static_cast<double>(size_);
  const double max_weight = tree_ ? std::pow(n * tree_->Min() / tree_->Total(), -b) : 1.0;
  const double segment = tree_ ? tree_->Total() / batch_size : 0.0;
  for (int k = 0; k < batch_size; ++k) {
    std::int64_t i;
    double weight = 1.0;
    if (tree_) {
      i = tree_->Find((k + Uniform01(rng_)) * segment);
      weight = std::pow(n * Probability(i), -b) / max_weight;
    } else {
      i = static_cast<std::int64_t>(UniformIndex(rng_, static_cast<std::uint64_t>(size_)));
    }
    batch->indices[k] = i;
    batch->observation.col(k) = observations_.col(i);
    batch->action.col(k) = actions_.col(i);
    batch->reward[k] = rewards_[i];
    batch->next_observation.col(k) = next_observations_.col(i);
    batch->terminated[k] = terminated_[i];
    batch->horizon[k] = horizons_[i];
    batch->weight[k] = static_cast<S>(weight);
  }
}

template <typename S>
void ReplayBuffer<S>::UpdatePriorities(const std::vector<std::int64_t>& indices,
                                       const Vector& td_errors) {
  if (!tree_) return;
  for (std::size_t k = 0; k < indices.size(); ++k)
    SetPriority(indices[k], std::abs(static_cast<double>(td_errors[k])) + config_.priority_epsilon);
}

template <typename S>
typename ReplayBuffer<S>::State ReplayBuffer<S>::Save() const {
  State s;
  s.next = next_;
  s.size = size_;
  s.max_priority = max_priority_;
  s.samples = samples_;
  std::ostringstream rng;
  rng << rng_;
  s.rng = rng.str();
  s.observations = observations_.leftCols(size_);
  s.actions = actions_.leftCols(size_);
  s.next_observations = next_observations_.leftCols(size_);
  s.rewards = rewards_.head(size_);
  s.terminated.assign(terminated_.data(), terminated_.data() + size_);
  s.truncated.assign(truncated_.data(), truncated_.data() + size_);
  s.horizons.assign(horizons_.data(), horizons_.data() + size_);
  if (tree_) {
    for (std::int64_t i = 0; i < size_; ++i) s.tree_leaves.push_back(tree_->Get(i));
  }
  return s;
}

template <typename S>
bool ReplayBuffer<S>::Restore(const State& s, std::string* error) {
  auto fail = [error](const std::string& what) {
    if (error != nullptr) *error = what;
    return false;
  };
  if (s.size < 0 || s.size > config_.capacity || s.next < 0 || s.next >= config_.capacity)
    return fail("replay buffer: size " + std::to_string(s.size) + " does not fit capacity " +
                std::to_string(config_.capacity));
  if (s.observations.rows() != obs_dim() || s.actions.rows() != act_dim() ||
      s.observations.cols() != s.size || s.actions.cols() != s.size ||
      s.next_observations.cols() != s.size || s.rewards.size() != s.size ||
      static_cast<std::int64_t>(s.terminated.size()) != s.size ||
      static_cast<std::int64_t>(s.truncated.size()) != s.size ||
      static_cast<std::int64_t>(s.horizons.size()) != s.size)
    return fail("replay buffer: stored transitions do not match observation " +
                std::to_string(obs_dim()) + " / action " + std::to_string(act_dim()));
  if (tree_.has_value() && static_cast<std::int64_t>(s.tree_leaves.size()) != s.size)
    return fail("replay buffer: prioritized in the config, but the file holds " +
                std::to_string(s.tree_leaves.size()) + " priorities for " + std::to_string(s.size) +
                " transitions");
  if (!tree_.has_value() && !s.tree_leaves.empty())
    return fail("replay buffer: the file is prioritized, the config uniform");
  for (std::uint8_t h : s.horizons)
    if (h < 1) return fail("replay buffer: a transition spans 0 steps");
  for (double leaf : s.tree_leaves)
    if (!(leaf > 0.0) || !std::isfinite(leaf))
      return fail("replay buffer: a priority is not positive");
  std::istringstream rng(s.rng);
  Rng restored;
  if (!(rng >> restored)) return fail("replay buffer: unreadable generator state");
  rng_ = restored;
  next_ = s.next;
  size_ = s.size;
  max_priority_ = s.max_priority;
  samples_ = s.samples;
  observations_.leftCols(size_) = s.observations;
  actions_.leftCols(size_) = s.actions;
  next_observations_.leftCols(size_) = s.next_observations;
  rewards_.head(size_) = s.rewards;
  for (std::int64_t i = 0; i < size_; ++i) {
    terminated_[i] = s.terminated[i];
    truncated_[i] = s.truncated[i];
    horizons_[i] = s.horizons[i];
  }
  if (tree_) {
    tree_.emplace(config_.capacity);
    for (std::int64_t i = 0; i < size_; ++i) tree_->Set(i, s.tree_leaves[i]);
  }
  return true;
}

template <typename S>
void ReplayBuffer<S>::SaveTo(ByteWriter* w) const {
  const State s = Save();
  w->Put<std::uint8_t>(sizeof(S));
  w->Put<std::int64_t>(s.next);
  w->Put<std::int64_t>(s.size);
  w->Put<double>(s.max_priority);
  w->Put<std::int64_t>(s.samples);
  w->PutString(s.rng);
  w->PutMatrix(s.observations);
  w->PutMatrix(s.actions);
  w->PutMatrix(s.rewards);
  w->PutMatrix(s.next_observations);
  const auto flags = [](const std::vector<std::uint8_t>& v) {
    return Eigen::Map<const Eigen::Matrix<std::uint8_t, Eigen::Dynamic, 1>>(v.data(), v.size());
  };
  w->PutMatrix(flags(s.terminated));
  w->PutMatrix(flags(s.truncated));
  w->PutMatrix(Eigen::Map<const Eigen::VectorXd>(s.tree_leaves.data(), s.tree_leaves.size()));
  w->PutMatrix(flags(s.horizons));
}

template <typename S>
void ReplayBuffer<S>::RestoreFrom(ByteReader* r) {
  CheckScalar<S>(*r);
  State s;
  s.next = r->Get<std::int64_t>("next index");
  s.size = r->Get<std::int64_t>("size");
  s.max_priority = r->Get<double>("max priority");
  s.samples = r->Get<std::int64_t>("sample count");
  s.rng = r->GetString("sampling generator");
  s.observations = r->GetMatrix<S>("observations");
  s.actions = r->GetMatrix<S>("actions");
  s.rewards = r->GetMatrix<S>("rewards");
  s.next_observations = r->GetMatrix<S>("next observations");
  const auto terminated = r->GetMatrix<std::uint8_t>("terminated flags");
  const auto truncated = r->GetMatrix<std::uint8_t>("truncated flags");
  const auto leaves = r->GetMatrix<double>("priorities");
  // Checkpoints from before n-step returns end here: every transition one step.
  if (r->AtEnd()) {
    s.horizons.assign(static_cast<std::size_t>(terminated.size()), 1);
  } else {
    const auto horizons = r->GetMatrix<std::uint8_t>("horizons");
    s.horizons.assign(horizons.data(), horizons.data() + horizons.size());
  }
  if (!r->AtEnd()) r->Fail("trailing bytes");
  s.terminated.assign(terminated.data(), terminated.data() + terminated.size());
  s.truncated.assign(truncated.data(), truncated.data() + truncated.size());
  s.tree_leaves.assign(leaves.data(), leaves.data() + leaves.size());
  std::string error;
  if (!Restore(s, &error)) r->Fail(error);
}

template struct TransitionBatch<float>;
template struct TransitionBatch<double>;
template class ReplayBuffer<float>;
template class ReplayBuffer<double>;

}  // namespace serl
