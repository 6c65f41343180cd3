#pragma once

#include <array>
#include <string>

#include "serl/kinematics/wheel.h"

namespace serl {

// The numbers are ours (docs/design.md "Robot"); the paper gives none. data/robots/default.yaml
// holds the same values, and a test keeps the two equal.
struct ChassisParams {
  double length_m{0.8};  // along body x
  double width_m{0.6};   // along body y
  double height_m{0.2};
  double mass_kg{40.0};
};

// Inertia of each wheel body (dynamics only; the kinematic model ignores it).
struct WheelBodyParams {
  double mass_kg{2.0};
  double width_m{0.06};
};

struct MotorLimits {
  double wheel_speed_mps{1.0};   // |r_i φ̇_i| at most this
  double steer_rate_radps{4.0};  // |β̇_i| at most this
  double drive_torque_nm{10.0};  // per drive motor; 48 kg to 1 m/s in ~0.1 s on four wheels
  double steer_torque_nm{10.0};  // per steering motor
};

struct RobotParams {
  std::string name{"default"};
  ChassisParams chassis;
  WheelBodyParams wheel_body;
  // Front-left, front-right, rear-left, rear-right (kWheelNames) at (±0.30, ±0.25) m.
  std::array<WheelGeometry, kNumWheels> wheels{{{{0.30, 0.25}, 0.10, 0.0},
                                                {{0.30, -0.25}, 0.10, 0.0},
                                                {{-0.30, 0.25}, 0.10, 0.0},
                                                {{-0.30, -0.25}, 0.10, 0.0}}};
  MotorLimits limits;

  // False with *error naming the offending key (as in the robot file, e.g.
  // "wheels.fl.radius_m") and what was expected.
  bool Validate(std::string* error) const;
};

}  // namespace serl
