#pragma once

#include <Eigen/Core>
#include <cstdint>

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
template <typename S>
class Adam {
 public:
  using Vector = Eigen::Matrix<S, Eigen::Dynamic, 1>;

  Adam(Eigen::Index parameter_count, const AdamConfig& config);

  void Step(Vector& parameters, const Vector& gradients);

  const AdamConfig& config() const { return config_; }
  std::int64_t steps() const { return t_; }
  // Moments and step count, for checkpoints.
  Vector& first_moment() { return m_; }
  Vector& second_moment() { return v_; }
  std::int64_t& mutable_steps() { return t_; }

 private:
  AdamConfig config_;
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

extern template class Adam<float>;
extern template class Adam<double>;

}  // namespace serl
