#pragma once

#include <cmath>
#include <cstdint>
#include <random>

namespace serl {

// Uniform in [0, 1) from the top 53 bits of one draw: unlike std::uniform_real_distribution
// (whose algorithm the standard leaves open), the same on every standard library, so goal
// sets, excitations and training runs are the same wherever they are made.
inline double Uniform01(std::mt19937_64& rng) {
  return static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

// Uniform in [lo, hi). One fused multiply-add, rounded once: the value the shipped goal files
// were drawn with (on an FMA machine), now the same on every instruction set.
inline double UniformIn(std::mt19937_64& rng, double lo, double hi) {
  return std::fma(hi - lo, Uniform01(rng), lo);
}

}  // namespace serl
