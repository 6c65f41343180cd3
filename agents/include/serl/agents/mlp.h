#pragma once

#include <Eigen/Core>
#include <string>
#include <string_view>
#include <vector>

#include "serl/agents/lane_pool.h"
#include "serl/agents/random.h"

namespace serl {

enum class OutputActivation { kLinear, kTanh };
// What a hidden layer does between its affine map and its ReLU: nothing, or layer
// normalization (Ba et al. 2016) with a learned gain and shift per unit.
enum class HiddenNorm { kNone, kLayerNorm };

// A fully connected network: ReLU hidden layers (optionally layer-normalized), linear or tanh
// output. A batch is a matrix
// with one sample per column (column-major, so each sample is contiguous).
//
// All parameters live in one contiguous vector (layer by layer: W_l column-major, then b_l, then
// with layer normalization the gain g_l and shift s_l of each hidden layer), so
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
  Mlp(std::vector<int> sizes, OutputActivation output, HiddenNorm norm = HiddenNorm::kNone);

  // PyTorch's nn.Linear default: W and b uniform in ±1/√fan_in; layer norms start at g = 1,
  // s = 0 (nn.LayerNorm's).
  void InitPyTorchDefault(Rng& rng);

  int inputs() const { return sizes_.front(); }
  int outputs() const { return sizes_.back(); }
  const std::vector<int>& sizes() const { return sizes_; }
  OutputActivation output_activation() const { return output_; }
  HiddenNorm hidden_norm() const { return norm_; }
  // Whether layer `layer`'s output is normalized (every hidden layer, with layer normalization).
  bool Normalizes(int layer) const {
    return norm_ == HiddenNorm::kLayerNorm && layer + 1 < layers();
  }
  Eigen::Index parameter_count() const { return params_.size(); }

  Vector& parameters() { return params_; }
  const Vector& parameters() const { return params_; }
  // dL/dθ summed over the Backward calls since the gradients were last cleared (as PyTorch's
  // .grad), same layout as parameters(). Zero at construction; Adam::StepAndClear clears it as
  // it reads it, so that no pass over the buffer is spent zeroing it before each product.
  const Vector& gradients() const { return grads_; }
  Vector& mutable_gradients() { return grads_; }
  void ZeroGradients() { grads_.setZero(); }

  // y = f(x) for a batch x (inputs × B); the result stays valid until the next Forward.
  template <typename Derived>
  Columns Forward(const Eigen::MatrixBase<Derived>& x);

  // What Backward computes: parameter gradients, the input gradient, or both.
  enum class Want { kParameters, kInput, kBoth };

  // Given dL/dy (outputs × B) for the last Forward's batch, adds dL/dθ to gradients() (unless
  // want == kInput) and returns dL/dx (inputs × B; left stale when want == kParameters).
  template <typename Derived>
  Columns Backward(const Eigen::MatrixBase<Derived>& grad_y, Want want = Want::kBoth);

  // Forward and Backward in pieces that the two lanes of a LanePool run at once, each on its
  // own samples (columns of the batch): a lane then runs a whole pass without waiting for the
  // other between layers. Each piece computes exactly the bits of the whole call: the matrix
  // kernel sums every element in the same order when a product's columns are split at a
  // multiple of its column block (nr), as long as no part is a single column or small enough
  // for Eigen's coefficient-wise path (LaneSamples keeps such batches whole, on lane 0).
  // In order: SetInput (it alone may allocate), then ForwardSamples(range) for each lane's
  // range; SetOutputGradient(dL/dy, range), then BackpropagateSamples(range, lowest) down to
  // layer `lowest` (0 for dL/dx); AccumulateParameterGradients(lane) once every sample's deltas
  // are complete.
  template <typename Derived>
  void SetInput(const Eigen::MatrixBase<Derived>& x);
  // SetInput in two steps, for lanes that each write their own samples' inputs: SetBatch(B)
  // (it alone may allocate), then each sample's column of Input().
  void SetBatch(Eigen::Index batch) { PrepareBatch(batch); }
  Columns Input() { return activations_[0].leftCols(batch_); }
  // Lane `lane`'s samples of the current batch; kAllSamples: the whole batch.
  LaneRange LaneSamples(int lane) const;
  void ForwardSamples(LaneRange samples);
  // dL/dy is for the whole batch (outputs × B); the piece reads the columns of `samples`.
  template <typename Derived>
  void SetOutputGradient(const Eigen::MatrixBase<Derived>& grad_y, LaneRange samples);
  void BackpropagateSamples(LaneRange samples, int lowest);
  void AccumulateParameterGradients(int lane);
  // The backward pass to dL/dθ (not dL/dx) on two lanes with every product whole: after
  // SetOutputGradient for the whole batch, BackpropagateUpper() on the caller (δ down to
  // layer 2's inputs), then BackpropagateLowerLane(lane) on both lanes at once: lane 0 the δ of
  // layer 1's inputs and dL/dθ_0, lane 1 dL/dθ_l of every layer above, which needs no more δ.
  // For two hidden layers the lanes' products are of a size; the bits are Backward's.
  void BackpropagateUpper();
  void BackpropagateLowerLane(int lane);
  // The `lane` of the pieces above that means "all of it" (what Forward and Backward use).
  static constexpr int kAllSamples = -1;
  // Multiply-adds of one sample through the affine maps of a forward pass.
  double MultiplyAddsPerSample() const;
  Eigen::Index batch() const { return batch_; }  // of the last SetInput (or Forward)
  Columns Output() { return activations_.back().leftCols(batch_); }
  Columns InputGradient() { return deltas_[0].leftCols(batch_); }
  int layers() const { return static_cast<int>(sizes_.size()) - 1; }

