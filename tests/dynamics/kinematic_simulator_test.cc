#include "serl/dynamics/kinematic_simulator.h"

#include <catch2/catch.hpp>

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

}  // namespace
}  // namespace serl
