#include "serl/agents/mlp.h"

#include <cmath>
#include <stdexcept>

#include "serl/kinematics/validate.h"

namespace serl {

template <typename S>
Mlp<S>::Mlp(std::vector<int> sizes, OutputActivation output)
    : sizes_(std::move(sizes)), output_(output) {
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
  }
  params_ = Vector::Zero(offset);
  grads_ = Vector::Zero(offset);
  activations_.resize(sizes_.size());
  deltas_.resize(sizes_.size());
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
void Mlp<S>::Reserve(Eigen::Index batch) {
  if (activations_[0].cols() >= batch) return;
  for (std::size_t l = 0; l < sizes_.size(); ++l) {
    activations_[l].resize(sizes_[l], batch);
    deltas_[l].resize(sizes_[l], batch);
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
