#include "serl/agents/adam.h"

#include <algorithm>
#include <cmath>

namespace serl {

template <typename S>
Adam<S>::Adam(Eigen::Index parameter_count, const AdamConfig& config)
    : config_(config), m_(Vector::Zero(parameter_count)), v_(Vector::Zero(parameter_count)) {}

template <typename S>
void Adam<S>::BeginStep() {
  ++t_;
  const double correction1 = 1.0 - std::pow(config_.beta1, static_cast<double>(t_));
  const double correction2 = 1.0 - std::pow(config_.beta2, static_cast<double>(t_));
  step_size_ = S(config_.learning_rate / correction1);
  inv_sqrt_c2_ = S(1.0 / std::sqrt(correction2));
}

template <typename S>
template <typename G>
void Adam<S>::UpdateRange(Vector& parameters, G& gradients, Eigen::Index begin, Eigen::Index end,
                          const PolyakTarget<S>* polyak) {
  const S b1 = S(config_.beta1), b2 = S(config_.beta2);
  const S eps = S(config_.epsilon);
  // In L1-sized chunks, so that each chunk's arrays are read from memory once while Eigen
  // vectorizes the statements (a plain scalar loop would not vectorize sqrt).
  for (Eigen::Index at = begin; at < end; at += kAdamChunk) {
    const Eigen::Index len = std::min(kAdamChunk, end - at);
    auto m = m_.segment(at, len).array();
    auto v = v_.segment(at, len).array();
    auto g = gradients.segment(at, len).array();
    auto theta = parameters.segment(at, len).array();
    m = b1 * m + (S(1) - b1) * g;
    v = b2 * v + (S(1) - b2) * g.square();
    theta -= step_size_ * m / (v.sqrt() * inv_sqrt_c2_ + eps);
    if constexpr (!std::is_const_v<G>) g.setZero();
    if (polyak != nullptr) {
      // θ' ← τ θ + (1 − τ) θ', as PolyakUpdate writes it.
      auto target = polyak->parameters->segment(at, len).array();
      target = S(polyak->tau) * theta + S(1.0 - polyak->tau) * target;
    }
  }
}

template <typename S>
void Adam<S>::Step(Vector& parameters, const Vector& gradients) {
  BeginStep();
  UpdateRange(parameters, gradients, 0, parameters.size(), nullptr);
}

template <typename S>
void Adam<S>::StepAndClear(Vector& parameters, Vector& gradients, const PolyakTarget<S>* polyak) {
  BeginStep();
  UpdateRange(parameters, gradients, 0, parameters.size(), polyak);
}

template <typename S>
void Adam<S>::StepLane(Vector& parameters, Vector& gradients, int lane,
                       const PolyakTarget<S>* polyak) {
  const LaneRange range = AdamLaneRange(parameters.size(), lane);
  UpdateRange(parameters, gradients, range.begin, range.end, polyak);
}

template <typename S>
void Adam<S>::SaveTo(ByteWriter* w) const {
  w->Put<std::int64_t>(t_);
  w->PutMatrix(m_);
  w->PutMatrix(v_);
}

template <typename S>
Adam<S> Adam<S>::ReadFrom(ByteReader* r, const std::string& what) const {
  Adam read = *this;
  read.t_ = r->Get<std::int64_t>(what + " steps");
  if (read.t_ < 0) r->Fail(what + ": negative step count");
  for (Vector* moment : {&read.m_, &read.v_}) {
    const Eigen::Matrix<S, Eigen::Dynamic, Eigen::Dynamic> v = r->GetMatrix<S>(what + " moments");
    if (v.cols() != 1 || v.rows() != m_.size()) r->Fail(what + ": moments of the wrong length");
    // A NaN moment would turn every parameter it touches into NaN at the next step.
    if (!v.allFinite()) r->Fail(what + ": non-finite moments");
    if (moment == &read.v_ && (v.array() < S(0)).any()) r->Fail(what + ": negative second moments");
    *moment = v;
  }
  return read;
}

template class Adam<float>;
template class Adam<double>;

}  // namespace serl
