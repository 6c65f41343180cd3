#include "serl/kinematics/robot_params.h"

#include <string>

#include "serl/base/validate.h"
#include "serl/kinematics/angle.h"

namespace serl {

namespace {

// Positive, and within what a wheeled mobile robot can be: ODE asserts on worlds far outside
// (1e-9 m wheels, 1e308 kg chassis), and the kinematic model loses meaning there.
bool Plausible(std::string* error, const std::string& key, double value, double lo, double hi) {
  return CheckPositive(error, key, value) && CheckInRange(error, key, value, lo, hi);
}

}  // namespace

bool RobotParams::Validate(std::string* error) const {
  const bool scalars_ok =
      Plausible(error, "chassis.length_m", chassis.length_m, 0.05, 10.0) &&
      Plausible(error, "chassis.width_m", chassis.width_m, 0.05, 10.0) &&
      Plausible(error, "chassis.height_m", chassis.height_m, 0.01, 5.0) &&
      Plausible(error, "chassis.mass_kg", chassis.mass_kg, 0.1, 5000.0) &&
      Plausible(error, "wheel_body.mass_kg", wheel_body.mass_kg, 0.01, 500.0) &&
      Plausible(error, "wheel_body.width_m", wheel_body.width_m, 0.005, 1.0) &&
      Plausible(error, "limits.wheel_speed_mps", limits.wheel_speed_mps, 0.01, 20.0) &&
      Plausible(error, "limits.steer_rate_radps", limits.steer_rate_radps, 0.1, 100.0) &&
      Plausible(error, "limits.drive_torque_nm", limits.drive_torque_nm, 0.01, 1e4) &&
      Plausible(error, "limits.steer_torque_nm", limits.steer_torque_nm, 0.01, 1e4);
  if (!scalars_ok) return false;

  for (std::size_t i = 0; i < kNumWheels; ++i) {
    const std::string prefix = "wheels." + std::string(kWheelNames[i]) + ".";
    const WheelGeometry& w = wheels[i];
    // Wheels within a metre of the chassis outline.
    const double reach_x = chassis.length_m / 2 + 1.0, reach_y = chassis.width_m / 2 + 1.0;
    if (!Plausible(error, prefix + "radius_m", w.radius_m, 0.01, 2.0) ||
        !CheckInRange(error, prefix + "x_m", w.position_m.x(), -reach_x, reach_x) ||
        !CheckInRange(error, prefix + "y_m", w.position_m.y(), -reach_y, reach_y) ||
        !CheckInRange(error, prefix + "steer_offset_rad", w.steer_offset_rad, -kPi / 2, kPi / 2))
      return false;
    // Off the centre by at least a radius: a wheel at the centre cannot turn the robot.
    if (w.position_m.norm() < w.radius_m) {
      return ValidationFailure(error, prefix + "x_m",
                               "a position at least r_" + std::string(kWheelNames[i]) +
                                   " from the body origin; distance",
                               w.position_m.norm());
    }
    // Four distinct wheel positions at least the sum of two radii apart: else the wheels would
    // overlap and the forward kinematics' 8×3 matrix could lose rank.
    for (std::size_t j = 0; j < i; ++j) {
      const double gap = (w.position_m - wheels[j].position_m).norm();
      if (gap < w.radius_m + wheels[j].radius_m) {
        return ValidationFailure(error, prefix + "x_m",
                                 "a position at least r_" + std::string(kWheelNames[i]) + " + r_" +
                                     std::string(kWheelNames[j]) + " from wheels." +
                                     std::string(kWheelNames[j]) + "; distance",
                                 gap);
      }
    }
  }
  return true;
}

}  // namespace serl
