#include "serl/kinematics/swerve_kinematics.h"

#include <catch2/catch.hpp>
#include <random>

#include "serl/kinematics/angle.h"

namespace serl {
namespace {

std::array<double, kNumWheels> Steers(const WheelCommands& c) {
  return {c[0].steer_rad, c[1].steer_rad, c[2].steer_rad, c[3].steer_rad};
}

WheelStates AsStates(const WheelCommands& c) {
  WheelStates s;
  for (std::size_t i = 0; i < kNumWheels; ++i) s[i] = {c[i].steer_rad, c[i].spin_rate_radps};
  return s;
}

// A robot whose calibration is not nominal, so the tests see radii and offsets at work.
RobotParams SkewedRobot() {
  RobotParams robot;
  robot.wheels[0].radius_m = 0.095;
  robot.wheels[1].steer_offset_rad = 0.05;
  robot.wheels[2].position_m = {-0.32, 0.24};
  robot.wheels[3].steer_offset_rad = -0.03;
  return robot;
}

TEST_CASE("Inverse then forward kinematics returns the twist", "[kinematics]") {
  const SwerveKinematics kinematics(SkewedRobot());
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> v(-1.5, 1.5), steer(-kPi, kPi);
  for (int k = 0; k < 2000; ++k) {
    const Twist2 V{v(rng), v(rng), 2.0 * v(rng)};
    const std::array<double, kNumWheels> current{steer(rng), steer(rng), steer(rng), steer(rng)};
    const bool flip = k % 2 == 0;
    const ForwardKinematicsResult fk =
        kinematics.ToBodyTwist(AsStates(kinematics.ToWheelCommands(V, current, flip)));
    REQUIRE(fk.twist.vx_mps == Approx(V.vx_mps).margin(1e-9));
    REQUIRE(fk.twist.vy_mps == Approx(V.vy_mps).margin(1e-9));
    REQUIRE(fk.twist.omega_radps == Approx(V.omega_radps).margin(1e-9));
    REQUIRE(fk.residual_mps < 1e-9);
  }
}

TEST_CASE("Straight, crab and diagonal motion steer every wheel alike", "[kinematics]") {
  const SwerveKinematics kinematics(RobotParams{});
  const std::array<double, kNumWheels> straight{};
  for (const auto& [V, steer] :
       {std::pair{Twist2{0.8, 0.0, 0.0}, 0.0}, std::pair{Twist2{0.0, 0.5, 0.0}, kPi / 2},
        std::pair{Twist2{0.3, 0.3, 0.0}, kPi / 4}}) {
    const WheelCommands c = kinematics.ToWheelCommands(V, straight, /*allow_flip=*/false);
    for (const WheelCommand& w : c) {
      CHECK(w.steer_rad == Approx(steer).margin(1e-12));
      CHECK(w.spin_rate_radps * 0.1 == Approx(std::hypot(V.vx_mps, V.vy_mps)).margin(1e-12));
    }
  }
}

TEST_CASE("Pure rotation puts every wheel tangent to its circle", "[kinematics]") {
  const RobotParams robot = SkewedRobot();
  const SwerveKinematics kinematics(robot);
  const double omega = 0.7;
  const WheelCommands c = kinematics.ToWheelCommands({0.0, 0.0, omega}, {}, false);
  for (std::size_t i = 0; i < kNumWheels; ++i) {
    const Eigen::Vector2d p = robot.wheels[i].position_m;
    const double direction = c[i].steer_rad + robot.wheels[i].steer_offset_rad;
    const Eigen::Vector2d rolling(std::cos(direction), std::sin(direction));
    CHECK(rolling.dot(p) == Approx(0.0).margin(1e-12));  // perpendicular to the radius
    // r_i φ̇_i = ω b_i, turning CCW.
    CHECK(robot.wheels[i].radius_m * c[i].spin_rate_radps *
              (p.x() * rolling.y() - p.y() * rolling.x()) ==
          Approx(omega * p.squaredNorm()).epsilon(1e-12));
  }
}

TEST_CASE("Desaturation keeps the twist's direction and respects every limit", "[kinematics]") {
  const RobotParams robot = SkewedRobot();
  const SwerveKinematics kinematics(robot);
  std::mt19937_64 rng(12);
  std::uniform_real_distribution<double> v(-4.0, 4.0);
  int scaled = 0;
  for (int k = 0; k < 1000; ++k) {
    const Twist2 V{v(rng), v(rng), v(rng)};
    const Twist2 D = kinematics.Desaturate(V);
    REQUIRE(kinematics.MaxWheelSpeed(D) <= robot.limits.wheel_speed_mps * (1 + 1e-12));
    const Eigen::Vector3d a(V.vx_mps, V.vy_mps, V.omega_radps),
        b(D.vx_mps, D.vy_mps, D.omega_radps);
    REQUIRE(a.normalized().dot(b.normalized()) == Approx(1.0).epsilon(1e-12));
    if (kinematics.MaxWheelSpeed(V) > robot.limits.wheel_speed_mps) {
      ++scaled;
      // Scaled just enough: the fastest wheel sits at the limit.
      REQUIRE(kinematics.MaxWheelSpeed(D) == Approx(robot.limits.wheel_speed_mps).epsilon(1e-12));
    } else {
      REQUIRE(b == a);
    }
  }
  CHECK(scaled > 100);  // the draw exercised the scaling branch
}

TEST_CASE("The flip never changes the contact velocity and never steers more than pi/2",
          "[kinematics]") {
  const RobotParams robot = SkewedRobot();
  const SwerveKinematics kinematics(robot);
  std::mt19937_64 rng(13);
  std::uniform_real_distribution<double> v(-1.0, 1.0), steer(-kPi, kPi);
  int flipped = 0;
  for (int k = 0; k < 1000; ++k) {
    const Twist2 V{v(rng), v(rng), v(rng)};
    const std::array<double, kNumWheels> current{steer(rng), steer(rng), steer(rng), steer(rng)};
    const WheelCommands plain = kinematics.ToWheelCommands(V, current, false);
    const WheelCommands flip = kinematics.ToWheelCommands(V, current, true);
    for (std::size_t i = 0; i < kNumWheels; ++i) {
      const Eigen::Vector2d a =
          kinematics.ContactVelocity(WheelState{plain[i].steer_rad, plain[i].spin_rate_radps}, i);
      const Eigen::Vector2d b =
          kinematics.ContactVelocity(WheelState{flip[i].steer_rad, flip[i].spin_rate_radps}, i);
      REQUIRE((a - b).norm() < 1e-12);
      REQUIRE(std::abs(WrapAngle(flip[i].steer_rad - current[i])) <= kPi / 2 + 1e-12);
      if (flip[i].spin_rate_radps * plain[i].spin_rate_radps < 0) ++flipped;
    }
  }
  CHECK(flipped > 500);
}

TEST_CASE("A standing wheel keeps its steer", "[kinematics]") {
  const SwerveKinematics kinematics(RobotParams{});
  const std::array<double, kNumWheels> current{0.3, -1.0, 2.0, -2.5};
  const WheelCommands c = kinematics.ToWheelCommands(Twist2{}, current);
  CHECK(Steers(c) == current);
  for (const WheelCommand& w : c) CHECK(w.spin_rate_radps == 0.0);
}

TEST_CASE("Forward kinematics reports how much the wheels disagree", "[kinematics]") {
  const SwerveKinematics kinematics(RobotParams{});
  // All straight at 5 rad/s but one wheel at 3: the best twist goes straight at the mean.
  WheelStates s{{{0.0, 5.0}, {0.0, 5.0}, {0.0, 5.0}, {0.0, 3.0}}};
  const ForwardKinematicsResult fk = kinematics.ToBodyTwist(s);
  CHECK(fk.twist.vx_mps == Approx(0.1 * 4.5));
  CHECK(fk.twist.vy_mps == Approx(0.0).margin(1e-12));
  // Normal equations by hand: ω (Σx² + Σy²) = −Σ y_i u_i = −0.05, so ω = −0.05 / 0.61; the
  // residual follows from vx − ω y_i − u_i and vy + ω x_i per wheel.
  const double omega = -0.05 / 0.61;
  CHECK(fk.twist.omega_radps == Approx(omega).epsilon(1e-12));
  const double rx[4] = {0.45 - omega * 0.25 - 0.5, 0.45 + omega * 0.25 - 0.5,
                        0.45 - omega * 0.25 - 0.5, 0.45 + omega * 0.25 - 0.3};
  double squared = 4 * (omega * 0.3) * (omega * 0.3);
  for (double r : rx) squared += r * r;
  CHECK(fk.residual_mps == Approx(std::sqrt(squared)).epsilon(1e-12));
}

}  // namespace
}  // namespace serl
