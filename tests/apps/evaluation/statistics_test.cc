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

TEST_CASE("Wilson's interval holds the rate, stays in [0, 1] and matches known values",
          "[evaluation]") {
  const Interval none = WilsonInterval(0, 10);
  CHECK(none.low == 0.0);
  CHECK(none.high == Approx(0.2775).margin(1e-4));  // the textbook value
  const Interval all = WilsonInterval(200, 200);
  CHECK(all.high == 1.0);
  CHECK(all.low == Approx(0.9812).margin(1e-4));
  for (int k = 0; k <= 50; k += 5) {
    const Interval i = WilsonInterval(k, 50);
    CHECK(i.low <= k / 50.0);
    CHECK(i.high >= k / 50.0);
    CHECK(i.low >= 0.0);
    CHECK(i.high <= 1.0);
  }
  CHECK(WilsonInterval(100, 200).high - WilsonInterval(100, 200).low <
        WilsonInterval(10, 20).high - WilsonInterval(10, 20).low);  // narrower with more goals
}

TEST_CASE("McNemar's exact p is the binomial tail of the discordant pairs", "[evaluation]") {
  CHECK(McNemarExactP(0, 0) == 1.0);
  CHECK(McNemarExactP(3, 3) == 1.0);
  CHECK(McNemarExactP(0, 10) == Approx(2.0 / 1024.0));
  CHECK(McNemarExactP(10, 0) == McNemarExactP(0, 10));
  CHECK(McNemarExactP(1, 9) == Approx(2.0 * 11.0 / 1024.0));
  CHECK(McNemarExactP(500, 600) > 0.0);  // no overflow at large counts
  CHECK(McNemarExactP(500, 600) < 0.01);
}

TEST_CASE("the bootstrap interval of a median is reproducible and holds the median",
          "[evaluation]") {
  std::vector<double> x;
  for (int k = 0; k < 101; ++k) x.push_back(0.01 * k - 0.2);
  const Interval a = BootstrapMedianInterval(x, 2000, 7);
  const Interval b = BootstrapMedianInterval(x, 2000, 7);
  CHECK(a.low == b.low);
  CHECK(a.high == b.high);
  CHECK(a.low < Quantile(x, 0.5));
  CHECK(a.high > Quantile(x, 0.5));
  CHECK(a.high - a.low < 0.4);
  const Interval constant = BootstrapMedianInterval(std::vector<double>(20, 0.05), 500, 1);
  CHECK(constant.low == 0.05);
  CHECK(constant.high == 0.05);
}

}  // namespace serl
