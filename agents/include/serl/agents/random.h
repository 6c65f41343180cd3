#pragma once

#include <Eigen/Core>
#include <array>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>
#include <string>

#include "serl/base/uniform_random.h"

namespace serl {

// The one generator type of every learning component. Its state is a checkpointable string.
using Rng = std::mt19937_64;

// Uniform01 (uniform_random.h): stateless, so the engine state alone determines later draws.

// Box–Muller's standard normal from u1 in (0, 1] and u2 in [0, 1).
inline double BoxMuller(double u1, double u2) {
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

// The two uniforms of one StandardNormal, drawn in its order, so that the transform may run
// later (or on another thread) with the same bits: StandardNormal(rng) ==
// BoxMuller(u[0], u[1]) for u = BoxMullerUniforms(rng) from the same engine state.
inline std::array<double, 2> BoxMullerUniforms(Rng& rng) {
  const double u1 = 1.0 - Uniform01(rng);  // (0, 1]: log is finite
  return {u1, Uniform01(rng)};
}

// Standard normal by Box–Muller, drawing two uniforms per call and keeping no cached second
// value, so that the engine state alone determines every later draw (exact resume).
inline double StandardNormal(Rng& rng) {
  const std::array<double, 2> u = BoxMullerUniforms(rng);
  return BoxMuller(u[0], u[1]);
}

// Every entry of `m` (an Eigen matrix, already sized) drawn from N(0, σ²), in storage order.
template <typename Matrix>
void FillNormal(Matrix& m, double sigma, Rng& rng) {
  using Scalar = typename Matrix::Scalar;
  for (Eigen::Index k = 0; k < m.size(); ++k)
    m.data()[k] = static_cast<Scalar>(sigma * StandardNormal(rng));
}

// Uniform integer in [0, n) (n > 0), by Lemire's multiply-shift (bias < 2^-64 · n).
inline std::uint64_t UniformIndex(Rng& rng, std::uint64_t n) {
  return static_cast<std::uint64_t>((static_cast<unsigned __int128>(rng()) * n) >> 64);
}

}  // namespace serl
