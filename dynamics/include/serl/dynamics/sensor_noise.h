#pragma once

#include <cstdint>
#include <random>

#include "serl/dynamics/plant_options.h"
#include "serl/dynamics/simulator.h"

namespace serl {

// Adds PlantOptions' sensor noise to a true state, from a generator seeded at each reset so that
// an episode's noise depends only on its seed.
class SensorNoise {
 public:
  explicit SensorNoise(const PlantOptions& options) : options_(options) {}

  void Reset(std::uint64_t seed) { rng_.seed(seed); }
  SimState Measure(const SimState& truth);

 private:
  double Draw(double stddev);

  PlantOptions options_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_;
};

}  // namespace serl
