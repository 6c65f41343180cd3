#pragma once

#include <array>
#include <cmath>

#include "serl/kinematics/pose2.h"
#include "serl/kinematics/robot_params.h"
#include "serl/kinematics/wheel.h"

namespace serl {

// The four numbers of one wheel module that forward kinematics depends on and calibration fits
// (WheelGeometry's), in one scalar type so that Ceres Jets can flow through (K1) and (K3).
template <typename T>
struct WheelParamsT {
  T x_m;               // p_RWi, x
  T y_m;               // p_RWi, y
  T radius_m;          // r_i
  T steer_offset_rad;  // δ_i
};

template <typename T>
using WheelParamSet = std::array<WheelParamsT<T>, kNumWheels>;

inline WheelParamSet<double> WheelParamsOf(const RobotParams& robot) {
  WheelParamSet<double> set;
  for (std::size_t i = 0; i < kNumWheels; ++i) {
    const WheelGeometry& g = robot.wheels[i];
    set[i] = {g.position_m.x(), g.position_m.y(), g.radius_m, g.steer_offset_rad};
  }
  return set;
}

// Eq. (K1) for a measured wheel: r_i φ̇_i along the true direction β_i + δ_i.
template <typename T>
std::array<T, 2> MeasuredContactVelocity(const WheelParamsT<T>& wheel, const WheelState& state) {
  using std::cos;
  using std::sin;
  const T direction = state.steer_rad + wheel.steer_offset_rad;
  const T speed = wheel.radius_m * state.spin_rate_radps;
  return {speed * cos(direction), speed * sin(direction)};
}

// Eq. (K3): t̂ = argmin_t ‖A t − u‖₂ through the normal equations AᵀA t = Aᵀu, whose 3×3 matrix
// has a closed form in the wheel positions (kinematics/README.md), solved by elimination so
// that the same code serves doubles and Jets. AᵀA is well conditioned for any robot whose
// wheels are not all on one point.
template <typename T>
Twist2T<T> LeastSquaresTwist(const WheelParamSet<T>& wheels, const WheelStates& states) {
  T sx(0.0), sy(0.0), srr(0.0), bx(0.0), by(0.0), bw(0.0);
  for (std::size_t i = 0; i < kNumWheels; ++i) {
    const WheelParamsT<T>& w = wheels[i];
    const std::array<T, 2> u = MeasuredContactVelocity(w, states[i]);
    sx += w.x_m;
    sy += w.y_m;
    srr += w.x_m * w.x_m + w.y_m * w.y_m;
    bx += u[0];
    by += u[1];
    bw += w.x_m * u[1] - w.y_m * u[0];
  }
  const double n = static_cast<double>(kNumWheels);
  // AᵀA = [n 0 −sy; 0 n sx; −sy sx srr], Aᵀu = (bx, by, bw): the first two rows give v_x, v_y
  // in terms of ω, the third then gives ω.
  const T omega = (n * bw + sy * bx - sx * by) / (n * srr - sx * sx - sy * sy);
  return {(bx + sy * omega) / n, (by - sx * omega) / n, omega};
}

}  // namespace serl