  MatrixMap Weight(int layer);
  ConstMatrixMap Weight(int layer) const;
  Eigen::Map<Vector> Bias(int layer);
  Eigen::Map<const Vector> Bias(int layer) const;
  Eigen::Map<Vector> NormGain(int layer);  // layers with Normalizes(layer) only
  Eigen::Map<Vector> NormShift(int layer);
  static constexpr double kNormEpsilon = 1e-5;  // nn.LayerNorm's

 private:
  // The pieces of ForwardSamples and BackpropagateSamples, layer by layer.
  void ForwardLayer(int layer, LaneRange samples);
  // δ of layer `layer`'s inputs (W_lᵀ δ_{l+1}, masked by ReLU' below the input layer).
  void BackpropagateLayer(int layer, LaneRange samples);
  // z ← (z − mean z) / √(var z + ε) per sample, then ReLU(g ⊙ ẑ + s).
  void NormalizeLayer(int layer, LaneRange samples);
  // From δ of ReLU(g ⊙ ẑ + s)'s argument to δ of z (the layer-norm backward pass).
  void BackpropagateNorm(int layer, LaneRange samples);
  // BackpropagateLayer, then BackpropagateNorm of the layer below where it is normalized.
  void BackpropagateStep(int layer, LaneRange samples);
  // dL/dW_l's columns `columns` (all samples), and with `with_bias` dL/db_l (and dL/dg_l,
  // dL/ds_l), added to the gradients.
  void AccumulateLayerGradients(int layer, LaneRange columns, bool with_bias);
  // Lane `lane`'s part of layer `layer`'s parameter gradients (kAllSamples: all of them).
  void AccumulateLayerLane(int layer, int lane);

  void PrepareBatch(Eigen::Index batch);

  std::vector<int> sizes_;
  OutputActivation output_;
  HiddenNorm norm_;
  std::vector<Eigen::Index> weight_offset_;  // per layer, into params_
  std::vector<Eigen::Index> bias_offset_;
  std::vector<Eigen::Index> gain_offset_, shift_offset_;  // per normalized layer
  Vector params_;
  Vector grads_;
  // activations_[0] is the input copy, activations_[l] the output of layer l (post-activation).
  std::vector<Matrix> activations_;
  std::vector<Matrix> deltas_;  // dL/d(pre-activation) of each layer, then dL/dx in deltas_[0]
  // Normalized layers, indexed as activations_: ẑ, δ of g ⊙ ẑ + s, and 1/σ per sample.
  std::vector<Matrix> normalized_, norm_deltas_;
  std::vector<Vector> inverse_std_;
  Eigen::Index batch_{0};
};

// {inputs, hidden..., outputs}: the sizes of an Mlp.
std::vector<int> LayerSizes(int inputs, const std::vector<int>& hidden, int outputs);
// False with *error naming `key` unless every hidden size is in [1, 65536].
bool CheckHiddenSizes(std::string* error, std::string_view key, const std::vector<int>& hidden);

extern template class Mlp<float>;
extern template class Mlp<double>;

// A network's layer sizes as text, "14-512-256-12", for messages.
inline std::string ShapeText(const std::vector<int>& sizes) {
  std::string text;
  for (std::size_t k = 0; k < sizes.size(); ++k) {
    if (k > 0) text += '-';
    text += std::to_string(sizes[k]);
  }
  return text;
}

}  // namespace serl

#include "serl/agents/mlp_inl.h"
