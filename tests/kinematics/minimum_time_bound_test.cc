#include "serl/kinematics/minimum_time_bound.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "serl/kinematics/swerve_kinematics.h"

namespace serl {
namespace {

double LongestWheelOffset(const RobotParams& robot) {
  double b = 0.0;
  for (const WheelGeometry& w : robot.wheels) b = std::max(b, w.position_m.norm());
  return b;
}

}  // namespace

TEST_CASE("The time bound of a straight drive is its length over the wheel speed limit",
          "[kinematics]") {
  const RobotParams robot;
  const double v_max = robot.limits.wheel_speed_mps;
  CHECK(MinimumTimeBoundS(robot, Pose2{}, Pose2{2.0, 0.0, 0.0}, {}) == Approx(2.0 / v_max));
  CHECK(MinimumTimeBoundS(robot, Pose2{}, Pose2{-1.0, 1.0, 0.0}, {0.05, 0.0}) ==
        Approx((std::sqrt(2.0) - 0.05) / v_max));
}

TEST_CASE("The time bound of a turn in place is the outermost wheel's chord", "[kinematics]") {
  const RobotParams robot;
  const double b = LongestWheelOffset(robot);
  for (const double theta : {0.3, -1.2, kPi}) {
    const double chord = 2.0 * b * std::sin(std::abs(theta) / 2.0);
    CHECK(MinimumTimeBoundS(robot, Pose2{}, Pose2{0.0, 0.0, theta}, {}) ==
          Approx(chord / robot.limits.wheel_speed_mps));
    // ε_ang of rotation and ε_lin of shift may be saved at the end.
    const GoalTolerance tolerance{0.02, 0.1};
    const double slack = 0.02 + 2.0 * b * std::sin(0.05);
    CHECK(MinimumTimeBoundS(robot, Pose2{}, Pose2{0.0, 0.0, theta}, tolerance) ==
          Approx((chord - slack) / robot.limits.wheel_speed_mps));
  }
}

TEST_CASE("The time bound is zero inside the goal set and grows as the tolerance shrinks",
          "[kinematics]") {
  const RobotParams robot;
  const Pose2 goal{0.01, -0.01, 0.02};
  CHECK(MinimumTimeBoundS(robot, Pose2{}, goal, {0.05, 0.05}) == 0.0);
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> u(-3.0, 3.0), angle(-kPi, kPi), tol(0.0, 0.2);
  for (int k = 0; k < 200; ++k) {
    const Pose2 X_WS{u(rng), u(rng), angle(rng)}, X_WG{u(rng), u(rng), angle(rng)};
    const GoalTolerance loose{tol(rng), tol(rng)};
    const GoalTolerance tight{loose.distance_m / 2.0, loose.angle_rad / 2.0};
    CHECK(MinimumTimeBoundS(robot, X_WS, X_WG, tight) >=
          MinimumTimeBoundS(robot, X_WS, X_WG, loose));
    CHECK(MinimumTimeBoundS(robot, X_WS, X_WG, loose) >= 0.0);
  }
}

TEST_CASE("The time bound depends only on where the goal is seen from the start", "[kinematics]") {
  const RobotParams robot;
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-3.0, 3.0), angle(-kPi, kPi);
  for (int k = 0; k < 200; ++k) {
    const Pose2 X_WS{u(rng), u(rng), angle(rng)}, X_WG{u(rng), u(rng), angle(rng)};
    const Pose2 X_AW{u(rng), u(rng), angle(rng)};  // another world frame
    CHECK(MinimumTimeBoundS(robot, Compose(X_AW, X_WS), Compose(X_AW, X_WG), {0.05, 0.05}) ==
          Approx(MinimumTimeBoundS(robot, X_WS, X_WG, {0.05, 0.05})).margin(1e-12));
  }
}

// The bound's claim: no motion within the wheel speed limit gets there sooner. Drive random
// sequences of body twists, each desaturated to the limit (K4) and held by the exact SE(2)
// exponential (K5); wherever the robot is after t seconds, and any goal within the tolerance of
// it, the bound is at most t.
TEST_CASE("No motion within the wheel speed limit beats the time bound", "[kinematics]") {
  RobotParams robot;
  robot.wheels[1].position_m = {0.42, -0.18};  // not symmetric about the CoM
  const SwerveKinematics kinematics(robot);
  std::mt19937_64 rng(6);
  std::uniform_real_distribution<double> unit(-1.0, 1.0), angle(-kPi, kPi);
  const GoalTolerance tolerance{0.05, 0.05};
  for (int trial = 0; trial < 100; ++trial) {
    const Pose2 start{unit(rng), unit(rng), angle(rng)};
    Pose2 pose = start;
    double t = 0.0;
    const int segments = 1 + trial % 5;
    for (int s = 0; s < segments; ++s) {
      const Twist2 V = kinematics.Desaturate({5.0 * unit(rng), 5.0 * unit(rng), 20.0 * unit(rng)});
      const double dt = 0.05 + 0.5 * (unit(rng) + 1.0);
      pose = Integrate(pose, V, dt);
      t += dt;
    }
    const Pose2 goal = Compose(pose, Pose2{0.035 * unit(rng), 0.035 * unit(rng), 0.05 * unit(rng)});
    CHECK(MinimumTimeBoundS(robot, start, goal, tolerance) <= t * (1.0 + 1e-9));
  }
  // A motion at the full wheel speed along one straight line reaches the bound exactly.
  const Pose2 end = Integrate(Pose2{}, kinematics.Desaturate({3.0, 2.0, 0.0}), 1.5);
  CHECK(MinimumTimeBoundS(robot, Pose2{}, end, {}) == Approx(1.5));
}

}  // namespace serl
