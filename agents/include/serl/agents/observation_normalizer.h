#pragma once

#include <Eigen/Core>
#include <cmath>

namespace serl {

// Running mean and variance of observations (Chan et al.'s parallel update, one sample at a
// time, as Stable-Baselines3's RunningMeanStd with its 1e-4 prior count), and the normalized
// observation (x − mean) / √(var + 1e-8). Update and Normalize do not allocate.
class ObservationNormalizer {
 public:
  explicit ObservationNormalizer(int dim)
      : mean_(Eigen::VectorXd::Zero(dim)),
        var_(Eigen::VectorXd::Ones(dim)),
        delta_(Eigen::VectorXd::Zero(dim)) {}

  void Update(const Eigen::VectorXd& x) {
    const double total = count_ + 1.0;
    delta_ = x - mean_;
    mean_ += delta_ / total;
    var_ = (var_ * count_ + delta_.cwiseAbs2() * (count_ / total)) / total;
    count_ = total;
  }

  template <typename Out>
  void Normalize(const Eigen::VectorXd& x, Out&& out) const {
    for (Eigen::Index j = 0; j < x.size(); ++j)
      out[j] = static_cast<typename std::decay_t<Out>::Scalar>((x[j] - mean_[j]) / StdDev(j));
  }

  double StdDev(Eigen::Index j) const { return std::sqrt(var_[j] + kEpsilon); }
  int dim() const { return static_cast<int>(mean_.size()); }

  // State, for checkpoints.
  double& count() { return count_; }
  Eigen::VectorXd& mean() { return mean_; }
  Eigen::VectorXd& var() { return var_; }
  double count() const { return count_; }
  const Eigen::VectorXd& mean() const { return mean_; }
  const Eigen::VectorXd& var() const { return var_; }

 private:
  static constexpr double kEpsilon = 1e-8;
  double count_{1e-4};
  Eigen::VectorXd mean_, var_, delta_;
};

}  // namespace serl
