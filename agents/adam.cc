#include "serl/agents/adam.h"

#include <algorithm>
#include <cmath>

namespace serl {

template <typename S>
Adam<S>::Adam(Eigen::Index parameter_count, const AdamConfig& config)
    : config_(config), m_(Vector::Zero(parameter_count)), v_(Vector::Zero(parameter_count)) {}

template <typename S>
void Adam<S>::Step(Vector& parameters, const Vector& gradients) {
  ++t_;
  const S b1 = S(config_.beta1), b2 = S(config_.beta2);
  const double correction1 = 1.0 - std::pow(config_.beta1, static_cast<double>(t_));
  const double correction2 = 1.0 - std::pow(config_.beta2, static_cast<double>(t_));
  const S step_size = S(config_.learning_rate / correction1);
  const S inv_sqrt_c2 = S(1.0 / std::sqrt(correction2));
  const S eps = S(config_.epsilon);
  // In L1-sized chunks, so that each chunk's five arrays are read from memory once while
  // Eigen vectorizes the three statements (a plain scalar loop would not vectorize sqrt).
  constexpr Eigen::Index kChunk = 1024;
  for (Eigen::Index begin = 0, n = parameters.size(); begin < n; begin += kChunk) {
    const Eigen::Index len = std::min(kChunk, n - begin);
    auto m = m_.segment(begin, len).array();
    auto v = v_.segment(begin, len).array();
    const auto g = gradients.segment(begin, len).array();
    m = b1 * m + (S(1) - b1) * g;
    v = b2 * v + (S(1) - b2) * g.square();
    parameters.segment(begin, len).array() -= step_size * m / (v.sqrt() * inv_sqrt_c2 + eps);
  }
}

template class Adam<float>;
template class Adam<double>;

}  // namespace serl
