// Eqs. (A1) and (A2), the analytic pose controller's two laws, as properties of their twists and
// wheel commands.
#include "serl/agents/analytic_controller.h"

#include <Eigen/Geometry>  // cross
#include <catch2/catch.hpp>
#include <cmath>

#include "serl/kinematics/angle.h"
#include "serl/kinematics/ideal_reference.h"

namespace serl {
namespace {

constexpr double kTight = 1e-12;

WheelStates AlignedWith(const WheelCommands& commands) {
  WheelStates states{};
  for (std::size_t i = 0; i < kNumWheels; ++i) {
    states[i].steer_rad = commands[i].steer_rad;
    states[i].spin_rate_radps = commands[i].spin_rate_radps;
  }
  return states;
}

}  // namespace

TEST_CASE("eq. (A1) is proportional to the error inside the limits", "[agents][analytic]") {
  const RobotParams robot;
  const AnalyticGains gains{1.5, 0.8};
  const AnalyticController controller(robot, gains);
  // A goal 0.1 m ahead, 0.05 m left and 0.2 rad round, in the robot's frame at (1, 2, π/2).
  const Pose2 X_WR{1.0, 2.0, M_PI / 2};
  const Pose2 X_WG = Compose(X_WR, Pose2{0.1, 0.05, 0.2});
  const Twist2 V = controller.Twist(X_WR, X_WG);
  CHECK(V.vx_mps == Approx(1.5 * 0.1).margin(kTight));
  CHECK(V.vy_mps == Approx(1.5 * 0.05).margin(kTight));
  CHECK(V.omega_radps == Approx(0.8 * 0.2).margin(kTight));
  // At the goal it asks for nothing.
  const Twist2 still = controller.Twist(X_WG, X_WG);
  CHECK(std::abs(still.vx_mps) + std::abs(still.vy_mps) + std::abs(still.omega_radps) < kTight);
}

TEST_CASE("eq. (A1) saturates speed and yaw rate and keeps every wheel within its limit",
          "[agents][analytic]") {
  const RobotParams robot;
  const AnalyticController controller(robot, {5.0, 5.0});
  const SwerveKinematics kinematics(robot);
  const double v_max = robot.limits.wheel_speed_mps;
  for (const Pose2& goal : {Pose2{3.0, 0.0, 0.0}, Pose2{-2.0, 2.5, 0.0}, Pose2{0.0, 0.0, 2.5},
                            Pose2{1.5, -2.0, -3.0}}) {
    INFO("goal " << goal.x_m << ", " << goal.y_m << ", " << goal.theta_rad);
    const Twist2 V = controller.Twist({}, goal);
    CHECK(kinematics.MaxWheelSpeed(V) <= v_max * (1.0 + 1e-9));
    CHECK(std::abs(V.omega_radps) <= MaxYawRate(robot) * (1.0 + 1e-9));
    // The direction of travel is the direction to the goal (K4 scales, never turns).
    if (std::hypot(goal.x_m, goal.y_m) > 0.0) {
      const double cross = V.vx_mps * goal.y_m - V.vy_mps * goal.x_m;
      CHECK(std::abs(cross) < 1e-9);
      CHECK(V.vx_mps * goal.x_m + V.vy_mps * goal.y_m > 0.0);
    }
  }
}

TEST_CASE("the analytic commands realize the twist once the wheels are steered",
          "[agents][analytic]") {
  const RobotParams robot;
  const AnalyticController controller(robot, {1.0, 1.0});
  const SwerveKinematics kinematics(robot);
  const Pose2 goal{0.4, -0.3, 0.5};
  const Twist2 V = controller.Twist({}, goal);
  // Wheels already pointing where the twist needs them: every contact point moves as eq. (K1)
  // says for V.
  const WheelCommands first = controller.Command({}, goal, WheelStates{});
  const WheelCommands aligned = controller.Command({}, goal, AlignedWith(first));
  const WheelStates driven = AlignedWith(aligned);
  for (std::size_t i = 0; i < kNumWheels; ++i) {
    INFO("wheel " << i);
    const Eigen::Vector2d want = kinematics.ContactVelocity(V, i);
    const Eigen::Vector2d got = kinematics.ContactVelocity(driven[i], i);
    CHECK((want - got).norm() < 1e-9);
  }
  // Wheels steered a quarter turn away from where they must point drive (almost) nothing yet:
  // each speed is scaled by the cosine of its remaining steering error.
  WheelStates across = AlignedWith(aligned);
  for (WheelState& w : across) w.steer_rad = WrapAngle(w.steer_rad + M_PI / 2);
  for (const WheelCommand& c : controller.Command({}, goal, across))
    CHECK(std::abs(c.spin_rate_radps) < 1e-6);
}

TEST_CASE("eq. (A2) moves along the gained error, scaled as a whole to the wheel limit",
          "[agents][analytic]") {
  const RobotParams robot;
  const AnalyticController controller(robot, {4.0, 3.0, AnalyticLaw::kScrew});
  const SwerveKinematics kinematics(robot);
  const double v_max = robot.limits.wheel_speed_mps;
  const Pose2 X_WR{1.0, -0.5, 0.7};
  for (const Pose2& X_RG : {Pose2{0.05, 0.02, 0.03}, Pose2{3.0, 0.0, 0.0}, Pose2{-2.0, 2.5, 1.0},
                            Pose2{0.0, 0.0, 2.5}, Pose2{1.5, -2.0, -3.0}}) {
    INFO("goal in the robot frame " << X_RG.x_m << ", " << X_RG.y_m << ", " << X_RG.theta_rad);
    const Twist2 V = controller.Twist(X_WR, Compose(X_WR, X_RG));
    // Parallel to (k_p e_x, k_p e_y, k_θ e_θ), the same way, by a factor of at most 1.
    const Eigen::Vector3d gained{4.0 * X_RG.x_m, 4.0 * X_RG.y_m, 3.0 * X_RG.theta_rad};
    const Eigen::Vector3d twist{V.vx_mps, V.vy_mps, V.omega_radps};
    CHECK(twist.cross(gained).norm() < 1e-9 * gained.squaredNorm());
    const double factor = twist.dot(gained) / gained.squaredNorm();
    CHECK(factor > 0.0);
    CHECK(factor <= 1.0 + 1e-12);
    // Unscaled inside the limit; outside it, its fastest wheel exactly at the limit.
    const double fastest = kinematics.MaxWheelSpeed({gained.x(), gained.y(), gained.z()});
    if (fastest <= v_max) {
      CHECK(factor == Approx(1.0).margin(kTight));
    } else {
      CHECK(kinematics.MaxWheelSpeed(V) == Approx(v_max).epsilon(1e-12));
    }
  }
}

TEST_CASE("eq. (A2) drives every wheel at its commanded speed while it steers",
          "[agents][analytic]") {
  const RobotParams robot;
  const Pose2 goal{0.4, -0.3, 0.5};
  const AnalyticController screw(robot, {1.0, 1.0, AnalyticLaw::kScrew});
  const AnalyticController proportional(robot, {1.0, 1.0});
  const SwerveKinematics kinematics(robot);
  const WheelCommands aligned = screw.Command({}, goal, AlignedWith(screw.Command({}, goal, {})));
  WheelStates across = AlignedWith(aligned);
  for (WheelState& w : across) w.steer_rad = WrapAngle(w.steer_rad + M_PI / 2);
  const WheelCommands steering = screw.Command({}, goal, across);
  const WheelCommands waiting = proportional.Command({}, goal, across);
  for (std::size_t i = 0; i < kNumWheels; ++i) {
    INFO("wheel " << i);
    // The same contact speed as once aligned (the flip may reverse the sign), where eq. (A1)'s
    // cosine would stop the wheel.
    CHECK(std::abs(steering[i].spin_rate_radps) ==
          Approx(std::abs(aligned[i].spin_rate_radps)).epsilon(1e-12));
    CHECK(std::abs(steering[i].spin_rate_radps) > 0.1);
    CHECK(std::abs(waiting[i].spin_rate_radps) < 1e-6);
  }
}

TEST_CASE("the analytic laws are spelled proportional and screw, and nothing else",
          "[agents][analytic]") {
  for (const AnalyticLaw law : {AnalyticLaw::kProportional, AnalyticLaw::kScrew}) {
    AnalyticLaw parsed =
        law == AnalyticLaw::kScrew ? AnalyticLaw::kProportional : AnalyticLaw::kScrew;
    CHECK(Parse(ToString(law), &parsed));
    CHECK(parsed == law);
  }
  AnalyticLaw law = AnalyticLaw::kScrew;
  CHECK_FALSE(Parse("Screw", &law));
  CHECK(law == AnalyticLaw::kScrew);
}

TEST_CASE("analytic gains outside 0 to 100 per second are refused with their key",
          "[agents][analytic]") {
  std::string error;
  CHECK(AnalyticGains{1.0, 1.0}.Validate(&error));
  CHECK_FALSE(AnalyticGains{0.0, 1.0}.Validate(&error));
  CHECK(error.find("position_gain_per_s") != std::string::npos);
  CHECK_FALSE(AnalyticGains{1.0, std::nan("")}.Validate(&error));
  CHECK(error.find("heading_gain_per_s") != std::string::npos);
  CHECK_FALSE(AnalyticGains{1.0, 250.0}.Validate(&error));
}

}  // namespace serl
