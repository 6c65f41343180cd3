#pragma once

// Template bodies of Mlp::Forward/Backward (they take any Eigen expression).

namespace serl {

template <typename S>
template <typename Derived>
typename Mlp<S>::Columns Mlp<S>::Forward(const Eigen::MatrixBase<Derived>& x) {
  SetInput(x);
  ForwardSamples(LaneSamples(kAllSamples));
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
  const LaneRange all = LaneSamples(kAllSamples);
  SetOutputGradient(grad_y, all);
  BackpropagateSamples(all, want == Want::kParameters ? 1 : 0);
  if (want != Want::kInput) AccumulateParameterGradients(kAllSamples);
  return InputGradient();
}

template <typename S>
template <typename Derived>
void Mlp<S>::SetOutputGradient(const Eigen::MatrixBase<Derived>& grad_y, LaneRange samples) {
  // δ_L = dL/dy ⊙ f'(z_L): tanh' = 1 − y², linear' = 1.
  auto delta_out = deltas_[layers()].middleCols(samples.begin, samples.size());
  const auto g = grad_y.middleCols(samples.begin, samples.size());
  if (output_ == OutputActivation::kTanh) {
    const auto y = activations_.back().middleCols(samples.begin, samples.size());
    delta_out = g.array() * (S(1) - y.array().square());
  } else {
    delta_out = g;
  }
}

}  // namespace serl
