#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "serl/agents/binary_format.h"
#include "serl/agents/random.h"
#include "serl/agents/sum_tree.h"

namespace serl {

struct ReplayConfig {
  std::int64_t capacity{50000};  // Table I
  bool prioritized{true};        // Table I: PER
  double alpha{0.5};             // Table I: priority exponent
  double beta{0.4};              // Table I: initial importance-sampling exponent
  // β rises linearly to 1 over this many Sample() calls (≈ the run's gradient updates).
  std::int64_t beta_anneal_samples{200000};
  double priority_epsilon{1e-6};  // priorities are |δ| + ε, so no transition starves

  bool Validate(std::string* error) const;
};

// A sampled minibatch, one transition per column. Storage is reused between samples.
template <typename S>
struct TransitionBatch {
  using Matrix = Eigen::Matrix<S, Eigen::Dynamic, Eigen::Dynamic>;
  using Vector = Eigen::Matrix<S, Eigen::Dynamic, 1>;
  Matrix observation;       // obs_dim × B
  Matrix action;            // act_dim × B
  Vector reward;            // B
  Matrix next_observation;  // obs_dim × B
  Vector terminated;        // B, 1 where the episode ended in the goal set (no bootstrap)
  // B, the steps n between observation and next_observation (reward is their discounted
  // sum): the target bootstraps with γⁿ.
  Eigen::Matrix<std::uint8_t, Eigen::Dynamic, 1> horizon;
  Vector weight;                      // B, importance-sampling weights (1 for uniform replay)
  std::vector<std::int64_t> indices;  // where each column came from, for UpdatePriorities

  void Resize(int obs_dim, int act_dim, int batch);
  int size() const { return static_cast<int>(reward.size()); }
};

// Ring buffer of transitions, sampled uniformly or by prioritized experience replay (Schaul et
// al. 2016, proportional variant): P(i) = p_i^α / Σ_k p_k^α, drawn stratified over B equal
// segments of the total; weights w_i = (N P(i))^−β normalized by the largest weight in the
// buffer, (N P_min)^−β; new transitions enter at the largest priority seen so far.
// The buffer owns its sampling generator. Add and Sample do not allocate.
template <typename S>
class ReplayBuffer {
 public:
  using Matrix = Eigen::Matrix<S, Eigen::Dynamic, Eigen::Dynamic>;
  using Vector = Eigen::Matrix<S, Eigen::Dynamic, 1>;

  ReplayBuffer(int obs_dim, int act_dim, const ReplayConfig& config, std::uint64_t seed);

  // `truncated` is kept for bookkeeping; only `terminated` stops the bootstrap. `horizon`: the
  // steps from observation to next_observation (n-step returns), 1 to kMaxHorizon.
  static constexpr int kMaxHorizon = 255;
  template <typename O, typename A, typename N>
  void Add(const Eigen::MatrixBase<O>& observation, const Eigen::MatrixBase<A>& action, S reward,
           const Eigen::MatrixBase<N>& next_observation, bool terminated, bool truncated,
           int horizon = 1);

  // Fills `batch` (resized to B once) with B transitions; requires size() > 0.
  void Sample(int batch_size, TransitionBatch<S>* batch);
  // Priorities |δ_i| + ε for the sampled columns (no-op for uniform replay).
  void UpdatePriorities(const std::vector<std::int64_t>& indices, const Vector& td_errors);

  std::int64_t size() const { return size_; }
  std::int64_t capacity() const { return config_.capacity; }
  const ReplayConfig& config() const { return config_; }
  int obs_dim() const { return static_cast<int>(observations_.rows()); }
  int act_dim() const { return static_cast<int>(actions_.rows()); }
  // Current β of the importance weights.
  double beta() const;
  // Probability P(i) of drawing transition i (uniform: 1/size).
  double Probability(std::int64_t index) const;

  // State for checkpoints: everything needed to continue sampling identically.
  struct State;
  State Save() const;
  // False with *error when `state` does not fit this buffer's shapes and capacity.
  bool Restore(const State& state, std::string* error);

  // Its checkpoint section (checkpoint.h): State, field by field.
  static constexpr char kSection[] = "replay";
  void SaveTo(ByteWriter* w) const;
  void RestoreFrom(ByteReader* r);

 private:
  void SetPriority(std::int64_t index, double priority);

  ReplayConfig config_;
  Matrix observations_;
  Matrix actions_;
  Vector rewards_;
  Matrix next_observations_;
  Eigen::Matrix<std::uint8_t, Eigen::Dynamic, 1> terminated_;
  Eigen::Matrix<std::uint8_t, Eigen::Dynamic, 1> truncated_;
  Eigen::Matrix<std::uint8_t, Eigen::Dynamic, 1> horizons_;
  std::int64_t next_{0};
  std::int64_t size_{0};
  std::optional<SumTree> tree_;  // holds p_i^α when prioritized
  double max_priority_{1.0};     // largest |δ| + ε seen
  std::int64_t samples_{0};      // Sample() calls, for the β schedule
  Rng rng_;
};

template <typename S>
struct ReplayBuffer<S>::State {
  std::int64_t next{0};
  std::int64_t size{0};
  double max_priority{1.0};
  std::int64_t samples{0};
  std::string rng;
  Matrix observations, actions, next_observations;  // first `size` columns
  Vector rewards;
  std::vector<std::uint8_t> terminated, truncated, horizons;
  std::vector<double> tree_leaves;  // p_i^α per stored transition (prioritized only)
};

extern template class ReplayBuffer<float>;
extern template class ReplayBuffer<double>;
extern template struct TransitionBatch<float>;
extern template struct TransitionBatch<double>;

template <typename S>
template <typename O, typename A, typename N>
void ReplayBuffer<S>::Add(const Eigen::MatrixBase<O>& observation,
                          const Eigen::MatrixBase<A>& action, S reward,
                          const Eigen::MatrixBase<N>& next_observation, bool terminated,
                          bool truncated, int horizon) {
  observations_.col(next_) = observation.template cast<S>();
  actions_.col(next_) = action.template cast<S>();
  rewards_[next_] = reward;
  next_observations_.col(next_) = next_observation.template cast<S>();
  terminated_[next_] = terminated ? 1 : 0;
  truncated_[next_] = truncated ? 1 : 0;
  horizons_[next_] = static_cast<std::uint8_t>(std::clamp(horizon, 1, kMaxHorizon));
  if (tree_) SetPriority(next_, max_priority_);
  next_ = (next_ + 1) % config_.capacity;
  size_ = std::min(size_ + 1, config_.capacity);
}

}  // namespace serl
