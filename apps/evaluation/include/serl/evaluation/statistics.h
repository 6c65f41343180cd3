#pragma once

#include <cstdint>
#include <vector>

namespace serl {

// The q-quantile of x, linearly interpolated between order statistics (numpy's default);
// 0 for no values. Every table of serl uses it.
double Quantile(std::vector<double> x, double q);

// The empirical complementary CDF of a sample: its values in ascending order and, at each,
// the share of the sample strictly above it, P(X > value) = (n − k − 1)/n for the k-th.
struct Ccdf {
  std::vector<double> value;
  std::vector<double> exceedance;
};
Ccdf EmpiricalCcdf(std::vector<double> sample);

// A two-sided 95% interval.
struct Interval {
  double low{0.0}, high{0.0};
};

// Wilson's score interval for a success rate of `successes` in `n` trials (n > 0): unlike the
// normal approximation it stays inside [0, 1] and is honest at 0% and 100%.
Interval WilsonInterval(int successes, int n);

// McNemar's exact test of paired successes: b pairs where only the first succeeded, c where
// only the second did; the two-sided p-value 2 · P(X ≤ min(b, c)), X ~ Binomial(b + c, 1/2),
// capped at 1 (1 when b + c = 0).
double McNemarExactP(int b, int c);

// A percentile bootstrap 95% interval of the median of `x` (nonempty): `resamples` resamples
// drawn with a generator seeded by `seed`, so the interval is the same every run.
Interval BootstrapMedianInterval(const std::vector<double>& x, int resamples, std::uint64_t seed);

}  // namespace serl
