#include "serl/evaluation/statistics.h"

#include <algorithm>
#include <cmath>

namespace serl {

double Quantile(std::vector<double> x, double q) {
  if (x.empty()) return 0.0;
  std::sort(x.begin(), x.end());
  const double position = q * (x.size() - 1);
  const std::size_t lo = static_cast<std::size_t>(std::floor(position));
  const std::size_t hi = std::min(lo + 1, x.size() - 1);
  return x[lo] + (position - lo) * (x[hi] - x[lo]);
}

Ccdf EmpiricalCcdf(std::vector<double> sample) {
  std::sort(sample.begin(), sample.end());
  Ccdf ccdf;
  const double n = static_cast<double>(sample.size());
  for (std::size_t k = 0; k < sample.size(); ++k) ccdf.exceedance.push_back((n - k - 1) / n);
  ccdf.value = std::move(sample);
  return ccdf;
}

}  // namespace serl
