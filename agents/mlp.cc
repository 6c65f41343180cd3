#include "serl/agents/mlp.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "serl/base/validate.h"

namespace serl {

template <typename S>
Mlp<S>::Mlp(std::vector<int> sizes, OutputActivation output, HiddenNorm norm)
    : sizes_(std::move(sizes)), output_(output), norm_(norm) {
  if (sizes_.size() < 2) throw std::invalid_argument("Mlp: needs at least input and output sizes");
  Eigen::Index offset = 0;
  for (int l = 0; l < layers(); ++l) {
    if (sizes_[l] <= 0 || sizes_[l + 1] <= 0)
      throw std::invalid_argument("Mlp: layer sizes must be positive");
    // Keep every block 16-element aligned so that the maps may assume alignment.
    auto align = [](Eigen::Index n) { return (n + 15) / 16 * 16; };
    weight_offset_.push_back(offset);
    offset += align(static_cast<Eigen::Index>(sizes_[l]) * sizes_[l + 1]);
    bias_offset_.push_back(offset);
    offset += align(sizes_[l + 1]);
    gain_offset_.push_back(offset);
    shift_offset_.push_back(offset);
    if (Normalizes(l)) {
      offset += align(sizes_[l + 1]);
      shift_offset_.back() = offset;
      offset += align(sizes_[l + 1]);
    }
  }
  params_ = Vector::Zero(offset);
  grads_ = Vector::Zero(offset);
  activations_.resize(sizes_.size());
  deltas_.resize(sizes_.size());
  normalized_.resize(sizes_.size());
  norm_deltas_.resize(sizes_.size());
  inverse_std_.resize(sizes_.size());
  for (int l = 0; l < layers(); ++l)
    if (Normalizes(l)) NormGain(l).setOnes();
}

template <typename S>
void Mlp<S>::InitPyTorchDefault(Rng& rng) {
  for (int l = 0; l < layers(); ++l) {
    const double bound = 1.0 / std::sqrt(static_cast<double>(sizes_[l]));
    auto draw = [&] { return static_cast<S>((2.0 * Uniform01(rng) - 1.0) * bound); };
    MatrixMap W = Weight(l);
    for (Eigen::Index k = 0; k < W.size(); ++k) W.data()[k] = draw();
    auto b = Bias(l);
    for (Eigen::Index k = 0; k < b.size(); ++k) b[k] = draw();
    if (Normalizes(l)) {
      NormGain(l).setOnes();
      NormShift(l).setZero();
    }
  }
}

template <typename S>
typename Mlp<S>::MatrixMap Mlp<S>::Weight(int layer) {
  return MatrixMap(params_.data() + weight_offset_[layer], sizes_[layer + 1], sizes_[layer]);
}

template <typename S>
typename Mlp<S>::ConstMatrixMap Mlp<S>::Weight(int layer) const {
  return ConstMatrixMap(params_.data() + weight_offset_[layer], sizes_[layer + 1], sizes_[layer]);
}

template <typename S>
Eigen::Map<typename Mlp<S>::Vector> Mlp<S>::Bias(int layer) {
  return Eigen::Map<Vector>(params_.data() + bias_offset_[layer], sizes_[layer + 1]);
}

template <typename S>
Eigen::Map<const typename Mlp<S>::Vector> Mlp<S>::Bias(int layer) const {
  return Eigen::Map<const Vector>(params_.data() + bias_offset_[layer], sizes_[layer + 1]);
}

template <typename S>
Eigen::Map<typename Mlp<S>::Vector> Mlp<S>::NormGain(int layer) {
  return Eigen::Map<Vector>(params_.data() + gain_offset_[layer], sizes_[layer + 1]);
}

template <typename S>
Eigen::Map<typename Mlp<S>::Vector> Mlp<S>::NormShift(int layer) {
  return Eigen::Map<Vector>(params_.data() + shift_offset_[layer], sizes_[layer + 1]);
}

template <typename S>
void Mlp<S>::PrepareBatch(Eigen::Index batch) {
  batch_ = batch;
  if (activations_[0].cols() >= batch) return;
  for (std::size_t l = 0; l < sizes_.size(); ++l) {
    activations_[l].resize(sizes_[l], batch);
    deltas_[l].resize(sizes_[l], batch);
    if (l > 0 && Normalizes(static_cast<int>(l) - 1)) {
      normalized_[l].resize(sizes_[l], batch);
      norm_deltas_[l].resize(sizes_[l], batch);
      inverse_std_[l].resize(batch);
    }
  }
}

template <typename S>
double Mlp<S>::MultiplyAddsPerSample() const {
  double macs = 0.0;
  for (int l = 0; l < layers(); ++l) macs += static_cast<double>(sizes_[l]) * sizes_[l + 1];
  return macs;
}

template <typename S>
LaneRange Mlp<S>::LaneSamples(int lane) const {
  if (lane == kAllSamples) return {0, batch_};
  Eigen::Index middle = SplitForLane(batch_, 0, Eigen::internal::gebp_traits<S, S>::nr).end;
  // Eigen computes a one-column product as a matrix–vector product, and a product with
  // rows + depth + columns below a threshold coefficient by coefficient: each sums in another
  // order than the matrix kernel, so a batch that would leave such a part stays whole.
  const Eigen::Index smallest = std::min(middle, batch_ - middle);
  int narrowest = sizes_[0] + sizes_[1];
  for (int l = 1; l < layers(); ++l) narrowest = std::min(narrowest, sizes_[l] + sizes_[l + 1]);
  if (smallest < 2 || narrowest + smallest < EIGEN_GEMM_TO_COEFFBASED_THRESHOLD) middle = batch_;
  return lane == 0 ? LaneRange{0, middle} : LaneRange{middle, batch_};
}

template <typename S>
void Mlp<S>::ForwardSamples(LaneRange samples) {
  if (samples.size() == 0) return;
  for (int l = 0; l < layers(); ++l) {
    ForwardLayer(l, samples);
    if (Normalizes(l)) NormalizeLayer(l, samples);
  }
}

template <typename S>
void Mlp<S>::BackpropagateSamples(LaneRange samples, int lowest) {
  if (samples.size() == 0) return;
  for (int l = layers() - 1; l >= lowest; --l) BackpropagateStep(l, samples);
}

template <typename S>
void Mlp<S>::ForwardLayer(int layer, LaneRange samples) {
  auto z = activations_[layer + 1].middleCols(samples.begin, samples.size());
  z.noalias() = Weight(layer) * activations_[layer].middleCols(samples.begin, samples.size());
  z.colwise() += Bias(layer);
  if (Normalizes(layer)) {
    // NormalizeLayer applies the ReLU after the normalization.
  } else if (layer + 1 < layers()) {
    z = z.cwiseMax(S(0));
  } else if (output_ == OutputActivation::kTanh) {
    z = z.array().tanh();
  }
}

template <typename S>
void Mlp<S>::BackpropagateLayer(int layer, LaneRange samples) {
  // δ_{l-1} = W_lᵀ δ_l ⊙ relu'(z_{l-1}) (ReLU' is 1 where the activation is positive).
  auto delta_in = deltas_[layer].middleCols(samples.begin, samples.size());
  delta_in.noalias() =
      Weight(layer).transpose() * deltas_[layer + 1].middleCols(samples.begin, samples.size());
  if (layer > 0) {
    const auto a_in = activations_[layer].middleCols(samples.begin, samples.size());
    delta_in = (a_in.array() > S(0)).select(delta_in.array(), S(0)).matrix();
  }
}

template <typename S>
void Mlp<S>::NormalizeLayer(int layer, LaneRange samples) {
  const Eigen::Index out = layer + 1;
  auto z = activations_[out].middleCols(samples.begin, samples.size());
  auto x_hat = normalized_[out].middleCols(samples.begin, samples.size());
  const S n = static_cast<S>(sizes_[out]);
  for (Eigen::Index c = 0; c < samples.size(); ++c) {
    const S mean = z.col(c).sum() / n;
    x_hat.col(c) = z.col(c).array() - mean;
    const S variance = x_hat.col(c).squaredNorm() / n;
    const S inverse_std = S(1) / std::sqrt(variance + S(kNormEpsilon));
    x_hat.col(c) *= inverse_std;
    inverse_std_[out][samples.begin + c] = inverse_std;
  }
  const auto g = NormGain(layer).array();
  const auto s = NormShift(layer).array();
  z = ((x_hat.array().colwise() * g).colwise() + s).cwiseMax(S(0)).matrix();
}

template <typename S>
void Mlp<S>::BackpropagateNorm(int layer, LaneRange samples) {
  // With u = g ⊙ ẑ + s and ẑ = (z − μ)/σ over the n units of a sample:
  // δẑ = g ⊙ δu, δz = (δẑ − mean(δẑ) − ẑ mean(δẑ ⊙ ẑ)) / σ.
  const Eigen::Index out = layer + 1;
  auto delta = deltas_[out].middleCols(samples.begin, samples.size());
  norm_deltas_[out].middleCols(samples.begin, samples.size()) = delta;  // δu, for dL/dg, dL/ds
  const auto x_hat = normalized_[out].middleCols(samples.begin, samples.size());
  delta = (delta.array().colwise() * NormGain(layer).array()).matrix();
  const S n = static_cast<S>(sizes_[out]);
  for (Eigen::Index c = 0; c < samples.size(); ++c) {
    const S mean_delta = delta.col(c).sum() / n;
    const S mean_projection = delta.col(c).dot(x_hat.col(c)) / n;
    delta.col(c) =
        inverse_std_[out][samples.begin + c] *
        (delta.col(c).array() - mean_delta - x_hat.col(c).array() * mean_projection).matrix();
  }
}

template <typename S>
void Mlp<S>::AccumulateParameterGradients(int lane) {
  for (int l = 0; l < layers(); ++l) AccumulateLayerLane(l, lane);
}

template <typename S>
void Mlp<S>::BackpropagateUpper() {
  const LaneRange all = LaneSamples(kAllSamples);
  for (int l = layers() - 1; l >= 2; --l) BackpropagateStep(l, all);
}

template <typename S>
void Mlp<S>::BackpropagateLowerLane(int lane) {
  if (lane == 0) {
    if (layers() >= 2) BackpropagateStep(1, LaneSamples(kAllSamples));
    AccumulateLayerLane(0, kAllSamples);
  } else {
    for (int l = 1; l < layers(); ++l) AccumulateLayerLane(l, kAllSamples);
  }
}

template <typename S>
void Mlp<S>::AccumulateLayerLane(int l, int lane) {
  const Eigen::Index rows = sizes_[l + 1], cols = sizes_[l];
  // Lanes take column blocks of dW_l (contiguous memory: a row split would interleave the two
  // cores' cache lines, and their prefetchers would fight over them), cut at a multiple of the
  // kernel's column block, so that each element is the same sum as in the whole product; lane
  // 1 takes the bias. Products small enough for Eigen's coefficient-wise path stay whole, on
  // lane 0.
  if (lane == kAllSamples) {
    AccumulateLayerGradients(l, {0, cols}, true);
  } else if (rows + cols / 2 + batch_ >= EIGEN_GEMM_TO_COEFFBASED_THRESHOLD) {
    AccumulateLayerGradients(l, SplitForLane(cols, lane, Eigen::internal::gebp_traits<S, S>::nr),
                             lane == 1);
  } else if (lane == 0) {
    AccumulateLayerGradients(l, {0, cols}, true);
  }
}

template <typename S>
void Mlp<S>::BackpropagateStep(int layer, LaneRange samples) {
  BackpropagateLayer(layer, samples);
  if (layer > 0 && Normalizes(layer - 1)) BackpropagateNorm(layer - 1, samples);
}

template <typename S>
void Mlp<S>::AccumulateLayerGradients(int l, LaneRange columns, bool with_bias) {
  const Eigen::Index rows = sizes_[l + 1], cols = sizes_[l];
  const auto delta = deltas_[l + 1].leftCols(batch_);
  const auto inputs = activations_[l].leftCols(batch_).middleRows(columns.begin, columns.size());
  // dL/dW_l += δ_l a_{l-1}ᵀ, dL/db_l += Σ_batch δ_l.
  if (columns.size() > 0) {
    MatrixMap(grads_.data() + weight_offset_[l], rows, cols)
        .middleCols(columns.begin, columns.size())
        .noalias() += delta * inputs.transpose();
  }
  if (!with_bias) return;
  Eigen::Map<Vector>(grads_.data() + bias_offset_[l], rows) += delta.rowwise().sum();
  if (Normalizes(l)) {  // dL/dg = Σ_batch δu ⊙ ẑ, dL/ds = Σ_batch δu
    const auto delta_u = norm_deltas_[l + 1].leftCols(batch_);
    Eigen::Map<Vector>(grads_.data() + gain_offset_[l], rows) +=
        (delta_u.array() * normalized_[l + 1].leftCols(batch_).array()).matrix().rowwise().sum();
    Eigen::Map<Vector>(grads_.data() + shift_offset_[l], rows) += delta_u.rowwise().sum();
  }
}

std::vector<int> LayerSizes(int inputs, const std::vector<int>& hidden, int outputs) {
  std::vector<int> sizes{inputs};
  sizes.insert(sizes.end(), hidden.begin(), hidden.end());
  sizes.push_back(outputs);
  return sizes;
}

bool CheckHiddenSizes(std::string* error, std::string_view key, const std::vector<int>& hidden) {
  for (int h : hidden)
    if (!CheckInRange(error, key, h, 1, 1 << 16)) return false;
  return true;
}

template class Mlp<float>;
template class Mlp<double>;

}  // namespace serl
