#include "serl/agents/adam.h"

#include <catch2/catch.hpp>

#include "serl/agents/random.h"

namespace serl {
namespace {

TEST_CASE("Adam takes the hand-computed bias-corrected steps", "[agents][adam]") {
  AdamConfig config;
  config.learning_rate = 0.1;
  Adam<double> adam(2, config);
  Eigen::VectorXd theta(2), g(2);
  theta << 1.0, -2.0;
  g << 0.5, -0.1;
  adam.Step(theta, g);
  // t = 1: m̂ = g, v̂ = g², so each parameter moves by lr · g / (|g| + ε).
  CHECK(theta[0] == Approx(1.0 - 0.1 * 0.5 / (0.5 + 1e-8)).epsilon(1e-14));
  CHECK(theta[1] == Approx(-2.0 + 0.1 * 0.1 / (0.1 + 1e-8)).epsilon(1e-14));
  const double theta0 = theta[0];
  g << 0.2, 0.3;
  adam.Step(theta, g);
  // t = 2, first coordinate by hand: m = 0.9·0.05 + 0.1·0.2, v = 0.999·0.00025 + 0.001·0.04.
  const double m = 0.9 * 0.05 + 0.1 * 0.2;
  const double v = 0.999 * 0.00025 + 0.001 * 0.04;
  const double expected = theta0 - 0.1 * (m / (1 - 0.81)) / (std::sqrt(v / (1 - 0.998001)) + 1e-8);
  CHECK(theta[0] == Approx(expected).epsilon(1e-12));
  CHECK(adam.steps() == 2);
}

TEST_CASE("Adam minimizes a quadratic", "[agents][adam]") {
  AdamConfig config;
  config.learning_rate = 0.05;
  Adam<float> adam(3, config);
  Eigen::VectorXf x = Eigen::VectorXf::Constant(3, 2.0f), target(3);
  target << -1.0f, 0.5f, 3.0f;
  for (int k = 0; k < 2000; ++k) {
    const Eigen::VectorXf grad = 2.0f * (x - target);
    adam.Step(x, grad);
  }
  CHECK((x - target).cwiseAbs().maxCoeff() < 1e-3f);
}

TEST_CASE("Polyak averaging mixes by tau exactly", "[agents][adam]") {
  Eigen::VectorXd online(3), target(3);
  online << 1.0, -2.0, 4.0;
  target << 0.0, 2.0, 4.0;
  PolyakUpdate(online, 0.1, target);
  CHECK(target[0] == 0.1 * 1.0 + 0.9 * 0.0);
  CHECK(target[1] == 0.1 * -2.0 + 0.9 * 2.0);
  CHECK(target[2] == 0.1 * 4.0 + 0.9 * 4.0);
  PolyakUpdate(online, 1.0, target);
  CHECK(target == online);
}

TEST_CASE("Adam in two lanes and StepAndClear take Step's step bit for bit, Polyak fused",
          "[agents][adam][lanes]") {
  const Eigen::Index n = GENERATE(5, 1024, 150021);  // one lane empty; one chunk; many
  Rng rng(9);
  auto random = [&](Eigen::Index size) {
    Eigen::VectorXf v(size);
    for (float& x : v) x = static_cast<float>(2 * Uniform01(rng) - 1);
    return v;
  };
  const Eigen::VectorXf theta0 = random(n);
  Adam<float> whole(n, AdamConfig{}), cleared(n, AdamConfig{}), lanes(n, AdamConfig{});
  Eigen::VectorXf a = theta0, b = theta0, c = theta0;
  for (int step = 0; step < 3; ++step) {
    const Eigen::VectorXf g = random(n);
    Eigen::VectorXf gb = g, gc = g;
    whole.Step(a, g);
    cleared.StepAndClear(b, gb);
    lanes.BeginStep();
    lanes.StepLane(c, gc, 1);
    lanes.StepLane(c, gc, 0);
    CHECK((a.array() == b.array()).all());
    CHECK((a.array() == c.array()).all());
    CHECK(gb.norm() == 0.0f);
    CHECK(gc.norm() == 0.0f);
  }
  CHECK((whole.second_moment().array() == lanes.second_moment().array()).all());
  CHECK(lanes.steps() == 3);

  // With a Polyak target: the same bits as the step, then PolyakUpdate.
  Eigen::VectorXf target_whole = random(n), target_lanes = target_whole;
  const Eigen::VectorXf g = random(n);
  Eigen::VectorXf gb = g, gc = g;
  whole.Step(a, g);
  PolyakUpdate(a, 0.1, target_whole);
  const PolyakTarget<float> polyak{&target_lanes, 0.1};
  lanes.BeginStep();
  lanes.StepLane(c, gc, 0, &polyak);
  lanes.StepLane(c, gc, 1, &polyak);
  CHECK((a.array() == c.array()).all());
  CHECK((target_whole.array() == target_lanes.array()).all());
}

}  // namespace
}  // namespace serl
