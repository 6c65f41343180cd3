#include "serl/evaluation/environment_factory.h"

#include <catch2/catch.hpp>

#include "serl/io/config_error.h"

namespace serl {
namespace {

TEST_CASE("the plant section makes the simulated robot differ from the believed one",
          "[apps][config]") {
  // Drives every wheel straight ahead at half speed for 1 s and returns the distance.
  auto distance = [](const TrainConfig& config, const RobotParams& believed) {
    PoseRegulationEnv env = MakeEnvironment(config, believed, SimKind::kKinematic);
    env.Reset({5.0, 0.0, 0.0}, 1);
    Action forward{};
    for (std::size_t i = 0; i < kNumWheels; ++i) {
      forward[3 * i] = 0.5;      // speed
      forward[3 * i + 2] = 1.0;  // cos β
    }
    for (int k = 0; k < 20; ++k) env.Step(forward);
    return env.simulator().TruePose().x_m;
  };
  TrainConfig config;
  const RobotParams nominal;
  const double nominal_distance = distance(config, nominal);
  CHECK(nominal_distance == Approx(0.5).margin(0.05));
  config.plant.options.radius_scale = {0.8, 0.8, 0.8, 0.8};
  CHECK(distance(config, nominal) == Approx(0.8 * nominal_distance).epsilon(1e-6));
  // A controller believing larger wheels commands slower spin; with the plant's own robot file
  // (nominal) the simulated wheels stay nominal, so the robot goes slower still.
  RobotParams believed = nominal;
  for (WheelGeometry& g : believed.wheels) g.radius_m = 0.125;
  config.plant.robot = "robots/default.yaml";
  CHECK(distance(config, believed) == Approx(0.8 * 0.8 * nominal_distance).epsilon(1e-6));
}

}  // namespace
}  // namespace serl
