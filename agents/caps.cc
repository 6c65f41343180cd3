#include "serl/agents/caps.h"

#include "serl/base/validate.h"

namespace serl {

bool CapsConfig::Validate(std::string* error) const {
  return CheckInRange(error, "caps_temporal_weight", temporal_weight, 0.0, 1e6) &&
         CheckInRange(error, "caps_spatial_weight", spatial_weight, 0.0, 1e6) &&
         CheckPositive(error, "caps_spatial_sigma", spatial_sigma) &&
         CheckInRange(error, "caps_spatial_sigma", spatial_sigma, 0.0, 10.0);
}

template <typename S>
void CapsTerms<S>::DrawNoise(const CapsConfig& config, Eigen::Index obs_dim, Eigen::Index batch,
                             Rng& rng) {
  if (config.spatial_weight <= 0.0) return;
  noise_.resize(obs_dim, batch);
  FillNormal(noise_, config.spatial_sigma, rng);
}

template <typename S>
double CapsTerms<S>::Loss(const CapsConfig& config, const Eigen::Ref<const Matrix>& outputs,
                          const Eigen::Ref<const Matrix>& rest) {
  const Eigen::Index b = rest.cols();
  temporal_gap_ = outputs.leftCols(b) - outputs.middleCols(b, b);
  spatial_gap_ = outputs.leftCols(b) - outputs.rightCols(b);
  const double per_sample = 1.0 / static_cast<double>(b);
  const double loss = per_sample * (config.temporal_weight * temporal_gap_.squaredNorm() +
                                    config.spatial_weight * spatial_gap_.squaredNorm());
  // d/dπ of λ‖g‖²/B is ±2λg/B, + on π(s), − on its neighbour.
  const S wt = static_cast<S>(2.0 * config.temporal_weight * per_sample);
  const S ws = static_cast<S>(2.0 * config.spatial_weight * per_sample);
  output_grad_.resize(outputs.rows(), 3 * b);
  output_grad_.leftCols(b) = rest + wt * temporal_gap_ + ws * spatial_gap_;
  output_grad_.middleCols(b, b) = -wt * temporal_gap_;
  output_grad_.rightCols(b) = -ws * spatial_gap_;
  return loss;
}

template class CapsTerms<float>;
template class CapsTerms<double>;

}  // namespace serl
