#include "serl/dynamics/plant_options.h"

#include "serl/base/validate.h"
#include "serl/kinematics/angle.h"

namespace serl {

bool PlantOptions::Validate(std::string* error) const {
  for (std::size_t i = 0; i < kNumWheels; ++i) {
    const std::string wheel(kWheelNames[i]);
    if (!CheckInRange(error, "radius_scale." + wheel, radius_scale[i], 0.5, 2.0) ||
        !CheckInRange(error, "steer_offset_rad." + wheel, steer_offset_rad[i], -kPi / 4, kPi / 4) ||
        !CheckInRange(error, "drive_torque_scale." + wheel, drive_torque_scale[i], 0.0, 1.0))
      return false;
  }
  // Sensor noise (1σ) beyond these is no sensor: a 1e308 m pose noise made NaN observations.
  return CheckInRange(error, "friction_scale", friction_scale, 0.05, 10.0) &&
         CheckInRange(error, "pose_noise_m", pose_noise_m, 0.0, 1.0) &&
         CheckInRange(error, "pose_noise_rad", pose_noise_rad, 0.0, kPi) &&
         CheckInRange(error, "steer_noise_rad", steer_noise_rad, 0.0, kPi) &&
         CheckInRange(error, "spin_noise_radps", spin_noise_radps, 0.0, 100.0);
}

bool PlantOptions::HasSensorNoise() const {
  return pose_noise_m > 0.0 || pose_noise_rad > 0.0 || steer_noise_rad > 0.0 ||
         spin_noise_radps > 0.0;
}

RobotParams TrueRobot(const RobotParams& robot_file, const PlantOptions& options) {
  RobotParams truth = robot_file;
  for (std::size_t i = 0; i < kNumWheels; ++i) {
    truth.wheels[i].radius_m *= options.radius_scale[i];
    truth.wheels[i].steer_offset_rad += options.steer_offset_rad[i];
  }
  return truth;
}

}  // namespace serl
