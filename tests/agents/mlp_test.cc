#include "serl/agents/mlp.h"

#include <catch2/catch.hpp>

#include "support/allocation_counter.h"
#include "support/gradient_check.h"

namespace serl {
namespace {

using testing::NumericalGradient;
using testing::RelativeError;

Eigen::MatrixXd RandomMatrix(int rows, int cols, Rng& rng) {
  Eigen::MatrixXd m(rows, cols);
  for (Eigen::Index k = 0; k < m.size(); ++k) m.data()[k] = 2.0 * Uniform01(rng) - 1.0;
  return m;
}

TEST_CASE("MLP backward agrees with central finite differences", "[agents][mlp]") {
  const OutputActivation output = GENERATE(OutputActivation::kLinear, OutputActivation::kTanh);
  const HiddenNorm norm = GENERATE(HiddenNorm::kNone, HiddenNorm::kLayerNorm);
  Rng rng(1);
  Mlp<double> net({5, 16, 9, 3}, output, norm);
  net.InitPyTorchDefault(rng);
  for (int l = 0; l < 2 && norm == HiddenNorm::kLayerNorm; ++l) {  // away from g = 1, s = 0
    for (double& g : net.NormGain(l)) g = 0.5 + Uniform01(rng);
    for (double& s : net.NormShift(l)) s = 0.4 * Uniform01(rng) - 0.2;
  }
  Eigen::MatrixXd x = RandomMatrix(5, 7, rng);
  const Eigen::MatrixXd c = RandomMatrix(3, 7, rng);  // L = Σ c ⊙ y, so dL/dy = c
  auto loss = [&] { return (net.Forward(x).array() * c.array()).sum(); };

  net.Forward(x);
  const Eigen::MatrixXd grad_x = net.Backward(c);
  const Eigen::VectorXd grad_params = net.gradients();
  CHECK(RelativeError(grad_params, NumericalGradient(net.parameters(), loss)) < 1e-5);
  Eigen::VectorXd x_flat = x.reshaped();
  auto loss_of_x = [&] {
    x = x_flat.reshaped(5, 7);
    return loss();
  };
  CHECK(RelativeError(grad_x.reshaped(), NumericalGradient(x_flat, loss_of_x)) < 1e-5);
}

TEST_CASE("A layer-normalized MLP ignores the scale and offset of a layer's affine map",
          "[agents][mlp]") {
  Rng rng(4);
  Mlp<double> net({4, 12, 8, 2}, OutputActivation::kLinear, HiddenNorm::kLayerNorm);
  net.InitPyTorchDefault(rng);
  CHECK(net.parameter_count() >
        Mlp<double>({4, 12, 8, 2}, OutputActivation::kLinear).parameter_count());
  const Eigen::MatrixXd x = RandomMatrix(4, 5, rng);
  const Eigen::MatrixXd y = net.Forward(x);
  // z → 3 z + 2 (one offset for all units): (z − μ)/σ is unchanged, up to LayerNorm's ε.
  net.Weight(0) *= 3.0;
  net.Bias(0) = 3.0 * net.Bias(0).array() + 2.0;
  CHECK((net.Forward(x) - y).cwiseAbs().maxCoeff() < 1e-4);
  // Without the normalization the output moves.
  Mlp<double> plain({4, 12, 8, 2}, OutputActivation::kLinear);
  Rng same(4);
  plain.InitPyTorchDefault(same);
  const Eigen::MatrixXd before = plain.Forward(x);
  plain.Weight(0) *= 3.0;
  CHECK((plain.Forward(x) - before).cwiseAbs().maxCoeff() > 1e-2);
}

TEST_CASE("MLP forward computes ReLU layers and the output activation", "[agents][mlp]") {
  Mlp<double> net({2, 2, 1}, OutputActivation::kTanh);
  net.Weight(0) << 1.0, -1.0, 0.5, 2.0;
  net.Bias(0) << 0.0, -1.0;
  net.Weight(1) << 1.5, -0.5;
  net.Bias(1) << 0.25;
  Eigen::MatrixXd x(2, 2);
  x << 1.0, 0.0, 2.0, 1.0;  // columns (1, 2) and (0, 1)
  const Eigen::MatrixXd y = net.Forward(x);
  // (1, 2): hidden relu(1 − 2, 0.5 + 4 − 1) = (0, 3.5) → tanh(−1.75 + 0.25).
  CHECK(y(0, 0) == Approx(std::tanh(-1.5)));
  // (0, 1): hidden relu(−1, 2 − 1) = (0, 1) → tanh(−0.5 + 0.25).
  CHECK(y(0, 1) == Approx(std::tanh(-0.25)));
}

TEST_CASE("MLP samples of a batch are independent of each other", "[agents][mlp]") {
  Rng rng(2);
  Mlp<float> net({4, 32, 2}, OutputActivation::kLinear);
  net.InitPyTorchDefault(rng);
  Eigen::MatrixXf x = RandomMatrix(4, 6, rng).cast<float>();
  const Eigen::MatrixXf batch = net.Forward(x);
  for (int k = 0; k < 6; ++k) {
    const Eigen::MatrixXf one = net.Forward(x.col(k));
    CHECK((one - batch.col(k)).cwiseAbs().maxCoeff() < 1e-6f);
  }
}

TEST_CASE("MLP initialization follows PyTorch's uniform bound 1/sqrt(fan_in)", "[agents][mlp]") {
  Rng rng(3);
  Mlp<double> net({100, 400, 1}, OutputActivation::kLinear);
  net.InitPyTorchDefault(rng);
  const Eigen::MatrixXd W0 = net.Weight(0);
  CHECK(W0.cwiseAbs().maxCoeff() <= 0.1);
  CHECK(W0.cwiseAbs().maxCoeff() > 0.099);
  // Uniform on ±b has variance b²/3.
  CHECK(W0.squaredNorm() / W0.size() == Approx(0.01 / 3).epsilon(0.02));
  CHECK(net.Weight(1).cwiseAbs().maxCoeff() <= 0.05);
}

TEST_CASE("MLP forward and backward do not allocate once the batch size was seen",
          "[agents][mlp]") {
  Rng rng(4);
  Mlp<float> net({14, 512, 256, 12}, OutputActivation::kTanh);
  net.InitPyTorchDefault(rng);
  const Eigen::MatrixXf x = RandomMatrix(14, 32, rng).cast<float>();
  const Eigen::MatrixXf g = RandomMatrix(12, 32, rng).cast<float>();
  net.Forward(x);
  net.Backward(g);
  testing::AllocationCounter counter;
  for (int k = 0; k < 3; ++k) {
    net.Forward(x);
    net.Backward(g);
    net.Forward(x.leftCols(1));  // smaller batches reuse the workspaces
  }
  CHECK(counter.count() == 0);
}

TEST_CASE("MLP backward adds to the gradients until they are cleared", "[agents][mlp]") {
  Rng rng(5);
  Mlp<double> net({4, 8, 2}, OutputActivation::kTanh);
  net.InitPyTorchDefault(rng);
  const Eigen::MatrixXd x = RandomMatrix(4, 6, rng), c = RandomMatrix(2, 6, rng);
  net.Forward(x);
  net.Backward(c);
  const Eigen::VectorXd once = net.gradients();
  REQUIRE(once.norm() > 0);
  net.Backward(c);
  CHECK((net.gradients() - 2.0 * once).norm() < 1e-12 * once.norm());
  net.ZeroGradients();
  CHECK(net.gradients().norm() == 0.0);
}

// The pieces that lanes run, at the paper's sizes, against the whole calls: same bits, for
// batches the lanes split (32, 256, 9: a part of 5 columns, 33: a part of 17) and those they
// keep whole (1; 5, which would leave a single column).
TEST_CASE("MLP in two lanes computes the whole-batch forward and backward bit for bit",
          "[agents][mlp][lanes]") {
  const OutputActivation output = GENERATE(OutputActivation::kLinear, OutputActivation::kTanh);
  const HiddenNorm norm = GENERATE(HiddenNorm::kNone, HiddenNorm::kLayerNorm);
  const int batch = GENERATE(32, 256, 9, 33, 5, 1);
  Rng rng(6);
  Mlp<float> whole({22, 512, 256, 12}, output, norm);
  whole.InitPyTorchDefault(rng);
  Mlp<float> lanes = whole;
  const Eigen::MatrixXf x = RandomMatrix(22, batch, rng).cast<float>();
  const Eigen::MatrixXf g = RandomMatrix(12, batch, rng).cast<float>();
  const Eigen::MatrixXf y = whole.Forward(x);
  const Eigen::MatrixXf grad_x = whole.Backward(g, Mlp<float>::Want::kBoth);

  lanes.SetInput(x);
  const LaneRange first = lanes.LaneSamples(0), second = lanes.LaneSamples(1);
  CHECK(first.begin == 0);
  CHECK(first.end == second.begin);
  CHECK(second.end == batch);
  CHECK((batch > 5) == (second.size() > 0));
  // Lane 1 before lane 0: the lanes are independent.
  for (const LaneRange& samples : {second, first}) lanes.ForwardSamples(samples);
  CHECK((lanes.Output().array() == y.array()).all());
  for (const LaneRange& samples : {second, first}) {
    lanes.SetOutputGradient(g, samples);
    lanes.BackpropagateSamples(samples, 0);
  }
  CHECK((lanes.InputGradient().array() == grad_x.array()).all());
  lanes.AccumulateParameterGradients(1);
  lanes.AccumulateParameterGradients(0);
  CHECK((lanes.gradients().array() == whole.gradients().array()).all());
}

// The backward pass with the first hidden layer's δ on one lane beside the weight gradients
// above it on the other, for networks of one to three hidden layers (and none).
TEST_CASE("MLP backward in lanes by layers gives Backward's parameter gradients bit for bit",
          "[agents][mlp][lanes]") {
  const HiddenNorm norm = GENERATE(HiddenNorm::kNone, HiddenNorm::kLayerNorm);
  const std::vector<int> sizes =
      GENERATE(std::vector<int>{22, 512, 256, 12}, std::vector<int>{7, 100, 3},
               std::vector<int>{9, 64, 48, 32, 5}, std::vector<int>{6, 4});
  const int batch = GENERATE(32, 1);
  Rng rng(7);
  Mlp<float> whole(sizes, OutputActivation::kTanh, norm);
  whole.InitPyTorchDefault(rng);
  Mlp<float> lanes = whole;
  const Eigen::MatrixXf x = RandomMatrix(sizes.front(), batch, rng).cast<float>();
  const Eigen::MatrixXf g = RandomMatrix(sizes.back(), batch, rng).cast<float>();
  whole.Forward(x);
  whole.Backward(g, Mlp<float>::Want::kParameters);
  lanes.Forward(x);
  lanes.SetOutputGradient(g, lanes.LaneSamples(Mlp<float>::kAllSamples));
  lanes.BackpropagateUpper();
  // Lane 1 first: it needs none of lane 0's δ.
  lanes.BackpropagateLowerLane(1);
  lanes.BackpropagateLowerLane(0);
  CHECK(lanes.gradients().norm() > 0.0f);
  CHECK((lanes.gradients().array() == whole.gradients().array()).all());
}

}  // namespace
}  // namespace serl
