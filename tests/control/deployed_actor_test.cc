// The actor as the controller evaluates it: the float network's function, every sum in double
// in one order, no allocation.
#include "serl/control/deployed_actor.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "support/allocation_counter.h"

namespace serl {
namespace {

// The network's function written out: each output from its bias, adding w(o, i)·x(i) in order.
std::vector<double> Reference(const Mlp<float>& network, std::vector<double> x) {
  for (int l = 0; l < network.layers(); ++l) {
    const auto W = network.Weight(l);
    const auto b = network.Bias(l);
    std::vector<double> y(static_cast<std::size_t>(W.rows()));
    for (Eigen::Index o = 0; o < W.rows(); ++o) {
      double sum = b(o);
      for (Eigen::Index i = 0; i < W.cols(); ++i)
        sum += static_cast<double>(W(o, i)) * x[static_cast<std::size_t>(i)];
      const bool last = l + 1 == network.layers();
      y[static_cast<std::size_t>(o)] =
          !last ? std::max(sum, 0.0)
                : (network.output_activation() == OutputActivation::kTanh ? std::tanh(sum) : sum);
    }
    x = y;
  }
  return x;
}

}  // namespace

TEST_CASE("DeployedActor is the network's function to the bit, for sizes that pad its blocks") {
  for (const OutputActivation output : {OutputActivation::kTanh, OutputActivation::kLinear}) {
    Mlp<float> network({5, 13, 7, 3}, output);  // 5 x 13 and 13 x 7 pad to 16-value blocks
    Rng rng(7);
    network.InitPyTorchDefault(rng);
    const DeployedActor actor(network);
    REQUIRE(actor.inputs() == 5);
    REQUIRE(actor.outputs() == 3);
    const std::vector<double> x = {0.3, -1.2, 4.0, 0.0, -0.05};
    double action[3];
    actor.Act(x.data(), action);
    const std::vector<double> expected = Reference(network, x);
    for (int j = 0; j < 3; ++j) CHECK(action[j] == expected[static_cast<std::size_t>(j)]);
    // Close to the float network (its sums rounded to float on the way).
    Eigen::VectorXf xf(5);
    for (int i = 0; i < 5; ++i) xf(i) = static_cast<float>(x[static_cast<std::size_t>(i)]);
    const Eigen::VectorXf yf = network.Forward(xf);
    for (int j = 0; j < 3; ++j) CHECK(action[j] == Approx(yf(j)).margin(1e-5));
    // Again without allocating, to the same bits.
    double again[3];
    {
      const testing::AllocationCounter counter;
      actor.Act(x.data(), again);
      CHECK(counter.count() == 0);
    }
    for (int j = 0; j < 3; ++j) CHECK(again[j] == action[j]);
  }
  CHECK_THROWS_AS(
      DeployedActor(Mlp<float>({4, 8, 2}, OutputActivation::kTanh, HiddenNorm::kLayerNorm)),
      std::invalid_argument);
}

}  // namespace serl
