#include "serl/kinematics/robot_params.h"

#include <string>

#include "serl/kinematics/angle.h"
#include "serl/kinematics/validate.h"

namespace serl {

bool RobotParams::Validate(std::string* error) const {
  const bool scalars_ok =
      CheckPositive(error, "chassis.length_m", chassis.length_m) &&
      CheckPositive(error, "chassis.width_m", chassis.width_m) &&
      CheckPositive(error, "chassis.height_m", chassis.height_m) &&
      CheckPositive(error, "chassis.mass_kg", chassis.mass_kg) &&
      CheckPositive(error, "wheel_body.mass_kg", wheel_body.mass_kg) &&
      CheckPositive(error, "wheel_body.width_m", wheel_body.width_m) &&
      CheckPositive(error, "limits.wheel_speed_mps", limits.wheel_speed_mps) &&
      CheckPositive(error, "limits.steer_rate_radps", limits.steer_rate_radps) &&
      CheckPositive(error, "limits.drive_torque_nm", limits.drive_torque_nm) &&
      CheckPositive(error, "limits.steer_torque_nm", limits.steer_torque_nm);
  if (!scalars_ok) return false;

  for (std::size_t i = 0; i < kNumWheels; ++i) {
    const std::string prefix = "wheels." + std::string(kWheelNames[i]) + ".";
    const WheelGeometry& w = wheels[i];
    if (!CheckPositive(error, prefix + "radius_m", w.radius_m) ||
        !CheckInRange(error, prefix + "x_m", w.position_m.x(), -1e3, 1e3) ||
        !CheckInRange(error, prefix + "y_m", w.position_m.y(), -1e3, 1e3) ||
        !CheckInRange(error, prefix + "steer_offset_rad", w.steer_offset_rad, -kPi / 2, kPi / 2))
      return false;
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
