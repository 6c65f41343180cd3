#pragma once

#include <ceres/ceres.h>

#include <Eigen/Core>
#include <array>
#include <cmath>
#include <vector>

#include "motion_windows.h"
#include "serl/kinematics/calibration.h"
#include "wheel_track_residual.h"
#include "window_residual.h"

namespace serl::calibration {

using ParameterVector = std::array<double, kNumParameters>;

// Box of each parameter; ±infinity where unbounded.
struct ParameterBounds {
  ParameterVector lower;
  ParameterVector upper;
};

// Weights of the three kinds of residual: 1/σ̂², the inverse residual variance of each, so that
// the residuals have unit variance; 0 leaves that kind out.
struct ResidualWeights {
  double body{0.0};   // (K7), a block per window in which all four wheels drive
  double wheel{0.0};  // (K9), a block per window and driven wheel
  double coast{0.0};  // (K9), coasting form: a block per window and coasting wheel
};

// The residual blocks the weights put in, in the order of the problem: per window, (K7) if all
// four wheels drive, then (K9) per wheel of its kind (a wheel that coasts in part of the window
// only has none). visit(kind, window, wheel, weight); `wheel` is unused for (K7).
enum class BlockKind { kBody, kWheel, kCoast };

template <typename Visit>
void ForEachBlock(const std::vector<MotionWindow>& windows, const ResidualWeights& weights,
                  Visit&& visit) {
  for (const MotionWindow& w : windows) {
    if (weights.body > 0.0 && w.AllDriven())
      visit(BlockKind::kBody, w, std::size_t{0}, weights.body);
    for (std::size_t i = 0; i < kNumWheels; ++i) {
      if (w.partly_coasting[i]) continue;
      const BlockKind kind = w.coasting[i] ? BlockKind::kCoast : BlockKind::kWheel;
      const double weight = w.coasting[i] ? weights.coast : weights.wheel;
      if (weight > 0.0) visit(kind, w, i, weight);
    }
  }
}

// The residuals of a block that carry information: (K7) 3; (K9) 2, 1 for a coasting wheel (its
// across component is 0).
inline int InformativeResiduals(BlockKind kind) {
  return kind == BlockKind::kBody ? 3 : kind == BlockKind::kWheel ? 2 : 1;
}

// (K9)'s scale across a wheel's rolling direction: position noise and sideways slip.
inline double LateralScale(const CalibrationOptions& options) {
  return std::hypot(options.position_scale_m, options.lateral_slip_m);
}

// The weights options.residual asks for, all 1.
ResidualWeights UnitWeights(const CalibrationOptions& options);

// The Ceres problem of eqs. (K7), (K9) over θ (held by the caller): residual blocks with a
// Huber loss, each kind's cost weighted by `weights`, plus, unless prior_centre is null, the priors
// (θ_k − centre_k)/σ_k; θ's entries outside `free` held constant, bounds on the free ones.
class FitProblem {
 public:
  // `free` in increasing order.
  FitProblem(const std::vector<MotionWindow>& windows, const CalibrationOptions& options,
             const std::vector<int>& free, const ParameterBounds& bounds,
             const ParameterVector* prior_centre, const ParameterVector& prior_sigma,
             const ResidualWeights& weights, ParameterVector* theta);

  // ½ Σ ρ(‖r‖²) at the current θ.
  double Cost();
  ceres::Solver::Summary Solve(int max_iterations);
  // The free parameters' covariance (in `free` order) from ceres::Covariance; false if the
  // Jacobian is rank deficient.
  bool Covariance(Eigen::MatrixXd* covariance);

 private:
  ceres::Problem problem_;
  std::vector<int> free_;
  double* theta_;
};

}  // namespace serl::calibration
