#pragma once

#include <string>
#include <vector>

#include "fit_problem.h"

namespace serl::calibration {

// NLopt's controlled random search (GN_CRS2_LM: bounded, derivative-free, global) over the free
// parameters of θ within `bounds`, minimizing the same robust cost the local fit minimizes.
// θ is left at the best point found. Returns a one-line summary.
std::string SearchGlobalStart(FitProblem& problem, const std::vector<int>& free,
                              const ParameterBounds& bounds, int evaluations, std::uint64_t seed,
                              ParameterVector* theta);

}  // namespace serl::calibration
