#include "serl/dynamics/plant_randomization.h"

#include <algorithm>
#include <string>

#include "serl/base/uniform_random.h"
#include "serl/base/validate.h"
#include "serl/kinematics/angle.h"

namespace serl {

bool PlantRandomization::Enabled() const {
  return radius_scale > 0.0 || steer_offset_rad > 0.0 || friction_scale > 0.0 ||
         pose_noise_m > 0.0 || pose_noise_rad > 0.0 || steer_noise_rad > 0.0 ||
         spin_noise_radps > 0.0 || dead_motor_probability > 0.0;
}

bool PlantRandomization::Validate(std::string* error) const {
  return CheckInRange(error, "radius_scale", radius_scale, 0.0, 0.4) &&
         CheckInRange(error, "steer_offset_rad", steer_offset_rad, 0.0, 0.3) &&
         CheckInRange(error, "friction_scale", friction_scale, 0.0, 0.9) &&
         CheckInRange(error, "pose_noise_m", pose_noise_m, 0.0, 0.5) &&
         CheckInRange(error, "pose_noise_rad", pose_noise_rad, 0.0, kPi / 2) &&
         CheckInRange(error, "steer_noise_rad", steer_noise_rad, 0.0, kPi / 2) &&
         CheckInRange(error, "spin_noise_radps", spin_noise_radps, 0.0, 50.0) &&
         CheckInRange(error, "dead_motor_probability", dead_motor_probability, 0.0, 1.0);
}

bool PlantRandomization::ValidateAround(const PlantOptions& base, std::string* error) const {
  // The farthest plants the spreads can draw, each as PlantOptions must be.
  for (double side : {-1.0, 1.0}) {
    PlantOptions extreme = base;
    for (std::size_t i = 0; i < kNumWheels; ++i) {
      extreme.radius_scale[i] *= 1.0 + side * radius_scale;
      extreme.steer_offset_rad[i] += side * steer_offset_rad;
    }
    extreme.friction_scale *= 1.0 + side * friction_scale;
    if (side > 0) {
      extreme.pose_noise_m += pose_noise_m;
      extreme.pose_noise_rad += pose_noise_rad;
      extreme.steer_noise_rad += steer_noise_rad;
      extreme.spin_noise_radps += spin_noise_radps;
    }
    std::string why;
    if (!extreme.Validate(&why)) {
      if (error != nullptr) *error = "the spreads take the plant out of bounds: " + why;
      return false;
    }
  }
  return true;
}

PlantOptions DrawPlant(const PlantOptions& base, const PlantRandomization& r, std::mt19937_64& rng,
                       int* dead_wheel) {
  auto uniform = [&rng](double lo, double hi) { return UniformIn(rng, lo, hi); };
  PlantOptions plant = base;
  for (std::size_t i = 0; i < kNumWheels; ++i) {
    plant.radius_scale[i] *= uniform(1.0 - r.radius_scale, 1.0 + r.radius_scale);
    plant.steer_offset_rad[i] += uniform(-r.steer_offset_rad, r.steer_offset_rad);
  }
  plant.friction_scale *= uniform(1.0 - r.friction_scale, 1.0 + r.friction_scale);
  plant.pose_noise_m += uniform(0.0, r.pose_noise_m);
  plant.pose_noise_rad += uniform(0.0, r.pose_noise_rad);
  plant.steer_noise_rad += uniform(0.0, r.steer_noise_rad);
  plant.spin_noise_radps += uniform(0.0, r.spin_noise_radps);
  const bool dies = uniform(0.0, 1.0) < r.dead_motor_probability;
  const int wheel =
      std::min(static_cast<int>(uniform(0.0, kNumWheels)), static_cast<int>(kNumWheels) - 1);
  *dead_wheel = dies ? wheel : -1;
  if (dies) plant.drive_torque_scale[static_cast<std::size_t>(wheel)] = 0.0;
  return plant;
}

}  // namespace serl
