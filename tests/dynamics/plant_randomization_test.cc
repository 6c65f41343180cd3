// Domain randomization: per-episode plants (DrawPlant) and simulators that take a new plant
// between episodes (Simulator::SetPlant).
#include "serl/dynamics/plant_randomization.h"

#include <catch2/catch.hpp>
#include <memory>

#include "serl/dynamics/simulator_factory.h"

namespace serl {
namespace {

PlantRandomization Spreads() {
  PlantRandomization r;
  r.radius_scale = 0.05;
  r.steer_offset_rad = 0.03;
  r.friction_scale = 0.3;
  r.pose_noise_m = 0.005;
  r.pose_noise_rad = 0.01;
  r.steer_noise_rad = 0.002;
  r.spin_noise_radps = 0.05;
  r.dead_motor_probability = 0.25;
  return r;
}

TEST_CASE("Without spreads the plant is drawn as configured", "[dynamics][randomize]") {
  PlantOptions base;
  base.radius_scale[2] = 0.97;
  base.pose_noise_m = 0.001;
  std::mt19937_64 rng(3);
  int dead = 7;
  const PlantOptions drawn = DrawPlant(base, PlantRandomization{}, rng, &dead);
  CHECK_FALSE(PlantRandomization{}.Enabled());
  CHECK(dead == -1);
  CHECK(drawn.radius_scale == base.radius_scale);
  CHECK(drawn.steer_offset_rad == base.steer_offset_rad);
  CHECK(drawn.drive_torque_scale == base.drive_torque_scale);
  CHECK(drawn.friction_scale == base.friction_scale);
  CHECK(drawn.pose_noise_m == base.pose_noise_m);
}

TEST_CASE("Drawn plants stay within their spreads, and a motor dies as often as asked",
          "[dynamics][randomize]") {
  const PlantRandomization r = Spreads();
  REQUIRE(r.Enabled());
  PlantOptions base;
  base.steer_offset_rad[1] = 0.01;
  std::mt19937_64 rng(11);
  constexpr int kDraws = 4000;
  int deaths = 0;
  std::array<int, kNumWheels> dead_per_wheel{};
  double lowest_radius = 2.0, highest_radius = 0.0;
  for (int k = 0; k < kDraws; ++k) {
    int dead = -2;
    const PlantOptions p = DrawPlant(base, r, rng, &dead);
    REQUIRE(p.Validate(nullptr));
    for (std::size_t i = 0; i < kNumWheels; ++i) {
      CHECK(std::abs(p.radius_scale[i] - 1.0) <= 0.05);
      CHECK(std::abs(p.steer_offset_rad[i] - base.steer_offset_rad[i]) <= 0.03);
      lowest_radius = std::min(lowest_radius, p.radius_scale[i]);
      highest_radius = std::max(highest_radius, p.radius_scale[i]);
      CHECK(p.drive_torque_scale[i] == (static_cast<int>(i) == dead ? 0.0 : 1.0));
    }
    CHECK(std::abs(p.friction_scale - 1.0) <= 0.3);
    CHECK((p.pose_noise_m >= 0.0 && p.pose_noise_m <= 0.005));
    CHECK((p.spin_noise_radps >= 0.0 && p.spin_noise_radps <= 0.05));
    REQUIRE((dead >= -1 && dead < static_cast<int>(kNumWheels)));
    if (dead >= 0) {
      ++deaths;
      ++dead_per_wheel[static_cast<std::size_t>(dead)];
    }
  }
  // The spread is used, not only its middle.
  CHECK(lowest_radius < 0.955);
  CHECK(highest_radius > 1.045);
  // Binomial(4000, 0.25): σ ≈ 27.
  CHECK(std::abs(deaths - kDraws / 4) < 4 * 27);
  for (int n : dead_per_wheel) CHECK(n > deaths / 4 - 60);
}

TEST_CASE("Every draw takes the same share of the stream, whatever the spreads",
          "[dynamics][randomize]") {
  // So that turning one spread on or off changes no other episode's draw of the others.
  std::mt19937_64 a(5), b(5);
  int dead = 0;
  DrawPlant(PlantOptions{}, PlantRandomization{}, a, &dead);
  DrawPlant(PlantOptions{}, Spreads(), b, &dead);
  CHECK(a() == b());
}

TEST_CASE("Spreads are validated alone and around the configured plant", "[dynamics][randomize]") {
  std::string error;
  PlantRandomization r;
  r.radius_scale = 0.5;
  CHECK_FALSE(r.Validate(&error));
  CHECK_THAT(error, Catch::Contains("radius_scale"));
  r = PlantRandomization{};
  r.dead_motor_probability = 1.5;
  CHECK_FALSE(r.Validate(&error));
  CHECK_THAT(error, Catch::Contains("dead_motor_probability"));
  r = PlantRandomization{};
  r.radius_scale = 0.1;
  PlantOptions near_edge;
  near_edge.radius_scale[0] = 1.9;  // × 1.1 > 2
  CHECK(r.Validate(&error));
  CHECK_FALSE(r.ValidateAround(near_edge, &error));
  CHECK_THAT(error, Catch::Contains("out of bounds") && Catch::Contains("radius_scale.fl"));
  CHECK(r.ValidateAround(PlantOptions{}, &error));
}

TEST_CASE("A simulator given a plant between episodes drives as one built with it",
          "[dynamics][randomize]") {
  const RobotParams robot;
  PlantOptions plant;
  plant.radius_scale = {1.04, 0.97, 1.0, 1.02};
  plant.steer_offset_rad[1] = 0.02;
  plant.drive_torque_scale[3] = 0.0;
  plant.friction_scale = 0.8;
  plant.pose_noise_m = 0.003;
  plant.spin_noise_radps = 0.05;
  for (SimKind kind : {SimKind::kKinematic, SimKind::kOde}) {
    CAPTURE(static_cast<int>(kind));
    const std::unique_ptr<Simulator> built = MakeSimulator(kind, robot, plant);
    const std::unique_ptr<Simulator> changed = MakeSimulator(kind, robot, PlantOptions{});
    // An episode on the nominal plant first, then the new plant from the next reset on.
    changed->Reset(Pose2{}, 1);
    changed->Command(WheelCommands{{{0.3, 5.0}, {0.3, 5.0}, {0.3, 5.0}, {0.3, 5.0}}});
    changed->Advance(0.5);
    changed->SetPlant(plant);
    for (Simulator* s : {built.get(), changed.get()}) {
      s->Reset(Pose2{0.1, -0.2, 0.3}, 9);
      s->Command(WheelCommands{{{0.5, 6.0}, {0.5, 6.0}, {0.5, 6.0}, {0.5, 6.0}}});
      s->Advance(1.0);
    }
    CHECK(built->State().pose.x_m == changed->State().pose.x_m);
    CHECK(built->State().pose.theta_rad == changed->State().pose.theta_rad);
    CHECK(built->TruePose().y_m == changed->TruePose().y_m);
    for (std::size_t i = 0; i < kNumWheels; ++i)
      CHECK(built->State().wheels[i].spin_rate_radps == changed->State().wheels[i].spin_rate_radps);
  }
}

}  // namespace
}  // namespace serl
