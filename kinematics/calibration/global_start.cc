#include "global_start.h"

#include <algorithm>
#include <cstdio>
#include <limits>
#include <nlopt.hpp>

namespace serl::calibration {
namespace {

// The cost at x (the free parameters), remembering the best point: NLopt may stop by
// throwing, and then only this knows where it was.
class Objective {
 public:
  Objective(FitProblem* problem, const std::vector<int>& free, ParameterVector* theta)
      : problem_(problem), free_(free), theta_(theta) {}

  double operator()(const std::vector<double>& x) {
    for (std::size_t k = 0; k < x.size(); ++k) (*theta_)[free_[k]] = x[k];
    ++evaluations_;
    const double cost = problem_->Cost();
    if (cost < best_cost_) {
      best_cost_ = cost;
      best_x_ = x;
    }
    return cost;
  }

  static double Call(const std::vector<double>& x, std::vector<double>& /*gradient*/, void* self) {
    return (*static_cast<Objective*>(self))(x);
  }

  void MoveToBest() { (*this)(best_x_); }
  double best_cost() const { return best_cost_; }
  int evaluations() const { return evaluations_; }

 private:
  FitProblem* problem_;
  const std::vector<int>& free_;
  ParameterVector* theta_;
  int evaluations_{0};
  double best_cost_{std::numeric_limits<double>::infinity()};
  std::vector<double> best_x_;
};

}  // namespace

std::string SearchGlobalStart(FitProblem& problem, const std::vector<int>& free,
                              const ParameterBounds& bounds, int evaluations, std::uint64_t seed,
                              ParameterVector* theta) {
  const std::size_t n = free.size();
  std::vector<double> lower(n), upper(n), x(n);
  for (std::size_t k = 0; k < n; ++k) {
    lower[k] = bounds.lower[free[k]];
    upper[k] = bounds.upper[free[k]];
    x[k] = std::clamp((*theta)[free[k]], lower[k], upper[k]);
  }
  Objective objective(&problem, free, theta);
  const double start_cost = objective(x);

  nlopt::srand(seed);  // CRS2's random population: seeded, so reruns are identical
  nlopt::opt search(nlopt::GN_CRS2_LM, static_cast<unsigned>(n));
  search.set_lower_bounds(lower);
  search.set_upper_bounds(upper);
  search.set_maxeval(evaluations);
  search.set_xtol_rel(1e-8);
  search.set_min_objective(Objective::Call, &objective);
  std::string outcome;
  try {
    double cost = 0.0;
    outcome =
        search.optimize(x, cost) == nlopt::MAXEVAL_REACHED ? "evaluation budget used" : "converged";
  } catch (const std::exception& e) {
    outcome = std::string("stopped early (") + e.what() + ")";
  }
  objective.MoveToBest();
  char line[200];
  std::snprintf(line, sizeof line,
                "NLopt GN_CRS2_LM over %zu parameters: cost %.6g -> %.6g in %d evaluations, %s", n,
                start_cost, objective.best_cost(), objective.evaluations(), outcome.c_str());
  return line;
}

}  // namespace serl::calibration
