#pragma once

#include <Eigen/Core>
#include <string>

#include "serl/agents/random.h"

namespace serl {

// CAPS (Mysore et al. 2021, "Regularizing Action Policies for Smooth Control with Reinforcement
// Learning"), added to a policy loss: λ_T ‖π(s) − π(s')‖² (temporal: s' the sample's successor)
// + λ_S ‖π(s) − π(s + ε)‖², ε ~ N(0, σ_s²) per observation value (spatial), each averaged over
// the batch. TD3's actor loss and PPO's policy loss (on the mean) take it; 0, 0: off.
struct CapsConfig {
  double temporal_weight{0.0};  // λ_T
  double spatial_weight{0.0};   // λ_S
  double spatial_sigma{0.05};   // σ_s, in the policy's observation units

  bool enabled() const { return temporal_weight > 0.0 || spatial_weight > 0.0; }
  // Errors name the keys as config files spell them (caps_temporal_weight, …).
  bool Validate(std::string* error) const;
};

// The CAPS terms over one forward pass of the policy on 3B columns [s | s' | s + ε], with their
// workspaces, so that no allocation happens once the batch size is steady.
template <typename S>
class CapsTerms {
 public:
  using Matrix = Eigen::Matrix<S, Eigen::Dynamic, Eigen::Dynamic>;

  // Draws ε for a batch of `batch` samples; with λ_S = 0 nothing is drawn (the random stream
  // stays where it is). Without a draw of that size ε is zero.
  void DrawNoise(const CapsConfig& config, Eigen::Index obs_dim, Eigen::Index batch, Rng& rng);

  // The policy's input [s | s' | s + ε]; successor(i) is sample i's s' (a column).
  template <typename Successor>
  const Matrix& Input(const Eigen::Ref<const Matrix>& observations, Successor&& successor) {
    const Eigen::Index b = observations.cols();
    if (noise_.rows() != observations.rows() || noise_.cols() != b)
      noise_.setZero(observations.rows(), b);
    input_.resize(observations.rows(), 3 * b);
    input_.leftCols(b) = observations;
    for (Eigen::Index i = 0; i < b; ++i) input_.col(b + i) = successor(i);
    input_.rightCols(b) = observations + noise_;
    return input_;
  }

  // The terms' value for the policy's outputs on Input() (act × 3B). The policy's output
  // gradient of the whole loss goes to output_gradient(): `rest` (act × B, the gradient of the
  // rest of the loss with respect to π(s)) plus the terms' own, in the three blocks.
  double Loss(const CapsConfig& config, const Eigen::Ref<const Matrix>& outputs,
              const Eigen::Ref<const Matrix>& rest);
  const Matrix& output_gradient() const { return output_grad_; }

 private:
  Matrix input_, noise_, temporal_gap_, spatial_gap_, output_grad_;
};

extern template class CapsTerms<float>;
extern template class CapsTerms<double>;

}  // namespace serl
