#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>

#include "serl/agents/binary_format.h"
#include "serl/agents/lane_pool.h"

namespace serl {

struct AdamConfig {
  double learning_rate{1e-4};  // Table I: LR actor = LR critic = 0.0001
  double beta1{0.9};           // PyTorch's defaults, as the paper's code would have used
  double beta2{0.999};
  double epsilon{1e-8};
};

// Adam (Kingma & Ba 2015) with bias correction, as torch.optim.Adam computes it:
//   m ← β1 m + (1 − β1) g,   v ← β2 v + (1 − β2) g²,
//   θ ← θ − lr/(1 − β1^t) · m / (√v / √(1 − β2^t) + ε).
// A target network's parameters that a step also Polyak-averages into (see PolyakUpdate), in
// the same pass over memory as the step.
template <typename S>
struct PolyakTarget {
  Eigen::Matrix<S, Eigen::Dynamic, 1>* parameters;
  double tau;
};

template <typename S>
class Adam {
 public:
  using Vector = Eigen::Matrix<S, Eigen::Dynamic, 1>;

  Adam(Eigen::Index parameter_count, const AdamConfig& config);

  void Step(Vector& parameters, const Vector& gradients);
  // The same step, leaving the gradients zero for the next accumulation (Mlp::Backward adds);
  // with `polyak`, then PolyakUpdate(parameters, tau, *target) in the same pass, same bits.
  void StepAndClear(Vector& parameters, Vector& gradients, const PolyakTarget<S>* polyak = nullptr);
  // The same step in lanes of a LanePool: BeginStep() once, then StepLane for lane 0 and 1
  // (at once, if wanted), each on its part of the vectors (split at whole chunks, so the bits
  // are the same as StepAndClear's).
  void BeginStep();
  void StepLane(Vector& parameters, Vector& gradients, int lane,
                const PolyakTarget<S>* polyak = nullptr);

  const AdamConfig& config() const { return config_; }
  std::int64_t steps() const { return t_; }
  Vector& first_moment() { return m_; }
  Vector& second_moment() { return v_; }
  const Vector& first_moment() const { return m_; }
  const Vector& second_moment() const { return v_; }

  // Its part of a checkpoint section (checkpoint.h): step count, then the moments.
  void SaveTo(ByteWriter* w) const;
  // This optimizer with the step count and moments `r` holds, checked first (count ≥ 0, moments
  // finite and of this optimizer's size, second moments ≥ 0); `what` names it in errors.
  Adam ReadFrom(ByteReader* r, const std::string& what) const;

 private:
  // The step on [begin, end), with the factors of BeginStep; clears the gradients if asked.
  template <typename G>
  void UpdateRange(Vector& parameters, G& gradients, Eigen::Index begin, Eigen::Index end,
                   const PolyakTarget<S>* polyak);

  AdamConfig config_;
  S step_size_{0}, inv_sqrt_c2_{0};  // lr/(1 − β1^t), 1/√(1 − β2^t) of the current step
  Vector m_;
  Vector v_;
  std::int64_t t_{0};
};

// Polyak averaging into a target copy: θ' ← τ θ + (1 − τ) θ'.
template <typename S>
void PolyakUpdate(const Eigen::Matrix<S, Eigen::Dynamic, 1>& online, double tau,
                  Eigen::Matrix<S, Eigen::Dynamic, 1>& target) {
  target = S(tau) * online + S(1.0 - tau) * target;
}
// Adam and Polyak work in chunks of this many elements; lanes split at whole chunks.
inline constexpr Eigen::Index kAdamChunk = 1024;
// The part of an n-element parameter vector that StepLane's lane `lane` updates.
inline LaneRange AdamLaneRange(Eigen::Index n, int lane) {
  return SplitForLane(n, lane, kAdamChunk);
}

extern template class Adam<float>;
extern template class Adam<double>;

}  // namespace serl
