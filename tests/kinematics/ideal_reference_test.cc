#include "serl/kinematics/ideal_reference.h"

#include <catch2/catch.hpp>
#include <random>

namespace serl {
namespace {

TEST_CASE("The ideal CoM velocity points at the goal and respects the wheel limits",
          "[kinematics]") {
  const RobotParams robot;
  const SwerveKinematics kinematics(robot);
  const IdealReferenceConfig config;
  std::mt19937_64 rng(21);
  std::uniform_real_distribution<double> u(-4.0, 4.0), angle(-kPi, kPi);
  for (int k = 0; k < 1000; ++k) {
    const Pose2 X_WR{u(rng), u(rng), angle(rng)};
    const Pose2 X_WG{u(rng), u(rng), angle(rng)};
    const Twist2 V = IdealTwist(X_WR, X_WG, kinematics, config);
    const Pose2 X_RG = Between(X_WR, X_WG);
    // Parallel and same sense as p_RG.
    REQUIRE(V.vx_mps * X_RG.y_m - V.vy_mps * X_RG.x_m == Approx(0.0).margin(1e-12));
    REQUIRE(V.vx_mps * X_RG.x_m + V.vy_mps * X_RG.y_m >= 0.0);
    // Turns toward the goal heading.
    REQUIRE(V.omega_radps * X_RG.theta_rad >= 0.0);
    REQUIRE(kinematics.MaxWheelSpeed(V) <= robot.limits.wheel_speed_mps * (1 + 1e-12));
  }
}

TEST_CASE("The ideal motion slows down near the goal and stops on it", "[kinematics]") {
  const SwerveKinematics kinematics(RobotParams{});
  const IdealReferenceConfig config;  // slows below 0.5 m and 0.5 rad
  // Far, heading already right: full speed straight ahead, no rotation.
  const Twist2 far = IdealTwist(Pose2{}, Pose2{3.0, 0.0, 0.0}, kinematics, config);
  CHECK(far.vx_mps == Approx(1.0));
  CHECK(far.omega_radps == 0.0);
  // At 0.25 m: half speed.
  const Twist2 near = IdealTwist(Pose2{}, Pose2{0.0, 0.25, 0.0}, kinematics, config);
  CHECK(near.vy_mps == Approx(0.5));
  // Heading error 0.25 rad at the goal position: half the maximum yaw rate v_max / b_max.
  const Twist2 turn = IdealTwist(Pose2{}, Pose2{0.0, 0.0, -0.25}, kinematics, config);
  CHECK(turn.omega_radps == Approx(-0.5 * MaxYawRate(RobotParams{})));
  CHECK(MaxYawRate(RobotParams{}) == Approx(1.0 / std::hypot(0.30, 0.25)));
  const Twist2 on_goal = IdealTwist(Pose2{1, 2, 3}, Pose2{1, 2, 3}, kinematics, config);
  CHECK(on_goal.vx_mps == 0.0);
  CHECK(on_goal.vy_mps == 0.0);
  CHECK(on_goal.omega_radps == 0.0);
}

TEST_CASE("Translation and rotation share the wheel speed through one scale", "[kinematics]") {
  const SwerveKinematics kinematics(RobotParams{});
  const Twist2 both = IdealTwist(Pose2{}, Pose2{3.0, 0.0, 2.0}, kinematics, IdealReferenceConfig{});
  // Unscaled it would be (1, 0, ω_max): too fast for the outer wheels, so both parts shrink by
  // the same factor and the fastest wheel sits at the limit.
  CHECK(kinematics.MaxWheelSpeed(both) == Approx(1.0));
  CHECK(both.omega_radps / both.vx_mps == Approx(MaxYawRate(RobotParams{})));
}

TEST_CASE("Config validation names the bad key", "[kinematics]") {
  IdealReferenceConfig config;
  config.slow_down_angle_rad = -1.0;
  std::string error;
  CHECK_FALSE(config.Validate(&error));
  CHECK(error.find("slow_down_angle_rad") == 0);
  RobotParams robot;
  robot.wheels[2].radius_m = 0.0;
  CHECK_FALSE(robot.Validate(&error));
  CHECK(error.find("wheels.rl.radius_m") == 0);
  robot = RobotParams{};
  robot.wheels[1].position_m = robot.wheels[0].position_m;
  CHECK_FALSE(robot.Validate(&error));
  CHECK(error.find("wheels.fr.x_m") == 0);
  CHECK(RobotParams{}.Validate(&error));
}

}  // namespace
}  // namespace serl
