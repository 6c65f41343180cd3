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

// Wheel i's contact point motion for the body motion ξ, eq. (K1): A_i ξ.
Eigen::Vector2d ContactMotion(const Eigen::Vector2d& q, const Eigen::Vector3d& xi);

// The direction within a quarter turn of `near` along which a wheel moving by u rolls (eq. K2's
// flip); `near` itself when u is about zero.
double RollingDirection(const Eigen::Vector2d& u, double near);

// A wheel's direction before the first middle, steering from straight toward beta0 within the
// rate: r tanh(beta0 / r) with r = ρ t the most it can have turned, which never exceeds r nor
// beta0 and changes at most at ρ (the exact full-rate clamp is not smooth); and its derivatives.
struct FirstSteering {
  double rad, by_beta0, by_reach;
};
FirstSteering FirstSteeringRad(double beta0_rad, double reach_rad);

// x = (T, β_0..β_{N−1}, s_0..s_{N−1}): the duration, and per interval each wheel's direction at
// the interval's middle and its signed rolling speed (|s| ≤ v_max is the optimizer's box). Each
// wheel's direction runs linearly between the middles, as a steering motor at its rate limit
// would follow it; before the first middle it steers from straight within the rate ρ, as
// r tanh(β_0 / r) with r = ρ t (a linear ramp over the half interval would hold a fast-steering
// wheel back, and the exact full-rate clamp is not smooth); the body
// moves with the least-squares twist of its wheels, eq. (K3): t̂ = L u, u_i = s_i (cos β_i, sin
// β_i), the kinematic simulator's motion, in which wheels that disagree slip. Each interval is
// integrated in kSubSteps steps (eq. K5), the directions taken at each step's middle. Every
// constraint is divided by a fixed scale of its size at `start_time_s`, so that all are about 1.
class Transcription {
 public:
  static constexpr int kSubSteps = 3;

  Transcription(const RobotParams& robot, const Pose2& X_SG, const GoalTolerance& tolerance,
                int intervals, double target_theta_rad, double start_time_s);

  int size() const { return 1 + 8 * n_; }
  int constraints() const { return static_cast<int>(kNumWheels) * (kSubSteps + 1) * n_ + 2; }
  int beta(int k, std::size_t i) const {
    return 1 + static_cast<int>(kNumWheels) * k + static_cast<int>(i);
  }
  int speed(int k, std::size_t i) const { return beta(k, i) + static_cast<int>(kNumWheels) * n_; }

  // Every constraint as c ≤ 0 (`grad`, constraints() × size() row-major, may be null):
  // - each wheel's contact point at most at v_max in every step, ‖A_j t̂‖² ≤ v_max² (a wheel
  //   that slips may be dragged faster than it rolls);
  // - the steering rate, (β_ik − β_i,k−1)² ≤ (ρ h)², and from straight (β = 0) over the first
  //   half interval;
  // - the end pose in the goal set, ‖p_N − p_G‖² ≤ ε_lin², (θ_N − θ*)² ≤ ε_ang².
  void Constraints(double* c, const double* x, double* grad) const;

  // How far x is outside the feasible set, each constraint relative to its own bound: the
  // speed and steering limits (which slowing the whole motion down by 1 + limits removes:
  // see SlowedDown) and the goal set (which it does not).
  struct Violation {
    double limits{0.0};
    double goal{0.0};
  };
  Violation Violations(const std::vector<double>& x) const;
  // The same path slowed down by `factor` ≥ 1: T times it, every rolling speed over it (the
  // twists scale with the speeds, so each step's displacement and the end pose stay).
  void SlowedDown(double factor, std::vector<double>* x) const;
  // The twist of each step (N kSubSteps of them), the directions and speeds of each interval.
  MinimumTimeTrajectory Trajectory(const std::vector<double>& x) const;

 private:
  // A step of an interval: the directions at its middle are w_a β_a + w_b β_b; before the first
  // middle (a = −1, from straight) r tanh(β_0 / r) with r = ρ T `ramp`, `ramp` being the step's
  // middle over T.
  struct Step {
    int interval, a, b;
    double w_a, w_b;
    double ramp{0.0};
  };
  // t̂ of a step, its derivatives by each wheel's β_a, β_b and s (columns 0..3, 4..7, 8..11), and
  // by T (through the first steering's reach r; null: not wanted).
  Eigen::Vector3d Twist(const double* x, const Step& step, Eigen::Matrix<double, 3, 12>* jacobian,
                        Eigen::Vector3d* by_time = nullptr) const;
  // Adds row · ∂t̂/∂(β, s) of `step` to the gradient row g.
  void Scatter(const Step& step, const Eigen::Matrix<double, 1, 12>& row, double* g) const;
  // The goal set's two rows of Constraints.
  void GoalRows(double* c, const double* x, double* grad) const;

  const RobotParams& robot_;
  Eigen::Matrix<double, 3, 8> L_;  // eq. (K3) as a matrix: t̂ = L u
  Eigen::Vector2d goal_;
  double target_theta_;
  GoalTolerance tolerance_;
  int n_;
  std::vector<Step> steps_;
  double speed_scale_, steer_scale_;
  // GoalRows' per-step values, kept so that the optimizer's calls allocate nothing.
  struct Scratch {
    std::vector<Eigen::Vector3d> twist;
    std::vector<Eigen::Matrix<double, 3, 12>> jacobian;
    std::vector<Eigen::Vector3d> by_time;
    std::vector<Eigen::Vector2d> position;
    std::vector<Displacement> displacement;
    std::vector<double> heading;
  };
  mutable Scratch scratch_;
};

}  // namespace serl::minimum_time
