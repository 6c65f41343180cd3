#include "serl/dynamics/ode_simulator.h"

#include <catch2/catch.hpp>
#include <thread>

#include "serl/kinematics/angle.h"
#include "support/wheel_commands.h"

namespace serl {
namespace {

using testing::AllWheels;

void Run(Simulator& sim, const WheelCommands& commands, double seconds) {
  sim.Command(commands);
  for (int k = 0; k < static_cast<int>(std::lround(seconds / 0.05)); ++k) sim.Advance(0.05);
}

TEST_CASE("ODE signs: positive spin rolls forward, positive steer turns CCW", "[dynamics][ode]") {
  OdeSimulator sim{RobotParams{}};
  Run(sim, AllWheels(0.0, 5.0), 1.0);
  const SimState s = sim.State();
  CHECK(s.pose.x_m > 0.45);
  CHECK(std::abs(s.pose.y_m) < 1e-3);
  CHECK(s.twist.vx_mps == Approx(0.5).epsilon(0.01));
  for (const WheelState& w : s.wheels) CHECK(w.spin_rate_radps == Approx(5.0).epsilon(0.01));

  sim.Reset(Pose2{}, 0);
  Run(sim, AllWheels(0.5, 0.0), 1.0);  // steer only
  for (const WheelState& w : sim.State().wheels) CHECK(w.steer_rad == Approx(0.5).margin(0.01));
  Run(sim, AllWheels(0.5, 5.0), 1.0);  // then drive: the robot moves along +0.5 rad
  const Pose2 p = sim.State().pose;
  CHECK(std::atan2(p.y_m, p.x_m) == Approx(0.5).margin(0.02));
  CHECK(std::abs(p.theta_rad) < 0.01);
}

TEST_CASE("ODE steering reaches its target at the rate limit without overshoot",
          "[dynamics][ode]") {
  OdeSimulator sim{RobotParams{}};
  sim.Command(AllWheels(1.0, 0.0));
  double max_steer = 0.0;
  double steer_at_100ms = 0.0;
  for (int k = 1; k <= 20; ++k) {
    sim.Advance(0.05);
    if (k == 2) steer_at_100ms = sim.State().wheels[0].steer_rad;
    max_steer = std::max(max_steer, sim.State().wheels[0].steer_rad);
  }
  CHECK(steer_at_100ms == Approx(0.4).margin(0.02));  // 4 rad/s
  CHECK(max_steer < 1.0 + 1e-3);
  CHECK(sim.State().wheels[0].steer_rad == Approx(1.0).margin(1e-3));
}

TEST_CASE("ODE reset is deterministic and two simulators coexist", "[dynamics][ode]") {
  OdeSimulator a{RobotParams{}}, b{RobotParams{}};
  const WheelCommands c = AllWheels(0.3, 4.0);
  a.Reset(Pose2{1.0, -2.0, 0.5}, 3);
  Run(a, c, 1.0);
  const Pose2 first = a.State().pose;
  b.Reset(Pose2{1.0, -2.0, 0.5}, 3);
  Run(b, c, 0.5);
  a.Reset(Pose2{1.0, -2.0, 0.5}, 3);
  Run(a, c, 1.0);
  CHECK(a.State().pose.x_m == first.x_m);
  CHECK(a.State().pose.y_m == first.y_m);
  CHECK(a.State().pose.theta_rad == first.theta_rad);
  // The start pose is honoured: the robot moved along its heading 0.5 + 0.3 from (1, -2).
  CHECK(std::atan2(first.y_m + 2.0, first.x_m - 1.0) == Approx(0.8).margin(0.03));
}

TEST_CASE("ODE mismatch: a larger wheel radius drives further", "[dynamics][ode]") {
  PlantOptions big;
  big.radius_scale = {1.05, 1.05, 1.05, 1.05};
  OdeSimulator nominal{RobotParams{}}, scaled{RobotParams{}, big};
  Run(nominal, AllWheels(0.0, 5.0), 2.0);
  Run(scaled, AllWheels(0.0, 5.0), 2.0);
  CHECK(scaled.State().pose.x_m / nominal.State().pose.x_m == Approx(1.05).epsilon(0.01));
}

TEST_CASE("ODE mismatch: a steering offset turns the wheel and hides it from the encoder",
          "[dynamics][ode]") {
  PlantOptions offset;
  offset.steer_offset_rad = {0.1, 0.1, 0.1, 0.1};
  OdeSimulator sim{RobotParams{}, offset};
  Run(sim, AllWheels(0.0, 5.0), 2.0);
  const Pose2 p = sim.State().pose;
  CHECK(std::atan2(p.y_m, p.x_m) == Approx(0.1).margin(0.01));  // true direction
  for (const WheelState& w : sim.State().wheels) CHECK(w.steer_rad == Approx(0.0).margin(1e-3));
}

TEST_CASE("ODE fault: a dead drive motor rolls freely and slows the robot", "[dynamics][ode]") {
  PlantOptions dead;
  dead.drive_torque_scale = {1.0, 0.0, 1.0, 1.0};
  OdeSimulator sim{RobotParams{}, dead};
  Run(sim, AllWheels(0.0, 5.0), 2.0);
  // The free wheel still turns with the ground (about 5 rad/s) without its motor's torque.
  CHECK(sim.State().wheels[1].spin_rate_radps == Approx(5.0).epsilon(0.05));
  CHECK(sim.State().pose.x_m > 0.8);
}

TEST_CASE("ODE: a coasting wheel dragged at an angle slides, its encoder reads its true direction",
          "[dynamics][ode]") {
  // The front-right module coasts, steered 30° off the robot's motion (and 0.04 rad off what
  // its encoder says); the other three drive 0.5 m/s straight ahead and the robot follows them.
  PlantOptions offset;
  offset.steer_offset_rad[1] = 0.04;
  OdeSimulator sim{RobotParams{}, offset};
  WheelCommands commands = AllWheels(0.0, 5.0);
  commands[1] = {0.5, 5.0, /*coasting=*/true};
  Run(sim, commands, 0.5);  // steer, then drive
  Run(sim, commands, 3.0);
  const SimState& s = sim.State();
  CHECK(s.twist.vx_mps == Approx(0.5).epsilon(0.01));
  CHECK(std::abs(s.twist.vy_mps) < 0.005);
  // Its contact point moves at 0.5 m/s along x; the wheel points at 0.5 + 0.04 rad.
  const double direction = s.wheels[1].steer_rad + 0.04;
  CHECK(s.wheels[1].steer_rad == Approx(0.5).margin(0.01));
  CHECK(0.1 * s.wheels[1].spin_rate_radps == Approx(0.5 * std::cos(direction)).margin(1e-4));
  // A driven wheel at that angle would be held at 0.5 m/s; this one is not.
  CHECK(0.1 * s.wheels[1].spin_rate_radps < 0.45);
  // Driving again, it rolls at its command.
  commands[1] = {0.0, 5.0};
  Run(sim, commands, 2.0);
  CHECK(sim.State().wheels[1].spin_rate_radps == Approx(5.0).epsilon(0.02));
}

TEST_CASE("ODE sensor noise changes the readings, not the robot", "[dynamics][ode]") {
  PlantOptions noisy;
  noisy.pose_noise_m = 0.01;
  noisy.steer_noise_rad = 0.01;
  OdeSimulator sim{RobotParams{}, noisy};
  Run(sim, AllWheels(0.0, 5.0), 1.0);
  const Pose2 truth = sim.TruePose();
  const Pose2 seen = sim.State().pose;
  CHECK(seen.x_m != truth.x_m);
  CHECK(std::abs(seen.x_m - truth.x_m) < 0.06);
  CHECK(sim.State().wheels[0].steer_rad != 0.0);
}

TEST_CASE("An exploded ODE state is unhealthy with its reason", "[dynamics][ode]") {
  OdeConfig strict;
  strict.max_speed_mps = 0.2;  // driving at 0.5 m/s counts as an explosion
  OdeSimulator sim{RobotParams{}, PlantOptions{}, strict};
  CHECK(sim.Healthy());
  Run(sim, AllWheels(0.0, 5.0), 1.0);
  CHECK_FALSE(sim.Healthy());
  CHECK(sim.UnhealthyReason().find("exploded") != std::string::npos);
  sim.Reset(Pose2{}, 0);
  CHECK(sim.Healthy());
}

TEST_CASE("OdeConfig validation names the bad key", "[dynamics]") {
  OdeConfig config;
  std::string error;
  CHECK(config.Validate(&error));
  config.steer_gain_per_s = 500.0;  // kp · dt = 2.5 oscillates
  CHECK_FALSE(config.Validate(&error));
  CHECK(error.find("steer_gain_per_s") == 0);
  PlantOptions plant;
  plant.drive_torque_scale[3] = 1.5;
  CHECK_FALSE(plant.Validate(&error));
  CHECK(error.find("drive_torque_scale.rr") == 0);
}

}  // namespace
}  // namespace serl

