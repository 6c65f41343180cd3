#pragma once

#include <Eigen/Core>
#include <string>
#include <string_view>
#include <vector>

#include "serl/agents/random.h"

namespace serl {

enum class OutputActivation { kLinear, kTanh };

// A fully connected network: ReLU hidden layers, linear or tanh output. A batch is a matrix
// with one sample per column (column-major, so each sample is contiguous).
//
// All parameters live in one contiguous vector (layer by layer: W_l column-major, then b_l), so
// Adam and Polyak averaging are single vector operations. Forward/Backward keep workspaces for
// the largest batch seen and do not allocate once it has been seen.
template <typename S>
class Mlp {
 public:
  using Matrix = Eigen::Matrix<S, Eigen::Dynamic, Eigen::Dynamic>;
  using Vector = Eigen::Matrix<S, Eigen::Dynamic, 1>;
  using MatrixMap = Eigen::Map<Matrix, Eigen::Aligned16>;
  using ConstMatrixMap = Eigen::Map<const Matrix, Eigen::Aligned16>;
  // The first B columns of a workspace: a batch.
  using Columns = Eigen::Block<Matrix, Eigen::Dynamic, Eigen::Dynamic, true>;

  // sizes = {inputs, hidden..., outputs}, at least two entries.
  Mlp(std::vector<int> sizes, OutputActivation output);

  // PyTorch's nn.Linear default: W and b uniform in ±1/√fan_in.
  void InitPyTorchDefault(Rng& rng);

  int inputs() const { return sizes_.front(); }
  int outputs() const { return sizes_.back(); }
  const std::vector<int>& sizes() const { return sizes_; }
  OutputActivation output_activation() const { return output_; }
  Eigen::Index parameter_count() const { return params_.size(); }

  Vector& parameters() { return params_; }
  const Vector& parameters() const { return params_; }
  // Gradient of the loss handed to the last Backward, same layout as parameters().
  const Vector& gradients() const { return grads_; }

  // y = f(x) for a batch x (inputs × B); the result stays valid until the next Forward.
  template <typename Derived>
  Columns Forward(const Eigen::MatrixBase<Derived>& x);

  // What Backward computes: parameter gradients, the input gradient, or both.
  enum class Want { kParameters, kInput, kBoth };

  // Given dL/dy (outputs × B) for the last Forward's batch, sets gradients() = dL/dθ (unless
  // want == kInput) and returns dL/dx (inputs × B; left stale when want == kParameters).
  template <typename Derived>
  Columns Backward(const Eigen::MatrixBase<Derived>& grad_y, Want want = Want::kBoth);

  MatrixMap Weight(int layer);
  ConstMatrixMap Weight(int layer) const;
  Eigen::Map<Vector> Bias(int layer);

 private:
  void Reserve(Eigen::Index batch);
  int layers() const { return static_cast<int>(sizes_.size()) - 1; }

  std::vector<int> sizes_;
  OutputActivation output_;
  std::vector<Eigen::Index> weight_offset_;  // per layer, into params_
  std::vector<Eigen::Index> bias_offset_;
  Vector params_;
  Vector grads_;
  // activations_[0] is the input copy, activations_[l] the output of layer l (post-activation).
  std::vector<Matrix> activations_;
  std::vector<Matrix> deltas_;  // dL/d(pre-activation) of each layer, then dL/dx in deltas_[0]
  Eigen::Index batch_{0};
};

// {inputs, hidden..., outputs}: the sizes of an Mlp.
std::vector<int> LayerSizes(int inputs, const std::vector<int>& hidden, int outputs);
// False with *error naming `key` unless every hidden size is in [1, 65536].
bool CheckHiddenSizes(std::string* error, std::string_view key, const std::vector<int>& hidden);

extern template class Mlp<float>;
extern template class Mlp<double>;

}  // namespace serl

#include "serl/agents/mlp_inl.h"
