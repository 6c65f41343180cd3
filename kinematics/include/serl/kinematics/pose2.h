#pragma once

#include <cmath>

#include "serl/kinematics/angle.h"

namespace serl {

// A planar pose: position of the robot's CoM and its heading in some frame (paper: x, y, θ).
// Following Drake's monogram notation, X_AB is frame B's pose in frame A.
template <typename T>
struct Pose2T {
  T x_m{0.0};        // along A's x axis
  T y_m{0.0};        // along A's y axis (left of x)
  T theta_rad{0.0};  // CCW from A's x axis
};

// A body twist: the robot's velocity expressed in its own frame (x forward, y left).
template <typename T>
struct Twist2T {
  T vx_mps{0.0};       // forward
  T vy_mps{0.0};       // left
  T omega_radps{0.0};  // yaw rate, CCW positive
};

using Pose2 = Pose2T<double>;
using Twist2 = Twist2T<double>;

// V with every component times `factor`: the same motion, faster or slower.
template <typename T>
Twist2T<T> Scaled(const Twist2T<T>& V, T factor) {
  return {V.vx_mps * factor, V.vy_mps * factor, V.omega_radps * factor};
}

// X_AC = X_AB · X_BC.
template <typename T>
Pose2T<T> Compose(const Pose2T<T>& X_AB, const Pose2T<T>& X_BC) {
  using std::cos;
  using std::sin;
  const T c = cos(X_AB.theta_rad);
  const T s = sin(X_AB.theta_rad);
  return {X_AB.x_m + c * X_BC.x_m - s * X_BC.y_m, X_AB.y_m + s * X_BC.x_m + c * X_BC.y_m,
          WrapAngle(X_AB.theta_rad + X_BC.theta_rad)};
}

// X_BC = X_AB⁻¹ · X_AC: where C is seen from B. With B the robot and C the goal this is the
// pose error in the robot frame, X_RG.
template <typename T>
Pose2T<T> Between(const Pose2T<T>& X_AB, const Pose2T<T>& X_AC) {
  using std::cos;
  using std::sin;
  const T c = cos(X_AB.theta_rad);
  const T s = sin(X_AB.theta_rad);
  const T dx = X_AC.x_m - X_AB.x_m;
  const T dy = X_AC.y_m - X_AB.y_m;
  return {c * dx + s * dy, -s * dx + c * dy, WrapAngle(X_AC.theta_rad - X_AB.theta_rad)};
}

// Odometry, kinematics/README.md eq. (K5): the pose reached after holding a constant body
// twist for dt, by the exact SE(2) exponential (not an Euler step, so arcs close exactly).
template <typename T>
Pose2T<T> Integrate(const Pose2T<T>& X_WR, const Twist2T<T>& V, double dt_s) {
  using std::abs;
  using std::cos;
  using std::sin;
  const T dtheta = V.omega_radps * dt_s;
  // sin(dθ)/dθ and (1 - cos dθ)/dθ, with their Taylor series near dθ = 0.
  T a, b;
  if (abs(dtheta) < 1e-6) {
    a = 1.0 - dtheta * dtheta / 6.0;
    b = dtheta / 2.0;
  } else {
    a = sin(dtheta) / dtheta;
    b = (1.0 - cos(dtheta)) / dtheta;
  }
  const T dx_body = (a * V.vx_mps - b * V.vy_mps) * dt_s;
  const T dy_body = (b * V.vx_mps + a * V.vy_mps) * dt_s;
  return Compose(X_WR, Pose2T<T>{dx_body, dy_body, dtheta});
}

}  // namespace serl
