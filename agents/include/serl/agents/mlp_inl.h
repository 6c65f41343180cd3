#pragma once

// Template bodies of Mlp::Forward/Backward (they take any Eigen expression).

namespace serl {

template <typename S>
template <typename Derived>
typename Mlp<S>::Columns Mlp<S>::Forward(const Eigen::MatrixBase<Derived>& x) {
  const Eigen::Index batch = x.cols();
  Reserve(batch);
  batch_ = batch;
  activations_[0].leftCols(batch) = x;
  for (int l = 0; l < layers(); ++l) {
    auto z = activations_[l + 1].leftCols(batch);
    z.noalias() = Weight(l) * activations_[l].leftCols(batch);
    z.colwise() += Bias(l);
    if (l + 1 < layers()) {
      z = z.cwiseMax(S(0));
    } else if (output_ == OutputActivation::kTanh) {
      z = z.array().tanh();
    }
  }
  return activations_.back().leftCols(batch);
}

template <typename S>
template <typename Derived>
typename Mlp<S>::Columns Mlp<S>::Backward(const Eigen::MatrixBase<Derived>& grad_y, Want want) {
  const Eigen::Index batch = batch_;
  // δ_L = dL/dy ⊙ f'(z_L): tanh' = 1 − y², linear' = 1.
  auto delta_out = deltas_[layers()].leftCols(batch);
  if (output_ == OutputActivation::kTanh) {
    delta_out = grad_y.array() * (S(1) - activations_.back().leftCols(batch).array().square());
  } else {
    delta_out = grad_y;
  }
  for (int l = layers() - 1; l >= 0; --l) {
    const auto delta = deltas_[l + 1].leftCols(batch);
    const auto a_in = activations_[l].leftCols(batch);
    if (want != Want::kInput) {
      // dL/dW_l = δ_l a_{l-1}ᵀ, dL/db_l = Σ_batch δ_l.
      MatrixMap(grads_.data() + weight_offset_[l], sizes_[l + 1], sizes_[l]).noalias() =
          delta * a_in.transpose();
      Eigen::Map<Vector>(grads_.data() + bias_offset_[l], sizes_[l + 1]) = delta.rowwise().sum();
    }
    if (l == 0 && want == Want::kParameters) break;
    // δ_{l-1} = W_lᵀ δ_l ⊙ relu'(z_{l-1}) (ReLU' is 1 where the activation is positive).
    auto delta_in = deltas_[l].leftCols(batch);
    delta_in.noalias() = Weight(l).transpose() * delta;
    if (l > 0) delta_in = (a_in.array() > S(0)).select(delta_in.array(), S(0)).matrix();
  }
  return deltas_[0].leftCols(batch);
}

}  // namespace serl
