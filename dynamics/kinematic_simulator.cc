#include "serl/dynamics/kinematic_simulator.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>

#include "serl/dynamics/drive_acceleration.h"
#include "serl/kinematics/angle.h"

namespace serl {

KinematicSimulator::KinematicSimulator(const RobotParams& robot_file, const PlantOptions& options,
                                       double physics_dt_s)
    : robot_file_(robot_file),
      true_robot_(TrueRobot(robot_file, options)),
      options_(options),
      physics_dt_s_(physics_dt_s),
      contact_points_(robot_file),
      acceleration_mps2_(DriveAccelerationMps2(true_robot_, options.drive_torque_scale)),
      noise_(options) {
  Reset(Pose2{}, 0);
}

void KinematicSimulator::SetPlant(const PlantOptions& options) {
  true_robot_ = TrueRobot(robot_file_, options);
  options_ = options;
  acceleration_mps2_ = DriveAccelerationMps2(true_robot_, options.drive_torque_scale);
  noise_ = SensorNoise(options);
}

void KinematicSimulator::Reset(const Pose2& start, std::uint64_t seed) {
  truth_ = SimState{};
  truth_.pose = start;
  // Wheels physically straight: the encoders read minus the true offset.
  for (std::size_t i = 0; i < kNumWheels; ++i)
    truth_.wheels[i].steer_rad = -true_robot_.wheels[i].steer_offset_rad;
  for (std::size_t i = 0; i < kNumWheels; ++i) commands_[i] = {truth_.wheels[i].steer_rad, 0.0};
  noise_.Reset(seed);
  measured_ = noise_.Measure(truth_);
}

void KinematicSimulator::Command(const WheelCommands& commands) { commands_ = commands; }

void KinematicSimulator::Advance(double dt_s) {
  for (int k = PhysicsStepsIn(dt_s, physics_dt_s_); k > 0; --k) PhysicsStep();
  measured_ = noise_.Measure(truth_);
}

void KinematicSimulator::PhysicsStep() {
  const double max_steer_step = true_robot_.limits.steer_rate_radps * physics_dt_s_;
  // Least squares (K3) written per wheel in its rolling/sideways directions, so a free-rolling
  // wheel can drop its rolling equation: N t = b with N = Σ Jᵀ J, b = Σ Jᵀ u.
  Eigen::Matrix3d normal = Eigen::Matrix3d::Zero();
  Eigen::Vector3d rhs = Eigen::Vector3d::Zero();
  std::array<Eigen::RowVector3d, kNumWheels> rolling_rows;
  for (std::size_t i = 0; i < kNumWheels; ++i) {
    WheelState& wheel = truth_.wheels[i];
    const WheelGeometry& g = true_robot_.wheels[i];
    wheel.steer_rad =
        WrapAngle(wheel.steer_rad + std::clamp(WrapAngle(commands_[i].steer_rad - wheel.steer_rad),
                                               -max_steer_step, max_steer_step));
    const double direction = wheel.steer_rad + g.steer_offset_rad;
    const Eigen::RowVector2d rolling(std::cos(direction), std::sin(direction));
    const Eigen::RowVector2d sideways(-rolling.y(), rolling.x());
    Eigen::Matrix<double, 2, 3> A_i;  // eq. (K1) rows of wheel i
    A_i << 1.0, 0.0, -g.position_m.y(), 0.0, 1.0, g.position_m.x();
    const Eigen::RowVector3d sideways_row = sideways * A_i;
    rolling_rows[i] = rolling * A_i;
    normal += sideways_row.transpose() * sideways_row;
    if (Driven(i)) {
      const double spin_limit = robot_file_.limits.wheel_speed_mps / robot_file_.wheels[i].radius_m;
      wheel.spin_rate_radps = std::clamp(commands_[i].spin_rate_radps, -spin_limit, spin_limit);
      normal += rolling_rows[i].transpose() * rolling_rows[i];
      rhs += rolling_rows[i].transpose() * (g.radius_m * wheel.spin_rate_radps);
    }
  }
  const Eigen::Vector3d t = AccelerationLimited(normal.ldlt().solve(rhs));
  truth_.twist = {t.x(), t.y(), t.z()};
  // A free-rolling wheel turns with the ground under it.
  for (std::size_t i = 0; i < kNumWheels; ++i) {
    if (!Driven(i))
      truth_.wheels[i].spin_rate_radps = rolling_rows[i].dot(t) / true_robot_.wheels[i].radius_m;
  }
  truth_.pose = Integrate(truth_.pose, truth_.twist, physics_dt_s_);
}

Eigen::Vector3d KinematicSimulator::AccelerationLimited(const Eigen::Vector3d& target) const {
  if (!options_.torque_limited_acceleration) return target;
  const Eigen::Vector3d now(truth_.twist.vx_mps, truth_.twist.vy_mps, truth_.twist.omega_radps);
  const Eigen::Vector3d change = target - now;
  const double fastest = contact_points_.MaxWheelSpeed({change.x(), change.y(), change.z()});
  const double allowed = acceleration_mps2_ * physics_dt_s_;
  return fastest > allowed ? Eigen::Vector3d(now + change * (allowed / fastest)) : target;
}

bool KinematicSimulator::Driven(std::size_t wheel) const {
  return options_.drive_torque_scale[wheel] > 0.0 && !commands_[wheel].coasting;
}

bool KinematicSimulator::Healthy() const { return UnhealthyReason().empty(); }

std::string KinematicSimulator::UnhealthyReason() const {
  const Pose2& p = truth_.pose;
  if (!std::isfinite(p.x_m) || !std::isfinite(p.y_m) || !std::isfinite(p.theta_rad))
    return "non-finite pose";
  return {};
}

}  // namespace serl
