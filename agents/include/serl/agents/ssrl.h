#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "serl/agents/adam.h"
#include "serl/agents/binary_format.h"
#include "serl/agents/mlp.h"
#include "serl/agents/random.h"

namespace serl {

// The SSRL-style baseline (Zha et al. 2021, "Simplifying Deep Reinforcement Learning via
// Self-Supervision", the paper's ref. [3]; docs/algorithms.md "SSRL-style"): no critic and no
// policy gradient. Defaults: that paper's continuous-control values.
struct SsrlConfig {
  std::vector<int> hidden{64, 64};
  AdamConfig optimizer{2.5e-4};
  int buffer_transitions{1000};  // the self-supervised buffer's capacity
  int updates_per_episode{5};
  int batch_size{256};

  bool Validate(std::string* error) const;
};

// Transitions (s, a) labelled with the return of the episode they came from, kept sorted by
// that return, best first, and capped at `capacity` transitions: an episode enters whole at
// its rank, after the stored episodes of equal return, and the worst transitions fall off
// the end (so the best episodes survive, the one at the boundary possibly in part).
// AddEpisode and Sample do not allocate.
template <typename S>
class ReturnSortedBuffer {
 public:
  using Matrix = Eigen::Matrix<S, Eigen::Dynamic, Eigen::Dynamic>;

  ReturnSortedBuffer(int obs_dim, int act_dim, int capacity);

  // An episode's observations and actions (one column per step) and its return.
  void AddEpisode(const Eigen::Ref<const Matrix>& observations,
                  const Eigen::Ref<const Matrix>& actions, double episode_return);
  // B transitions drawn uniformly with replacement into the first B columns of the outputs
  // (resized once); requires size() > 0.
  void Sample(int batch_size, Rng& rng, Matrix* observations, Matrix* actions) const;

  int size() const { return size_; }
  int capacity() const { return static_cast<int>(returns_.size()); }
  // Return label of the k-th transition (k < size(), descending in k).
  double ReturnAt(int k) const { return returns_[k]; }
  // The transitions: the first size() columns are valid.
  const Matrix& observations() const { return observations_; }
  const Matrix& actions() const { return actions_; }

  // Its part of a checkpoint section (checkpoint.h): size, observations, actions, returns.
  void SaveTo(ByteWriter* w) const;
  // This buffer with the contents `r` holds, checked first (shapes, size within the capacity,
  // finite, returns sorted).
  ReturnSortedBuffer ReadFrom(ByteReader* r) const;

 private:
  Matrix observations_, actions_;
  Eigen::VectorXd returns_;
  int size_{0};
};

// Policy π(s) (tanh MLP) trained by regression on the buffer: after each episode,
// updates_per_episode Adam steps on L = mean over batch and dimensions of (π(s) − a)².
// Exploration is the caller's: π(s) plus action noise.
template <typename S>
class Ssrl {
 public:
  using Matrix = Eigen::Matrix<S, Eigen::Dynamic, Eigen::Dynamic>;

  Ssrl(int obs_dim, int act_dim, const SsrlConfig& config, std::uint64_t seed);

  template <typename Derived>
  typename Mlp<S>::Columns Act(const Eigen::MatrixBase<Derived>& observations) {
    return policy_.Forward(observations);
  }
  // Adds the episode to the buffer, then trains; returns the mean imitation loss.
  double EndEpisode(const Eigen::Ref<const Matrix>& observations,
                    const Eigen::Ref<const Matrix>& actions, double episode_return);
  // The imitation loss of the last sampled batch; sets the policy's gradients.
  double ImitationLoss(const Matrix& observations, const Matrix& actions);

  const SsrlConfig& config() const { return config_; }
  int obs_dim() const { return policy_.inputs(); }
  int act_dim() const { return policy_.outputs(); }
  Mlp<S>& policy() { return policy_; }
  const ReturnSortedBuffer<S>& buffer() const { return buffer_; }

  // Its checkpoint section (checkpoint.h): the sampling generator, the policy, its optimizer
  // and the buffer.
  static constexpr char kSection[] = "ssrl";
  void SaveTo(ByteWriter* w) const;
  void RestoreFrom(ByteReader* r);

 private:
  SsrlConfig config_;
  Rng rng_;
  Mlp<S> policy_;
  Adam<S> adam_;
  ReturnSortedBuffer<S> buffer_;
  Matrix batch_obs_, batch_act_, grad_;
};

extern template class ReturnSortedBuffer<float>;
extern template class ReturnSortedBuffer<double>;
extern template class Ssrl<float>;
extern template class Ssrl<double>;

}  // namespace serl
