#pragma once

#include <Eigen/Core>
#include <vector>

#include "serl/agents/replay_buffer.h"

namespace serl {

// Turns an episode's one-step transitions into n-step ones (Sutton & Barto 2018, §7.1) on their
// way into a replay buffer: (s_t, a_t, R = Σ_{k<m} γ^k r_{t+k}, s_{t+m}, m) with m = n, or fewer
// at the end of an episode. A termination cuts the return (the target does not bootstrap); a
// truncation (time limit) keeps it, bootstrapped from the last state with γ^m. n = 1 hands each
// step on unchanged. Holds at most n − 1 steps between calls, none after an episode's last step,
// and allocates nothing after construction.
template <typename S>
class NStepReturns {
 public:
  NStepReturns(int obs_dim, int act_dim, int n, double gamma);

  int n() const { return n_; }
  // Steps held back, waiting for their n-th successor.
  int pending() const { return count_; }

  template <typename O, typename A, typename N>
  void Add(const Eigen::MatrixBase<O>& observation, const Eigen::MatrixBase<A>& action,
           double reward, const Eigen::MatrixBase<N>& next_observation, bool terminated,
           bool truncated, ReplayBuffer<S>* replay);

 private:
  // The oldest pending step, its return over the pending steps, into `replay`.
  template <typename N>
  void EmitOldest(const Eigen::MatrixBase<N>& next_observation, bool terminated, bool truncated,
                  ReplayBuffer<S>* replay);

  int n_;
  std::vector<double> gamma_powers_;                                         // γ^k, k < n
  Eigen::Matrix<S, Eigen::Dynamic, Eigen::Dynamic> observations_, actions_;  // a ring of n
  std::vector<double> rewards_;
  int head_{0};   // the oldest pending step
  int count_{0};  // pending steps
};

template <typename S>
NStepReturns<S>::NStepReturns(int obs_dim, int act_dim, int n, double gamma)
    : n_(n), observations_(obs_dim, n), actions_(act_dim, n), rewards_(n) {
  for (int k = 0; k < n; ++k) gamma_powers_.push_back(k == 0 ? 1.0 : gamma_powers_.back() * gamma);
}

template <typename S>
template <typename O, typename A, typename N>
void NStepReturns<S>::Add(const Eigen::MatrixBase<O>& observation,
                          const Eigen::MatrixBase<A>& action, double reward,
                          const Eigen::MatrixBase<N>& next_observation, bool terminated,
                          bool truncated, ReplayBuffer<S>* replay) {
  const int slot = (head_ + count_) % n_;
  observations_.col(slot) = observation.template cast<S>();
  actions_.col(slot) = action.template cast<S>();
  rewards_[slot] = reward;
  ++count_;
  const bool last = terminated || truncated;
  if (count_ == n_) EmitOldest(next_observation, last && terminated, last && truncated, replay);
  if (last)
    while (count_ > 0) EmitOldest(next_observation, terminated, truncated, replay);
}

template <typename S>
template <typename N>
void NStepReturns<S>::EmitOldest(const Eigen::MatrixBase<N>& next_observation, bool terminated,
                                 bool truncated, ReplayBuffer<S>* replay) {
  double ret = 0.0;
  for (int k = 0; k < count_; ++k) ret += gamma_powers_[k] * rewards_[(head_ + k) % n_];
  replay->Add(observations_.col(head_), actions_.col(head_), static_cast<S>(ret), next_observation,
              terminated, truncated, count_);
  head_ = (head_ + 1) % n_;
  --count_;
}

}  // namespace serl
