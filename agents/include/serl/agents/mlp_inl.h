#pragma once

// Template bodies of Mlp::Forward/Backward (they take any Eigen expression).

namespace serl {

template <typename S>
template <typename Derived>
typename Mlp<S>::Columns Mlp<S>::Forward(const Eigen::MatrixBase<Derived>& x) {
  SetInput(x);
  for (int l = 0; l < layers(); ++l) {
    ForwardLayerRows(l, kAllRows);
    if (Normalizes(l)) NormalizeLayer(l);
  }
  return Output();
}

template <typename S>
template <typename Derived>
void Mlp<S>::SetInput(const Eigen::MatrixBase<Derived>& x) {
  PrepareBatch(x.cols());
  activations_[0].leftCols(batch_) = x;
}

template <typename S>
template <typename Derived>
typename Mlp<S>::Columns Mlp<S>::Backward(const Eigen::MatrixBase<Derived>& grad_y, Want want) {
  SetOutputGradient(grad_y);
  const int lowest = want == Want::kParameters ? 1 : 0;
  for (int l = layers() - 1; l >= lowest; --l) {
    BackpropagateLayerRows(l, kAllRows);
    if (l > 0 && Normalizes(l - 1)) BackpropagateNorm(l - 1);
  }
  if (want != Want::kInput) AccumulateParameterGradients(kAllRows);
  return InputGradient();
}

template <typename S>
template <typename Derived>
void Mlp<S>::SetOutputGradient(const Eigen::MatrixBase<Derived>& grad_y) {
  // δ_L = dL/dy ⊙ f'(z_L): tanh' = 1 − y², linear' = 1.
  auto delta_out = deltas_[layers()].leftCols(batch_);
  if (output_ == OutputActivation::kTanh) {
    delta_out = grad_y.array() * (S(1) - Output().array().square());
  } else {
    delta_out = grad_y;
  }
}

}  // namespace serl
