#include "serl/evaluation/statistics.h"

#include <catch2/catch.hpp>

namespace serl {
namespace {

TEST_CASE("Quantile interpolates between order statistics as numpy does", "[apps][statistics]") {
  const std::vector<double> x{4.0, 1.0, 3.0, 2.0};  // sorted: 1 2 3 4
  CHECK(Quantile(x, 0.0) == 1.0);
  CHECK(Quantile(x, 1.0) == 4.0);
  CHECK(Quantile(x, 0.5) == Approx(2.5));    // numpy.quantile([1,2,3,4], 0.5)
  CHECK(Quantile(x, 0.95) == Approx(3.85));  // position 2.85
  CHECK(Quantile({7.0}, 0.3) == 7.0);
  CHECK(Quantile({}, 0.5) == 0.0);
}

TEST_CASE("the empirical CCDF is sorted and falls from (n-1)/n to 0", "[apps][statistics]") {
  const Ccdf c = EmpiricalCcdf({0.3, 0.1, 0.2, 0.1});
  REQUIRE(c.value.size() == 4);
  REQUIRE(c.exceedance.size() == 4);
  CHECK(c.value == std::vector<double>{0.1, 0.1, 0.2, 0.3});
  CHECK(c.exceedance == std::vector<double>{0.75, 0.5, 0.25, 0.0});
  CHECK(EmpiricalCcdf({}).value.empty());
}

}  // namespace
}  // namespace serl
