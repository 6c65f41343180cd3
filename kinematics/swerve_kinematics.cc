#include "serl/kinematics/swerve_kinematics.h"

#include <algorithm>
#include <cmath>

#include "serl/kinematics/angle.h"

namespace serl {
namespace {

// Below this contact speed a wheel's direction is undefined; it keeps its steer.
constexpr double kStandstillSpeed_mps = 1e-9;

}  // namespace

SwerveKinematics::SwerveKinematics(const RobotParams& robot)
    : robot_(robot), wheel_params_(WheelParamsOf(robot)) {}

Eigen::Vector2d SwerveKinematics::ContactVelocity(const Twist2& V, std::size_t wheel) const {
  const Eigen::Vector2d& p = robot_.wheels[wheel].position_m;
  return {V.vx_mps - V.omega_radps * p.y(), V.vy_mps + V.omega_radps * p.x()};
}

Eigen::Vector2d SwerveKinematics::ContactVelocity(const WheelState& state,
                                                  std::size_t wheel) const {
  const std::array<double, 2> u = MeasuredContactVelocity(wheel_params_[wheel], state);
  return {u[0], u[1]};
}

double SwerveKinematics::MaxWheelSpeed(const Twist2& V) const {
  double max_speed = 0.0;
  for (std::size_t i = 0; i < kNumWheels; ++i)
    max_speed = std::max(max_speed, ContactVelocity(V, i).norm());
  return max_speed;
}

Twist2 SwerveKinematics::Desaturate(const Twist2& V) const {
  const double max_speed = MaxWheelSpeed(V);
  const double limit = robot_.limits.wheel_speed_mps;
  if (max_speed <= limit) return V;
  return Scaled(V, limit / max_speed);
}

WheelCommand ToWheelCommand(const Eigen::Vector2d& v, const WheelGeometry& geometry,
                            double current_steer_rad, bool allow_flip) {
  const double speed = v.norm();
  if (speed < kStandstillSpeed_mps) return {current_steer_rad, 0.0};
  // Eq. (K2): encoder angle = true direction − offset; spin rate = speed / r_i.
  double steer = WrapAngle(std::atan2(v.y(), v.x()) - geometry.steer_offset_rad);
  double spin = speed / geometry.radius_m;
  if (allow_flip && std::abs(WrapAngle(steer - current_steer_rad)) > kPi / 2.0) {
    steer = WrapAngle(steer + kPi);
    spin = -spin;
  }
  return {steer, spin};
}

WheelCommands SwerveKinematics::ToWheelCommands(
    const Twist2& V, const std::array<double, kNumWheels>& current_steer_rad,
    bool allow_flip) const {
  WheelCommands commands;
  for (std::size_t i = 0; i < kNumWheels; ++i) {
    commands[i] =
        ToWheelCommand(ContactVelocity(V, i), robot_.wheels[i], current_steer_rad[i], allow_flip);
  }
  return commands;
}

WheelCommands SwerveKinematics::ToWheelCommandsFrom(const Twist2& V, const WheelStates& measured,
                                                    bool allow_flip) const {
  std::array<double, kNumWheels> steer;
  for (std::size_t i = 0; i < kNumWheels; ++i) steer[i] = measured[i].steer_rad;
  return ToWheelCommands(V, steer, allow_flip);
}

ForwardKinematicsResult SwerveKinematics::ToBodyTwist(const WheelStates& states) const {
  const Twist2 twist = LeastSquaresTwist(wheel_params_, states);
  double squared_residual = 0.0;
  for (std::size_t i = 0; i < kNumWheels; ++i)
    squared_residual += (ContactVelocity(twist, i) - ContactVelocity(states[i], i)).squaredNorm();
  return {twist, std::sqrt(squared_residual)};
}

}  // namespace serl
