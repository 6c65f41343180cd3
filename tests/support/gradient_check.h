#pragma once

#include <Eigen/Core>
#include <cmath>
#include <functional>

namespace serl::testing {

// ‖a − b‖ / max(‖a‖ + ‖b‖, tiny): the relative error of an analytic gradient `a` against a
// finite-difference one `b`.
inline double RelativeError(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  return (a - b).norm() / std::max(a.norm() + b.norm(), 1e-30);
}

// Central differences of `loss` with respect to every entry of `x` (restored afterwards).
inline Eigen::VectorXd NumericalGradient(Eigen::VectorXd& x, const std::function<double()>& loss,
                                         double h = 1e-6) {
  Eigen::VectorXd g(x.size());
  for (Eigen::Index k = 0; k < x.size(); ++k) {
    const double saved = x[k];
    x[k] = saved + h;
    const double up = loss();
    x[k] = saved - h;
    const double down = loss();
    x[k] = saved;
    g[k] = (up - down) / (2 * h);
  }
  return g;
}

}  // namespace serl::testing
