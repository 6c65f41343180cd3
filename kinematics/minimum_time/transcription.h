#pragma once

// The direct transcription of eq. (K11), kinematics/README.md: the decision vector, the
// constraints and their gradients. Internal to serl::kinematics_minimum_time (the tests check the
// gradients against finite differences).
#include <Eigen/Core>
#include <vector>

#include "serl/kinematics/minimum_time.h"

namespace serl::minimum_time {

// Eq. (K5) with the twist times h as its argument, ξ = t h: the displacement in the interval's
// first frame, d(ξ) = V(ξ_θ) (ξ_x, ξ_y), V = [a −b; b a], and its Jacobian ∂d/∂ξ.
struct Displacement {
  Eigen::Vector2d d;
  Eigen::Matrix<double, 2, 3> jacobian;
};
Displacement Exp(const Eigen::Vector3d& xi);

// The inverse of Exp: the ξ that takes the identity to (X.x_m, X.y_m) turning by theta_rad
// (which may differ from X.theta_rad by whole turns).
Eigen::Vector3d Log(const Pose2& X, double theta_rad);

// Wheel i's contact point motion over an interval, eq. (K1) times h: A_i ξ.
Eigen::Vector2d ContactMotion(const Eigen::Vector2d& q, const Eigen::Vector3d& xi);

// The direction within a quarter turn of `near` along which a wheel moving by u rolls (eq. K2's
// flip); `near` itself when u is about zero.
double RollingDirection(const Eigen::Vector2d& u, double near);

// x = (T, ξ_0..ξ_{N−1}, β_0..β_{N−1}): the duration, each interval's displacement and each
// wheel's rolling direction in it (either way round: the rolling speed is signed, eq. K2's flip).
// Every constraint is divided by a fixed scale of its size at `start_time_s`, so that all are
// about 1 for the optimizer.
class Transcription {
 public:
  Transcription(const RobotParams& robot, const Pose2& X_SG, const GoalTolerance& tolerance,
                int intervals, double target_theta_rad, double start_time_s);

  int size() const { return 1 + 7 * n_; }
  int equalities() const { return static_cast<int>(kNumWheels) * n_; }
  int inequalities() const { return 2 * static_cast<int>(kNumWheels) * n_ + 2; }
  int xi(int k) const { return 1 + 3 * k; }
  int beta(int k, std::size_t i) const {
    return 1 + 3 * n_ + static_cast<int>(kNumWheels) * k + static_cast<int>(i);
  }

  // Rolling without slip, c = 0: u_ik = A_i ξ_k parallel to (cos β_ik, sin β_ik), their cross
  // product zero. `grad` (equalities() × size(), row-major) may be null.
  void Rolling(double* c, const double* x, double* grad) const;
  // The limits, c ≤ 0 (`grad`: inequalities() × size()):
  // - the speed limit ‖u_ik‖² ≤ (v_max h)²;
  // - the steering rate (β_ik − β_i,k−1)² ≤ (ρ h)², from straight (β = 0) over the first half
  //   interval (β_k holds at the interval's middle);
  // - the end pose in the goal set, ‖p_N − p_G‖² ≤ ε_lin², (θ_N − θ*)² ≤ ε_ang².
  void Limits(double* c, const double* x, double* grad) const;

  // How far x is outside the feasible set, each constraint relative to its own bound.
  double Violation(const std::vector<double>& x) const;
  MinimumTimeTrajectory Trajectory(const std::vector<double>& x) const;

 private:
  Eigen::Vector3d Xi(const double* x, int k) const;
  // The goal set's two rows of Limits.
  void GoalRows(double* c, const double* x, double* grad) const;

  const RobotParams& robot_;
  Eigen::Vector2d goal_;
  double target_theta_;
  GoalTolerance tolerance_;
  int n_;
  double roll_scale_, speed_scale_, steer_scale_;
};

}  // namespace serl::minimum_time
