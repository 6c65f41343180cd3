#include "serl/kinematics/minimum_time_bound.h"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>

namespace serl {
namespace {

// Where wheel `w`'s contact point is when the robot's CoM is at X_WR.
Eigen::Vector2d ContactPoint(const Pose2& X_WR, const WheelGeometry& w) {
  const Pose2 contact = Compose(X_WR, Pose2{w.position_m.x(), w.position_m.y(), 0.0});
  return {contact.x_m, contact.y_m};
}

}  // namespace

double MinimumTimeBoundS(const RobotParams& robot, const Pose2& X_WS, const Pose2& X_WG,
                         const GoalTolerance& tolerance) {
  // Eq. (K10). An end pose within the tolerance puts wheel i's contact point at most
  // ε_lin + 2 b_i sin(ε_ang / 2) (a shift, then a rotation by ε_ang about the CoM) from where the
  // goal itself puts it, so that much of the distance may be saved.
  const double half_angle = std::min(tolerance.angle_rad, kPi) / 2.0;
  double longest_m = 0.0;
  for (const WheelGeometry& w : robot.wheels) {
    const double slack_m = tolerance.distance_m + 2.0 * w.position_m.norm() * std::sin(half_angle);
    const double distance_m = (ContactPoint(X_WG, w) - ContactPoint(X_WS, w)).norm();
    longest_m = std::max(longest_m, distance_m - slack_m);
  }
  return longest_m / robot.limits.wheel_speed_mps;
}

}  // namespace serl
