#pragma once

#include <random>
#include <string>

#include "serl/dynamics/plant_options.h"

namespace serl {

// Domain randomization (`plant.randomize` of a training config): how far each training
// episode's simulated robot may differ from the configured plant. Every spread is drawn
// uniformly and independently per episode; all zero (the default) draws the plant itself.
struct PlantRandomization {
  double radius_scale{0.0};      // each wheel's radius times U(1 − a, 1 + a)
  double steer_offset_rad{0.0};  // each wheel's steering offset plus U(−a, a)
  double friction_scale{0.0};    // contact friction times U(1 − a, 1 + a) (ODE)
  // Sensor noise (1σ) plus U(0, a): the episode's noise level.
  double pose_noise_m{0.0};
  double pose_noise_rad{0.0};
  double steer_noise_rad{0.0};
  double spin_noise_radps{0.0};
  double dead_motor_probability{0.0};  // one wheel, uniformly chosen, without drive torque

  bool Enabled() const;
  // Spreads within what PlantOptions admits for any plant: radius ≤ 0.4, offset ≤ 0.3 rad,
  // friction ≤ 0.9, noise as PlantOptions', probability in [0, 1].
  bool Validate(std::string* error) const;
  // Whether every plant the spreads can draw around `base` is a valid PlantOptions.
  bool ValidateAround(const PlantOptions& base, std::string* error) const;
};

// One episode's plant: `base` with the spreads of `randomization` drawn from `rng` (always the
// same number of draws, so that a resumed stream stays in step). `dead_wheel` is the index of
// the wheel whose motor died, or −1.
PlantOptions DrawPlant(const PlantOptions& base, const PlantRandomization& randomization,
                       std::mt19937_64& rng, int* dead_wheel);

}  // namespace serl
