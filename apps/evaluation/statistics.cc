#include "serl/evaluation/statistics.h"

#include <algorithm>
#include <cmath>
#include <random>

#include "serl/base/uniform_random.h"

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

Interval WilsonInterval(int successes, int n) {
  constexpr double z = 1.959963984540054;  // the normal's 97.5% quantile
  const double p = static_cast<double>(successes) / n, z2n = z * z / n;
  const double center = (p + z2n / 2.0) / (1.0 + z2n);
  const double half = z * std::sqrt(p * (1.0 - p) / n + z2n / (4.0 * n)) / (1.0 + z2n);
  // At 0 and n the bound is exactly 0 or 1; rounding would leave it a hair inside.
  return {successes == 0 ? 0.0 : center - half, successes == n ? 1.0 : center + half};
}

double McNemarExactP(int b, int c) {
  const int n = b + c, k = std::min(b, c);
  if (n == 0) return 1.0;
  // Σ_{i ≤ k} C(n, i) / 2^n, each term through lgamma so that no factorial overflows.
  double tail = 0.0;
  for (int i = 0; i <= k; ++i)
    tail += std::exp(std::lgamma(n + 1.0) - std::lgamma(i + 1.0) - std::lgamma(n - i + 1.0) -
                     n * std::log(2.0));
  return std::min(1.0, 2.0 * tail);
}

Interval BootstrapMedianInterval(const std::vector<double>& x, int resamples, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<double> medians(static_cast<std::size_t>(resamples)), sample(x.size());
  for (double& median : medians) {
    for (double& v : sample)
      v = x[std::min(x.size() - 1, static_cast<std::size_t>(Uniform01(rng) * x.size()))];
    median = Quantile(sample, 0.5);
  }
  return {Quantile(medians, 0.025), Quantile(medians, 0.975)};
}

}  // namespace serl
