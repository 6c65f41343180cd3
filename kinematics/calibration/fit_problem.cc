#include "fit_problem.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace serl::calibration {

FitProblem::FitProblem(const std::vector<MotionWindow>& windows, const CalibrationOptions& options,
                       const std::vector<int>& free, const ParameterBounds& bounds,
                       const ParameterVector* prior_centre, const ParameterVector& prior_sigma,
                       const ResidualWeights& weights, ParameterVector* theta)
    : free_(free), theta_(theta->data()) {
  auto loss = [&options](double weight) {
    return new ceres::ScaledLoss(new ceres::HuberLoss(options.huber_threshold), weight,
                                 ceres::TAKE_OWNERSHIP);
  };
  const double lateral_scale_m = LateralScale(options);
  ForEachBlock(
      windows, weights,
      [&](BlockKind kind, const MotionWindow& w, std::size_t wheel, double weight) {
        if (kind == BlockKind::kBody) {
          problem_.AddResidualBlock(
              new ceres::AutoDiffCostFunction<WindowResidual, 3, kNumParameters>(
                  new WindowResidual(w, options.position_scale_m, options.angle_scale_rad)),
              loss(weight), theta_);
        } else {
          problem_.AddResidualBlock(
              new ceres::AutoDiffCostFunction<WheelTrackResidual, 2, kNumParameters>(
                  new WheelTrackResidual(w, wheel, options.position_scale_m, lateral_scale_m)),
              loss(weight), theta_);
        }
      });
  if (prior_centre != nullptr) {
    problem_.AddResidualBlock(
        new ceres::AutoDiffCostFunction<ParameterPrior, kNumParameters, kNumParameters>(
            new ParameterPrior(prior_centre->data(), prior_sigma.data())),
        nullptr, theta_);
  }
  std::vector<int> constant;
  for (int k = 0; k < kNumParameters; ++k)
    if (std::find(free.begin(), free.end(), k) == free.end()) constant.push_back(k);
  if (!constant.empty())
    problem_.SetManifold(theta_, new ceres::SubsetManifold(kNumParameters, constant));
  for (int k : free) {
    if (std::isfinite(bounds.lower[k])) problem_.SetParameterLowerBound(theta_, k, bounds.lower[k]);
    if (std::isfinite(bounds.upper[k])) problem_.SetParameterUpperBound(theta_, k, bounds.upper[k]);
  }
}

ResidualWeights UnitWeights(const CalibrationOptions& options) {
  const CalibrationResidual r = options.residual;
  if (r == CalibrationResidual::kAuto)
    throw std::logic_error("UnitWeights: resolve CalibrationResidual::kAuto first");
  const bool body = r == CalibrationResidual::kBody || r == CalibrationResidual::kBoth;
  const bool wheel = r == CalibrationResidual::kWheel || r == CalibrationResidual::kBoth;
  return {body ? 1.0 : 0.0, wheel ? 1.0 : 0.0,
          wheel || r == CalibrationResidual::kCoast ? 1.0 : 0.0};
}

double FitProblem::Cost() {
  double cost = 0.0;
  problem_.Evaluate(ceres::Problem::EvaluateOptions(), &cost, nullptr, nullptr, nullptr);
  return cost;
}

ceres::Solver::Summary FitProblem::Solve(int max_iterations) {
  ceres::Solver::Options solver;
  solver.linear_solver_type = ceres::DENSE_QR;
  solver.max_num_iterations = max_iterations;
  solver.function_tolerance = 1e-12;
  solver.parameter_tolerance = 1e-12;
  solver.num_threads = 1;  // bit-identical reruns
  ceres::Solver::Summary summary;
  ceres::Solve(solver, &problem_, &summary);
  return summary;
}

bool FitProblem::Covariance(Eigen::MatrixXd* covariance) {
  ceres::Covariance::Options options;
  options.algorithm_type = ceres::DENSE_SVD;
  options.num_threads = 1;
  ceres::Covariance estimator(options);
  const std::vector<std::pair<const double*, const double*>> blocks{{theta_, theta_}};
  if (!estimator.Compute(blocks, &problem_)) return false;
  // In the tangent space of the SubsetManifold: the free entries in increasing index order,
  // which is `free_`'s order. (Ceres 2.1's ambient-space variant corrupts the heap with a
  // SubsetManifold here.)
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> tangent(free_.size(),
                                                                                 free_.size());
  if (!estimator.GetCovarianceBlockInTangentSpace(theta_, theta_, tangent.data())) return false;
  *covariance = tangent;
  return true;
}

}  // namespace serl::calibration
