#pragma once

#include <Eigen/Core>
#include <array>

#include "serl/kinematics/forward_kinematics.h"
#include "serl/kinematics/pose2.h"
#include "serl/kinematics/robot_params.h"
#include "serl/kinematics/wheel.h"

namespace serl {

// Least-squares body twist from the wheels, and how much the wheels disagree with it.
struct ForwardKinematicsResult {
  Twist2 twist;
  double residual_mps{0.0};  // ‖A·t − v‖₂ of eq. (K3): 0 when the wheels agree on one twist
};

// Inverse and forward kinematics of a 4WS4WD robot, kinematics/README.md eqs. (K1)–(K4).
class SwerveKinematics {
 public:
  explicit SwerveKinematics(const RobotParams& robot);

  const RobotParams& robot() const { return robot_; }

  // Eq. (K1): velocity of wheel i's contact point in the body frame for body twist V.
  Eigen::Vector2d ContactVelocity(const Twist2& V, std::size_t wheel) const;

  // Eq. (K1) for a measured wheel: r_i φ̇_i along the true direction β_i + offset_i.
  Eigen::Vector2d ContactVelocity(const WheelState& state, std::size_t wheel) const;

  // Largest |contact velocity| over the wheels.
  double MaxWheelSpeed(const Twist2& V) const;

  // Eq. (K4): V scaled by one factor so that no wheel exceeds limits.wheel_speed_mps; V itself
  // when it already fits. The direction of V never changes.
  Twist2 Desaturate(const Twist2& V) const;

  // Eq. (K2): motor commands that realize V. When allow_flip, a wheel whose target direction is
  // more than π/2 from its current steer is turned the short way and driven backwards (same
  // contact velocity). A wheel with (almost) no speed keeps its current steer.
  WheelCommands ToWheelCommands(const Twist2& V,
                                const std::array<double, kNumWheels>& current_steer_rad,
                                bool allow_flip = true) const;
  // The same, turned from the measured wheels' steering angles.
  WheelCommands ToWheelCommandsFrom(const Twist2& V, const WheelStates& measured,
                                    bool allow_flip = true) const;

  // Eq. (K3): least-squares twist from the eight measured contact-velocity components.
  ForwardKinematicsResult ToBodyTwist(const WheelStates& states) const;

 private:
  RobotParams robot_;
  WheelParamSet<double> wheel_params_;  // robot_'s wheels in the form of (K3)
};

// Eq. (K2) for one wheel: the command that makes its contact point move at v (body frame),
// turned the short way from current_steer_rad when allow_flip.
WheelCommand ToWheelCommand(const Eigen::Vector2d& v, const WheelGeometry& geometry,
                            double current_steer_rad, bool allow_flip);

}  // namespace serl
