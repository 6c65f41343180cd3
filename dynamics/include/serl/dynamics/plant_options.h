#pragma once

#include <array>
#include <string>

#include "serl/kinematics/robot_params.h"
#include "serl/kinematics/wheel.h"

namespace serl {

// How the simulated robot differs from the robot file the controller believes in: parameter
// mismatch, motor faults and sensor noise (docs/design.md "Dynamics"). Defaults: none.
struct PlantOptions {
  std::array<double, kNumWheels> radius_scale{1.0, 1.0, 1.0, 1.0};  // true r_i / file's r_i
  std::array<double, kNumWheels> steer_offset_rad{};                // added to the file's δ_i
  // Drive torque of each wheel relative to the file's limit: 0 = dead motor (the wheel rolls
  // freely), between 0 and 1 = weak motor.
  std::array<double, kNumWheels> drive_torque_scale{1.0, 1.0, 1.0, 1.0};
  double friction_scale{1.0};  // multiplies the contact friction coefficient (ODE only)
  // Kinematic simulator only (ODE has the dynamics): the body's velocity changes no faster than
  // the drive motors push the robot's mass (DriveAccelerationMps2), instead of at once.
  bool torque_limited_acceleration{false};

  // Zero-mean Gaussian noise on what the sensors report.
  double pose_noise_m{0.0};      // std of x and y
  double pose_noise_rad{0.0};    // std of θ
  double steer_noise_rad{0.0};   // std of each encoder's β_i
  double spin_noise_radps{0.0};  // std of each encoder's φ̇_i

  bool Validate(std::string* error) const;
  bool HasSensorNoise() const;
};

// The robot as it really is under `options`: the file's radii scaled, offsets added.
RobotParams TrueRobot(const RobotParams& robot_file, const PlantOptions& options);

}  // namespace serl
