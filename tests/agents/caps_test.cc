#include "serl/agents/caps.h"

#include <catch2/catch.hpp>

namespace serl {
namespace {

using Matrix = Eigen::MatrixXd;

TEST_CASE("CAPS input: the successors, and the perturbations only once drawn", "[agents][caps]") {
  const Matrix s = Matrix::Random(3, 4), next = Matrix::Random(3, 4);
  auto successor = [&](Eigen::Index i) { return next.col(i); };
  CapsTerms<double> caps;
  const Matrix plain = caps.Input(s, successor);
  REQUIRE(plain.cols() == 12);
  CHECK(plain.leftCols(4) == s);
  CHECK(plain.middleCols(4, 4) == next);
  CHECK(plain.rightCols(4) == s);  // no draw: ε = 0

  CapsConfig config;
  config.spatial_weight = 1.0;
  config.spatial_sigma = 0.5;
  Rng rng(7);
  caps.DrawNoise(config, 3, 4, rng);
  const Matrix noisy = caps.Input(s, successor);
  const Matrix eps = noisy.rightCols(4) - s;
  CHECK(eps.cwiseAbs().minCoeff() > 0.0);
  CHECK(eps.cwiseAbs().maxCoeff() < 5 * config.spatial_sigma);
  // A batch of another size has no draw of its own: its ε is zero again.
  CHECK(caps.Input(s.leftCols(2), successor).rightCols(2) == s.leftCols(2));
}

TEST_CASE("CAPS loss is the weighted mean squared gaps and its gradient is exact",
          "[agents][caps]") {
  CapsConfig config;
  config.temporal_weight = GENERATE(0.0, 0.7);
  config.spatial_weight = GENERATE(0.0, 2.0);
  const int b = 5;
  const Matrix outputs = Matrix::Random(2, 3 * b), rest = Matrix::Random(2, b);
  CapsTerms<double> caps;
  const double loss = caps.Loss(config, outputs, rest);
  const Matrix a = outputs.leftCols(b), a_next = outputs.middleCols(b, b),
               a_near = outputs.rightCols(b);
  const double by_hand = (config.temporal_weight * (a - a_next).colwise().squaredNorm().sum() +
                          config.spatial_weight * (a - a_near).colwise().squaredNorm().sum()) /
                         b;
  CHECK(loss == Approx(by_hand).margin(1e-14));
  // The loss is quadratic: central differences are exact up to rounding.
  const Matrix& grad = caps.output_gradient();
  REQUIRE(grad.cols() == 3 * b);
  const double h = 1e-4;
  for (Eigen::Index k = 0; k < outputs.size(); ++k) {
    Matrix up = outputs, down = outputs;
    up.data()[k] += h;
    down.data()[k] -= h;
    CapsTerms<double> probe;
    const double numeric =
        (probe.Loss(config, up, rest) - probe.Loss(config, down, rest)) / (2 * h);
    const double rest_part = k < rest.size() ? rest.data()[k] : 0.0;
    CHECK(grad.data()[k] == Approx(numeric + rest_part).margin(1e-9));
  }
}

TEST_CASE("CAPS settings are range-checked under their config keys", "[agents][caps]") {
  std::string error;
  CapsConfig config;
  CHECK(config.Validate(&error));
  CHECK_FALSE(config.enabled());
  config.temporal_weight = -0.1;
  CHECK_FALSE(config.Validate(&error));
  CHECK_THAT(error, Catch::StartsWith("caps_temporal_weight"));
  config.temporal_weight = 1.0;
  CHECK(config.enabled());
  config.spatial_sigma = 0.0;
  CHECK_FALSE(config.Validate(&error));
  CHECK_THAT(error, Catch::StartsWith("caps_spatial_sigma"));
}

}  // namespace
}  // namespace serl
