#include "serl/kinematics/steer_then_drive.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "serl/kinematics/robot_params.h"
#include "support/wheel_commands.h"

namespace serl {
namespace {

WheelStates Measured(double steer_rad, double spin_radps) {
  WheelStates states;
  for (WheelState& s : states) s = {steer_rad, spin_radps};
  return states;
}

TEST_CASE("AlignBeforeDriving stops every wheel while one is more than 0.1 rad off",
          "[kinematics][steer]") {
  WheelCommands wanted = testing::AllWheels(0.0, 5.0);
  wanted[2].steer_rad = 0.5;  // one wheel still has 0.5 rad to turn
  // At rest: every spin is zero, and the wheels steer to their commands.
  const WheelCommands at_rest = AlignBeforeDriving(wanted, Measured(0.0, 0.0));
  for (std::size_t i = 0; i < kNumWheels; ++i) {
    CHECK(at_rest[i].spin_rate_radps == 0.0);
    CHECK(at_rest[i].steer_rad == wanted[i].steer_rad);
  }
  // Still rolling (0.3 rad/s > 0.2 rad/s): the wheels hold their measured steer until they
  // have stopped, so that no wheel is steered while it rolls.
  const WheelCommands rolling = AlignBeforeDriving(wanted, Measured(0.05, 0.3));
  for (std::size_t i = 0; i < kNumWheels; ++i) {
    CHECK(rolling[i].spin_rate_radps == 0.0);
    CHECK(rolling[i].steer_rad == 0.05);
  }
}

TEST_CASE("Once aligned, each wheel drives at its speed times the cosine of its steering error",
          "[kinematics][steer]") {
  WheelCommands wanted = testing::AllWheels(0.0, 5.0);
  WheelStates measured = Measured(0.0, 5.0);
  measured[0].steer_rad = 0.08;  // inside the 0.1 rad alignment band
  measured[3].steer_rad = -0.1;  // on its edge
  const WheelCommands sent = AlignBeforeDriving(wanted, measured);
  CHECK(sent[0].spin_rate_radps == Approx(5.0 * std::cos(0.08)));
  CHECK(sent[1].spin_rate_radps == 5.0);
  CHECK(sent[3].spin_rate_radps == Approx(5.0 * std::cos(0.1)));
  for (std::size_t i = 0; i < kNumWheels; ++i) CHECK(sent[i].steer_rad == 0.0);
  // CompensateMisalignment alone drives every wheel at once, never backwards past 90°.
  measured[1].steer_rad = 2.0;
  const WheelCommands compensated = CompensateMisalignment(wanted, measured);
  CHECK(compensated[0].spin_rate_radps == Approx(5.0 * std::cos(0.08)));
  CHECK(compensated[1].spin_rate_radps == 0.0);  // cos(2 rad) < 0: clipped at 0
}

TEST_CASE("SteerThenDrive sends eq. (K2)'s commands to wheels that already point the right way",
          "[kinematics][steer]") {
  const SwerveKinematics kinematics{RobotParams{}};
  const Twist2 V{0.3, 0.2, 0.4};
  const WheelCommands k2 = kinematics.ToWheelCommands(V, {0.0, 0.0, 0.0, 0.0});
  WheelStates aligned;
  for (std::size_t i = 0; i < kNumWheels; ++i) aligned[i] = {k2[i].steer_rad, 0.0};
  const WheelCommands sent = SteerThenDrive(kinematics, V, aligned);
  for (std::size_t i = 0; i < kNumWheels; ++i) {
    CHECK(sent[i].steer_rad == Approx(k2[i].steer_rad));
    CHECK(sent[i].spin_rate_radps == Approx(k2[i].spin_rate_radps));
  }
  // The twist the wheels then make is V (eq. K3 inverts K2).
  WheelStates driving;
  for (std::size_t i = 0; i < kNumWheels; ++i)
    driving[i] = {sent[i].steer_rad, sent[i].spin_rate_radps};
  const ForwardKinematicsResult back = kinematics.ToBodyTwist(driving);
  CHECK(back.twist.vx_mps == Approx(V.vx_mps).margin(1e-9));
  CHECK(back.twist.vy_mps == Approx(V.vy_mps).margin(1e-9));
  CHECK(back.twist.omega_radps == Approx(V.omega_radps).margin(1e-9));
  // From wheels pointing straight ahead, the same twist first steers without driving.
  const WheelCommands first = SteerThenDrive(kinematics, V, Measured(0.0, 0.0));
  for (std::size_t i = 0; i < kNumWheels; ++i) CHECK(first[i].spin_rate_radps == 0.0);
}

TEST_CASE(
    "LimitDrag scales every speed by one factor so that no contact point is dragged past "
    "the limit",
    "[kinematics][steer]") {
  // A2's commands for twists at the speed limit, sent to wheels still pointing elsewhere: their
  // least-squares twist (K3) may move a contact point faster than any wheel rolls.
  const SwerveKinematics kinematics{RobotParams{}};
  const double v_max = RobotParams{}.limits.wheel_speed_mps;
  const auto fastest_contact = [&](const WheelCommands& c, const WheelStates& measured) {
    WheelStates rolling;
    for (std::size_t i = 0; i < kNumWheels; ++i)
      rolling[i] = {measured[i].steer_rad, c[i].spin_rate_radps};
    return kinematics.MaxWheelSpeed(kinematics.ToBodyTwist(rolling).twist);
  };
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  int limited = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const Twist2 V = kinematics.Desaturate({3.0 * unit(rng), 3.0 * unit(rng), 6.0 * unit(rng)});
    WheelStates measured;
    for (WheelState& s : measured) s = {1.5 * unit(rng), 0.0};
    const WheelCommands asked = kinematics.ToWheelCommandsFrom(V, measured);
    const WheelCommands sent = LimitDrag(kinematics, asked, measured);
    const double before = fastest_contact(asked, measured);
    CHECK(fastest_contact(sent, measured) <= v_max * (1.0 + 1e-12));
    for (std::size_t i = 0; i < kNumWheels; ++i) CHECK(sent[i].steer_rad == asked[i].steer_rad);
    if (before <= v_max) {
      for (std::size_t i = 0; i < kNumWheels; ++i)
        CHECK(sent[i].spin_rate_radps == asked[i].spin_rate_radps);
      continue;
    }
    ++limited;
    CHECK(fastest_contact(sent, measured) == Approx(v_max));
    for (std::size_t i = 0; i < kNumWheels; ++i)
      CHECK(sent[i].spin_rate_radps == Approx(asked[i].spin_rate_radps * v_max / before));
  }
  CAPTURE(limited);
  CHECK(limited > 10);  // 18 of these 300: not a corner case
}

}  // namespace
}  // namespace serl
