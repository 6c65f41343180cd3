#pragma once

#include <vector>

#include "serl/agents/mlp.h"

namespace serl {

// A trained actor as the controller evaluates it. The float weights stay float; every sum is
// in double, in one fixed order: each output starts at its bias and adds w(o, i)·x(i) for
// i = 0, 1, ..., every product and sum rounded on its own (serl is compiled with
// -ffp-contract=off). The exported C++ header runs the same loop with the same contraction
// off (apps/io/policy_export.cc), so what a robot computes from the header is these bits.
// ReLU hidden layers, a linear or tanh output; Act neither throws nor allocates.
class DeployedActor {
 public:
  // Throws std::invalid_argument for a layer-normalized network (no policy file holds one).
  explicit DeployedActor(const Mlp<float>& network);

  int inputs() const { return layers_.front().inputs; }
  int outputs() const { return layers_.back().outputs; }
  // action (outputs() values) for observation (inputs() values).
  void Act(const double* observation, double* action) const;

 private:
  struct Layer {
    int inputs, outputs;
    std::vector<float> weights;  // column-major as the Mlp's: w(o, i) = weights[i * outputs + o]
    std::vector<float> bias;
  };
  std::vector<Layer> layers_;
  bool tanh_output_;
  mutable std::vector<double> even_, odd_;  // hidden activations, layer by layer alternating
};

}  // namespace serl
