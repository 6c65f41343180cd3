#pragma once

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <string_view>

namespace serl {

// Wheels are indexed 0..3 as front-left, front-right, rear-left, rear-right everywhere (arrays,
// observation, CSV columns).
inline constexpr std::size_t kNumWheels = 4;

// Short names used as YAML keys and CSV column prefixes.
inline constexpr std::array<std::string_view, kNumWheels> kWheelNames = {"fl", "fr", "rl", "rr"};

// What the motors are told. The steering angle is the encoder's (paper β_i); the robot file's
// steering offset says how the true wheel direction differs from it.
struct WheelCommand {
  double steer_rad{0.0};        // β_i, encoder angle, CCW from the body x axis
  double spin_rate_radps{0.0};  // φ̇_i, positive rolls the wheel toward its steering direction
  // The drive motor off: the wheel coasts, turned by the ground under it (its encoder still
  // reads), and spin_rate_radps is ignored. Calibration drags a coasting wheel at an angle to
  // its motion: its encoder then measures its true direction (kinematics/README.md K9).
  bool coasting{false};
};

// What the wheel encoders report; same fields and signs as WheelCommand.
struct WheelState {
  double steer_rad{0.0};
  double spin_rate_radps{0.0};
};

using WheelCommands = std::array<WheelCommand, kNumWheels>;
using WheelStates = std::array<WheelState, kNumWheels>;

// Geometry of one wheel module, the parameters that calibration fits.
struct WheelGeometry {
  Eigen::Vector2d position_m{0.0, 0.0};  // p_RWi: steering axis in the body frame (b_i, α_i)
  double radius_m{0.1};                  // r_i
  double steer_offset_rad{0.0};          // true wheel direction minus the encoder's β_i
};

}  // namespace serl
