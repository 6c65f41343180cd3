#include "serl/dynamics/sensor_noise.h"

#include "serl/kinematics/angle.h"

namespace serl {

double SensorNoise::Draw(double stddev) { return stddev > 0.0 ? stddev * normal_(rng_) : 0.0; }

SimState SensorNoise::Measure(const SimState& truth) {
  if (!options_.HasSensorNoise()) return truth;
  SimState measured = truth;
  measured.pose.x_m += Draw(options_.pose_noise_m);
  measured.pose.y_m += Draw(options_.pose_noise_m);
  measured.pose.theta_rad = WrapAngle(measured.pose.theta_rad + Draw(options_.pose_noise_rad));
  for (WheelState& wheel : measured.wheels) {
    wheel.steer_rad = WrapAngle(wheel.steer_rad + Draw(options_.steer_noise_rad));
    wheel.spin_rate_radps += Draw(options_.spin_noise_radps);
  }
  return measured;
}

}  // namespace serl
