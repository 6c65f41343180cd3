#include "serl/control/deployed_actor.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace serl {
namespace {

// y = b + W x, each y(o) summed over i in order (the loop over o is the vectorized one; it
// leaves each output's order of summation as it is).
void Affine(const std::vector<float>& weights, const std::vector<float>& bias, int inputs,
            int outputs, const double* x, double* y) {
  for (int o = 0; o < outputs; ++o) y[o] = static_cast<double>(bias[o]);
  for (int i = 0; i < inputs; ++i) {
    const double xi = x[i];
    const float* w = weights.data() + static_cast<std::size_t>(i) * outputs;
    for (int o = 0; o < outputs; ++o) y[o] += static_cast<double>(w[o]) * xi;
  }
}

}  // namespace

DeployedActor::DeployedActor(const Mlp<float>& network)
    : tanh_output_(network.output_activation() == OutputActivation::kTanh) {
  if (network.hidden_norm() != HiddenNorm::kNone)
    throw std::invalid_argument("DeployedActor: a layer-normalized actor cannot be deployed");
  int widest = 0;
  for (int l = 0; l < network.layers(); ++l) {
    const auto W = network.Weight(l);
    const auto b = network.Bias(l);
    layers_.push_back({static_cast<int>(W.cols()), static_cast<int>(W.rows()),
                       std::vector<float>(W.data(), W.data() + W.size()),
                       std::vector<float>(b.data(), b.data() + b.size())});
    widest = std::max(widest, static_cast<int>(W.rows()));
  }
  even_.resize(widest);
  odd_.resize(widest);
}

void DeployedActor::Act(const double* observation, double* action) const {
  const double* x = observation;
  for (std::size_t l = 0; l < layers_.size(); ++l) {
    const Layer& layer = layers_[l];
    const bool last = l + 1 == layers_.size();
    double* y = last ? action : (l % 2 == 0 ? even_.data() : odd_.data());
    Affine(layer.weights, layer.bias, layer.inputs, layer.outputs, x, y);
    if (!last) {
      for (int o = 0; o < layer.outputs; ++o) y[o] = y[o] > 0.0 ? y[o] : 0.0;  // ReLU
    } else if (tanh_output_) {
      for (int o = 0; o < layer.outputs; ++o) y[o] = std::tanh(y[o]);
    }
    x = y;
  }
}

}  // namespace serl
