#include "serl/dynamics/drive_acceleration.h"

namespace serl {

double DriveAccelerationMps2(const RobotParams& robot,
                             const std::array<double, kNumWheels>& drive_torque_scale) {
  double push_n = 0.0;
  for (std::size_t i = 0; i < kNumWheels; ++i)
    push_n += drive_torque_scale[i] * robot.limits.drive_torque_nm / robot.wheels[i].radius_m;
  const double wheel_kg = robot.wheel_body.mass_kg;
  return push_n / (robot.chassis.mass_kg + kNumWheels * (wheel_kg + 0.5 * wheel_kg));
}

}  // namespace serl
