#pragma once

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

}  // namespace serl
