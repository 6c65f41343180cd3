#pragma once

#include <Eigen/Core>
#include <cmath>
#include <string>

#include "serl/agents/binary_format.h"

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

  double count() const { return count_; }
  const Eigen::VectorXd& mean() const { return mean_; }
  const Eigen::VectorXd& var() const { return var_; }

  // Its part of a checkpoint section (checkpoint.h): count, mean, variance.
  void SaveTo(ByteWriter* w) const {
    w->Put<double>(count_);
    w->PutMatrix(mean_);
    w->PutMatrix(var_);
  }
  // This normalizer with the statistics `r` holds, checked first (count > 0, finite, of this
  // one's size, variance ≥ 0).
  ObservationNormalizer ReadFrom(ByteReader* r) const {
    ObservationNormalizer read = *this;
    read.count_ = r->Get<double>("normalizer count");
    if (!(read.count_ > 0.0) || !std::isfinite(read.count_))
      r->Fail("normalizer count must be positive");
    for (auto [into, what] : {std::pair{&read.mean_, "normalizer mean"},
                              std::pair{&read.var_, "normalizer variance"}}) {
      const Eigen::MatrixXd v = r->GetMatrix<double>(what);
      if (v.rows() != mean_.size() || v.cols() != 1)
        r->Fail(std::string(what) + ": " + std::to_string(v.rows()) + "x" +
                std::to_string(v.cols()) + " in the file, " + std::to_string(mean_.size()) +
                "x1 in this configuration");
      if (!v.allFinite()) r->Fail(std::string(what) + ": non-finite values");
      *into = v;
    }
    if ((read.var_.array() < 0.0).any()) r->Fail("normalizer variance must not be negative");
    return read;
  }

 private:
  static constexpr double kEpsilon = 1e-8;
  double count_{1e-4};
  Eigen::VectorXd mean_, var_, delta_;
};

}  // namespace serl
