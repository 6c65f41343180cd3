#include "serl/dynamics/kinematic_simulator.h"

#include <catch2/catch.hpp>

#include "serl/dynamics/drive_acceleration.h"
#include "serl/kinematics/angle.h"
#include "support/wheel_commands.h"

namespace serl {
namespace {

using testing::AllWheels;

TEST_CASE("Kinematic simulator drives straight exactly and limits the wheel speed", "[dynamics]") {
  KinematicSimulator sim{RobotParams{}};
  sim.Command(AllWheels(0.0, 50.0));  // asks 5 m/s, the motor gives 1 m/s
  for (int k = 0; k < 20; ++k) sim.Advance(0.05);
  CHECK(sim.State().pose.x_m == Approx(1.0).epsilon(1e-12));
  CHECK(sim.State().twist.vx_mps == Approx(1.0).epsilon(1e-12));
}

TEST_CASE("Kinematic simulator steers at the rate limit", "[dynamics]") {
  KinematicSimulator sim{RobotParams{}};
  sim.Command(AllWheels(-1.0, 0.0));
  sim.Advance(0.05);
  for (const WheelState& w : sim.State().wheels) CHECK(w.steer_rad == Approx(-0.2).epsilon(1e-12));
  sim.Advance(0.25);
  for (const WheelState& w : sim.State().wheels) CHECK(w.steer_rad == Approx(-1.0).epsilon(1e-12));
}

TEST_CASE("Kinematic simulator: mismatch moves the robot, the encoders do not see it",
          "[dynamics]") {
  PlantOptions mismatch;
  mismatch.radius_scale = {0.9, 0.9, 0.9, 0.9};
  mismatch.steer_offset_rad = {0.2, 0.2, 0.2, 0.2};
  KinematicSimulator sim{RobotParams{}, mismatch};
  // The wheels start physically straight, so the encoders read −0.2: first steer to 0.
  CHECK(sim.State().wheels[0].steer_rad == Approx(-0.2));
  sim.Command(AllWheels(0.0, 0.0));
  sim.Advance(0.1);
  sim.Command(AllWheels(0.0, 5.0));
  for (int k = 0; k < 20; ++k) sim.Advance(0.05);
  const Pose2 p = sim.State().pose;
  CHECK(std::hypot(p.x_m, p.y_m) == Approx(0.45).epsilon(1e-12));
  CHECK(std::atan2(p.y_m, p.x_m) == Approx(0.2).epsilon(1e-12));
  for (const WheelState& w : sim.State().wheels) CHECK(w.steer_rad == Approx(0.0).margin(1e-12));
}

TEST_CASE("Kinematic simulator: a dead motor's wheel rolls with the others", "[dynamics]") {
  PlantOptions dead;
  dead.drive_torque_scale = {0.0, 1.0, 1.0, 1.0};
  KinematicSimulator sim{RobotParams{}, dead};
  sim.Command(AllWheels(0.0, 5.0));
  for (int k = 0; k < 20; ++k) sim.Advance(0.05);
  CHECK(sim.State().pose.x_m == Approx(0.5).epsilon(1e-12));
  CHECK(sim.State().wheels[0].spin_rate_radps == Approx(5.0).epsilon(1e-12));
}

TEST_CASE("Kinematic simulator: a coasting wheel reads its contact point's motion along it",
          "[dynamics]") {
  // Front-left steered 0.5 rad off the others, coasting: it no longer pushes, only holds the
  // body sideways as the least-squares twist (K3) of the rows that still act allows.
  KinematicSimulator sim{RobotParams{}};
  WheelCommands commands = AllWheels(0.0, 5.0);
  commands[0] = {0.5, 5.0, /*coasting=*/true};
  sim.Command(commands);
  for (int k = 0; k < 20; ++k) sim.Advance(0.05);
  const SimState& s = sim.State();
  const Twist2& t = s.twist;
  const Eigen::Vector2d q = RobotParams{}.wheels[0].position_m;
  const Eigen::Vector2d contact(t.vx_mps - t.omega_radps * q.y(), t.vy_mps + t.omega_radps * q.x());
  const Eigen::Vector2d along(std::cos(0.5), std::sin(0.5));
  CHECK(0.1 * s.wheels[0].spin_rate_radps == Approx(contact.dot(along)).epsilon(1e-12));
  CHECK(s.wheels[0].spin_rate_radps < 4.9);  // not its command
  commands[0].coasting = false;              // driving again: at its command
  sim.Command(commands);
  sim.Advance(0.05);
  CHECK(sim.State().wheels[0].spin_rate_radps == 5.0);
}

TEST_CASE("The drive's acceleration is its push over the mass the wheels move", "[dynamics]") {
  RobotParams robot;  // 4 x 10 N m on 0.1 m wheels, 40 kg + 4 x 2 kg, each wheel's spin m_w / 2
  CHECK(DriveAccelerationMps2(robot, {1.0, 1.0, 1.0, 1.0}) == Approx(400.0 / 52.0));
  CHECK(DriveAccelerationMps2(robot, {0.0, 1.0, 1.0, 1.0}) == Approx(300.0 / 52.0));
  robot.wheels[0].radius_m = 0.2;  // a larger wheel pushes less for the same torque
  robot.chassis.mass_kg = 80.0;
  CHECK(DriveAccelerationMps2(robot, {1.0, 1.0, 1.0, 1.0}) == Approx(350.0 / 92.0));
}

TEST_CASE("Kinematic simulator with the torque-limited acceleration ramps up and down",
          "[dynamics]") {
  PlantOptions options;
  options.torque_limited_acceleration = true;
  const double a = DriveAccelerationMps2(RobotParams{}, options.drive_torque_scale);
  KinematicSimulator sim{RobotParams{}, options, 0.005};
  sim.Command(AllWheels(0.0, 50.0));  // the motor gives 1 m/s
  sim.Advance(0.05);                  // 10 physics steps
  CHECK(sim.State().twist.vx_mps == Approx(10 * a * 0.005).epsilon(1e-12));
  // Speed a k Δt after physics step k, so x = a Δt² n (n + 1) / 2 after n of them.
  CHECK(sim.State().pose.x_m == Approx(a * 0.005 * 0.005 * 55).epsilon(1e-12));
  sim.Advance(0.1);
  CHECK(sim.State().twist.vx_mps == Approx(1.0).epsilon(1e-12));  // 1 m/s after 0.13 s
  // Stopping the wheels and steering them across the motion stops the body no faster than the
  // drive could.
  sim.Command(AllWheels(kPi / 2, 0.0));
  sim.Advance(0.05);
  CHECK(sim.State().twist.vx_mps == Approx(1.0 - 10 * a * 0.005).epsilon(1e-9));
  CHECK(sim.State().twist.vx_mps > 0.5);
}

TEST_CASE(
    "Kinematic simulator with the torque-limited acceleration turns as fast as its "
    "contact points may speed up",
    "[dynamics]") {
  PlantOptions options;
  options.torque_limited_acceleration = true;
  options.drive_torque_scale = {1.0, 1.0, 1.0, 0.0};  // a dead motor pushes nothing
  const RobotParams robot;
  const double a = DriveAccelerationMps2(robot, options.drive_torque_scale);
  KinematicSimulator sim{robot, options, 0.005};
  // The four contact points sit at one distance b: a turn in place moving each at 0.5 m/s
  // (eq. K2 with its flip), its wheels steered there at rest.
  const double b = robot.wheels[0].position_m.norm();
  const WheelCommands turn = SwerveKinematics(robot).ToWheelCommands({0.0, 0.0, 0.5 / b}, {});
  WheelCommands steer_only = turn;
  for (WheelCommand& c : steer_only) c.spin_rate_radps = 0.0;
  sim.Command(steer_only);
  sim.Advance(0.3);
  REQUIRE(sim.State().twist.omega_radps == Approx(0.0).margin(1e-12));
  sim.Command(turn);
  sim.Advance(0.05);
  // Each contact point speeds up at ω̇ b = a.
  CHECK(sim.State().twist.omega_radps * b == Approx(10 * a * 0.005).epsilon(1e-9));
  CHECK(sim.State().twist.vx_mps == Approx(0.0).margin(1e-9));
  sim.Advance(0.2);
  CHECK(sim.State().twist.omega_radps * b == Approx(0.5).epsilon(1e-9));
}

}  // namespace
}  // namespace serl
