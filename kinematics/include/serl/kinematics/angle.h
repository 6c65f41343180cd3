#pragma once

#include <cmath>
#include <numbers>

namespace serl {

inline constexpr double kPi = std::numbers::pi;

// Wraps an angle to [-π, π). Templated so that Ceres Jets pass through (floor is found by ADL).
template <typename T>
T WrapAngle(const T& angle_rad) {
  using std::floor;
  const double two_pi = 2.0 * kPi;
  return angle_rad - two_pi * floor((angle_rad + kPi) / two_pi);
}

}  // namespace serl
