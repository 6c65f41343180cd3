#include "serl/agents/action_noise.h"

#include <catch2/catch.hpp>

namespace serl {
namespace {

// Mean and standard deviation of `steps` draws per dimension.
std::pair<Eigen::VectorXd, Eigen::VectorXd> Moments(const ActionNoise& noise, Rng& rng, int steps) {
  Eigen::VectorXd sum = Eigen::VectorXd::Zero(noise.dim()), sq = sum, x(noise.dim());
  for (int k = 0; k < steps; ++k) {
    noise.Sample(rng, x);
    sum += x;
    sq += x.cwiseAbs2();
  }
  const Eigen::VectorXd mean = sum / steps;
  return {mean, (sq / steps - mean.cwiseAbs2()).cwiseSqrt()};
}

TEST_CASE("Episodic noise keeps its per-episode mean rho within an episode", "[agents][noise]") {
  NoiseConfig config;
  config.kind = NoiseKind::kEpisodic;
  config.sigma = 0.3;
  config.decay = 1.0;
  EpisodicNoise noise(12, config);
  Rng rng(1);
  noise.StartEpisode(rng);
  const Eigen::VectorXd rho1 = noise.rho();
  CHECK(rho1.cwiseAbs().maxCoeff() <= 1.0);
  const int steps = 20000;
  const auto [mean, stddev] = Moments(noise, rng, steps);
  // Each dimension's mean within 5 standard errors of ρ, its spread σ.
  CHECK((mean - rho1).cwiseAbs().maxCoeff() < 5 * 0.3 / std::sqrt(steps));
  CHECK((stddev.array() - 0.3).abs().maxCoeff() < 0.01);
  noise.StartEpisode(rng);
  CHECK((noise.rho() - rho1).cwiseAbs().maxCoeff() > 0.1);  // a new mean each episode
  // Across many episodes ρ looks like a clipped standard normal: mean 0, clipped tails.
  Eigen::VectorXd rho_sum = Eigen::VectorXd::Zero(12);
  int clipped = 0;
  for (int e = 0; e < 2000; ++e) {
    noise.StartEpisode(rng);
    rho_sum += noise.rho();
    clipped += static_cast<int>((noise.rho().cwiseAbs().array() == 1.0).count());
  }
  CHECK((rho_sum / 2000).cwiseAbs().maxCoeff() < 0.1);
  CHECK(clipped / (2000.0 * 12) == Approx(0.3173).margin(0.02));  // P(|z| ≥ 1)
}

TEST_CASE("Gaussian noise has zero mean and the configured sigma", "[agents][noise]") {
  NoiseConfig config;
  config.kind = NoiseKind::kGaussian;
  config.sigma = 0.3;
  GaussianNoise noise(12, config);
  Rng rng(2);
  noise.StartEpisode(rng);
  const auto [mean, stddev] = Moments(noise, rng, 20000);
  CHECK(mean.cwiseAbs().maxCoeff() < 5 * 0.3 / std::sqrt(20000.0));
  CHECK((stddev.array() - 0.3).abs().maxCoeff() < 0.01);
}

TEST_CASE("The noise scale decays by noise_decay per episode down to its floor",
          "[agents][noise]") {
  const NoiseKind kind = GENERATE(NoiseKind::kGaussian, NoiseKind::kEpisodic);
  NoiseConfig config;
  config.kind = kind;
  config.decay = 0.99;
  config.min_scale = 0.05;
  auto noise = MakeActionNoise(12, config);
  Rng rng(3);
  noise->StartEpisode(rng);
  CHECK(noise->scale() == 1.0);
  for (int e = 1; e < 100; ++e) noise->StartEpisode(rng);
  CHECK(noise->scale() == Approx(std::pow(0.99, 99)));
  const auto [mean, stddev] = Moments(*noise, rng, 20000);
  CHECK(stddev.mean() == Approx(0.3 * std::pow(0.99, 99)).epsilon(0.03));
  for (int e = 0; e < 1000; ++e) noise->StartEpisode(rng);
  CHECK(noise->scale() == 0.05);
}

}  // namespace
}  // namespace serl