namespace serl {
namespace {

TEST_CASE("ODE simulators step in parallel threads", "[dynamics][ode]") {
  // Each simulator has its own threading implementation: ODE's global default crashes here.
  auto drive = [](Pose2* out) {
    OdeSimulator sim{RobotParams{}};
    for (int episode = 0; episode < 5; ++episode) {
      sim.Reset(Pose2{}, episode);
      sim.Command(testing::AllWheels(0.2, 4.0));
      for (int k = 0; k < 40; ++k) sim.Advance(0.05);
    }
    *out = sim.State().pose;
  };
  Pose2 a, b, alone;
  std::thread ta(drive, &a), tb(drive, &b);
  ta.join();
  tb.join();
  drive(&alone);
  // Bit for bit: the threads share nothing.
  for (const Pose2& pose : {a, b}) {
    CHECK(pose.x_m == alone.x_m);
    CHECK(pose.y_m == alone.y_m);
    CHECK(pose.theta_rad == alone.theta_rad);
  }
}

// Robot files refuse such robots (RobotParams::Validate); built directly, they make ODE fail
// its own assertions (the cases that aborted `serl drive` and `train`), which must end the
// episode as an unhealthy simulator with ODE's words, never an abort.
TEST_CASE("An ODE fault makes the simulator unhealthy with ODE's words, never an abort",
          "[dynamics][ode]") {
  RobotParams tiny_wheels, tiny_chassis, heavy_chassis, feather_chassis;
  for (WheelGeometry& w : tiny_wheels.wheels) w.radius_m = 1e-9;
  tiny_wheels.wheel_body.mass_kg = 1e-9;
  tiny_chassis.chassis.length_m = tiny_chassis.chassis.width_m = 1e-9;
  tiny_chassis.chassis.height_m = 1e-9;
  heavy_chassis.chassis.mass_kg = 1e308;
  feather_chassis.chassis.mass_kg = 1e-300;
  feather_chassis.wheel_body.mass_kg = 1e6;
  // ODE 0.16 as Debian builds it asserts on the last three; the tiny wheels only warn.
  int index = 0;
  for (const RobotParams& robot : {tiny_wheels, tiny_chassis, heavy_chassis, feather_chassis}) {
    INFO("robot " << index);
    std::string error;
    CHECK_FALSE(robot.Validate(&error));
    OdeSimulator sim{robot};
    for (int episode = 0; episode < 2; ++episode) {  // Reset after a fault builds a new world
      sim.Reset(Pose2{}, 0);
      Run(sim, AllWheels(0.5, 5.0), 5.0);
      INFO(sim.UnhealthyReason());
      if (index > 0) {
        CHECK_FALSE(sim.Healthy());
        CHECK_THAT(sim.UnhealthyReason(), Catch::StartsWith("ODE error"));
      }
    }
    ++index;
  }
  OdeSimulator healthy{RobotParams{}};
  Run(healthy, AllWheels(0.0, 5.0), 0.5);
  CHECK(healthy.Healthy());
  CHECK(healthy.State().pose.x_m > 0.1);
}

}  // namespace
}  // namespace serl
