#include "serl/dynamics/twist_drive.h"

#include <catch2/catch.hpp>
#include <cmath>

#include "serl/dynamics/kinematic_simulator.h"
#include "serl/kinematics/angle.h"

namespace serl {
namespace {

TEST_CASE("DriveTwist samples every control period and reaches the twist after steering",
          "[dynamics][drive]") {
  const RobotParams robot;
  const SwerveKinematics kinematics(robot);
  KinematicSimulator sim(robot);
  const Twist2 V{0.3, 0.2, 0.0};  // a crab: every wheel steers to atan2(0.2, 0.3) first
  const std::vector<DriveSample> run = DriveTwist(sim, kinematics, V, 3.0, 0.05);
  REQUIRE(run.size() == 61);
  CHECK(run[0].t_s == 0.0);
  CHECK(run[0].state.pose.x_m == 0.0);
  CHECK(run[60].t_s == Approx(3.0));
  // A command drives only when every wheel it was computed from (the previous sample) was
  // within 0.1 rad of its steer (SteerThenDrive); the first ones only steer.
  CHECK(run[1].commands[0].spin_rate_radps == 0.0);
  int driving = 0;
  for (std::size_t k = 1; k < run.size(); ++k) {
    bool drives = false, aligned = true;
    for (std::size_t i = 0; i < kNumWheels; ++i) {
      drives = drives || run[k].commands[i].spin_rate_radps != 0.0;
      aligned = aligned && std::abs(WrapAngle(run[k].commands[i].steer_rad -
                                              run[k - 1].state.wheels[i].steer_rad)) <= 0.1;
    }
    if (drives) CHECK(aligned);
    driving += drives;
  }
  CHECK(driving > 40);
  // At the end the body moves with V, in the direction V points.
  const SimState& end = run.back().state;
  CHECK(end.twist.vx_mps == Approx(0.3).margin(0.01));
  CHECK(end.twist.vy_mps == Approx(0.2).margin(0.01));
  CHECK(std::abs(end.pose.theta_rad) < 1e-6);
  CHECK(std::atan2(end.pose.y_m, end.pose.x_m) == Approx(std::atan2(0.2, 0.3)).margin(0.02));
}

}  // namespace
}  // namespace serl
