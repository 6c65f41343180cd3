#include "transcription.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "serl/kinematics/forward_kinematics.h"
#include "serl/kinematics/swerve_kinematics.h"

namespace serl::minimum_time {
namespace {

Eigen::Matrix<double, 2, 3> ContactJacobian(const Eigen::Vector2d& q) {
  Eigen::Matrix<double, 2, 3> A;
  A << 1.0, 0.0, -q.y(), 0.0, 1.0, q.x();
  return A;
}

Eigen::Matrix2d Rotation(double theta) {
  const double c = std::cos(theta), s = std::sin(theta);
  return (Eigen::Matrix2d() << c, -s, s, c).finished();
}

}  // namespace

Displacement Exp(const Eigen::Vector3d& xi) {
  // a = sin φ / φ, b = (1 − cos φ) / φ and their derivatives, by series below |φ| = 1e-4 where
  // the closed forms lose digits.
  const double phi = xi.z();
  double a, b, da, db;
  if (std::abs(phi) < 1e-4) {
    a = 1.0 - phi * phi / 6.0;
    b = phi / 2.0 - phi * phi * phi / 24.0;
    da = -phi / 3.0;
    db = 0.5 - phi * phi / 8.0;
  } else {
    const double s = std::sin(phi), c = std::cos(phi);
    a = s / phi;
    b = (1.0 - c) / phi;
    da = (phi * c - s) / (phi * phi);
    db = (phi * s - (1.0 - c)) / (phi * phi);
  }
  Displacement out;
  out.d = {a * xi.x() - b * xi.y(), b * xi.x() + a * xi.y()};
  out.jacobian << a, -b, da * xi.x() - db * xi.y(), b, a, db * xi.x() + da * xi.y();
  return out;
}

Eigen::Vector3d Log(const Pose2& X, double theta_rad) {
  const Displacement unit = Exp({1.0, 0.0, theta_rad});  // V's first column: (a, b)
  const double a = unit.d.x(), b = unit.d.y();
  const double det = a * a + b * b;
  return {(a * X.x_m + b * X.y_m) / det, (-b * X.x_m + a * X.y_m) / det, theta_rad};
}

Eigen::Vector2d ContactMotion(const Eigen::Vector2d& q, const Eigen::Vector3d& xi) {
  return ContactJacobian(q) * xi;
}

FirstSteering FirstSteeringRad(double beta0_rad, double reach_rad) {
  const double u = beta0_rad / reach_rad, th = std::tanh(u), sech2 = 1.0 - th * th;
  return {reach_rad * th, sech2, th - u * sech2};
}

double RollingDirection(const Eigen::Vector2d& u, double near) {
  // Eq. (K2)'s flip for a wheel without offset, unwrapped to lie next to `near`.
  const WheelGeometry unit{{0.0, 0.0}, 1.0, 0.0};
  return near + WrapAngle(ToWheelCommand(u, unit, near, true).steer_rad - near);
}

Transcription::Transcription(const RobotParams& robot, const Pose2& X_SG,
                             const GoalTolerance& tolerance, int intervals, double target_theta_rad,
                             double start_time_s)
    : robot_(robot),
      goal_(X_SG.x_m, X_SG.y_m),
      target_theta_(target_theta_rad),
      tolerance_(tolerance),
      n_(intervals) {
  // L's columns: eq. (K3) itself, applied to one unit contact velocity at a time (radius 1, no
  // offset, so that a wheel's spin is its contact speed).
  WheelParamSet<double> unit = WheelParamsOf(robot);
  for (WheelParamsT<double>& w : unit) {
    w.radius_m = 1.0;
    w.steer_offset_rad = 0.0;
  }
  for (std::size_t i = 0; i < kNumWheels; ++i) {
    for (int axis = 0; axis < 2; ++axis) {
      WheelStates states{};
      states[i] = {axis == 0 ? 0.0 : kPi / 2.0, 1.0};
      const Twist2 t = LeastSquaresTwist(unit, states);
      L_.col(2 * static_cast<int>(i) + axis) << t.vx_mps, t.vy_mps, t.omega_radps;
    }
  }
  // Step m of interval k has its middle at (k + (m + ½)/M) h; the directions' knots are the
  // intervals' middles (k + ½) h, with straight (knot −1) at t = 0.
  for (int k = 0; k < n_; ++k) {
    for (int m = 0; m < kSubSteps; ++m) {
      const double t = k + (m + 0.5) / kSubSteps;  // in intervals
      if (t < 0.5) {
        steps_.push_back({k, -1, 0, 0.0, 1.0, t / n_});
        continue;
      }
      const int a = std::min(static_cast<int>(std::floor(t - 0.5)), n_ - 1);
      const int b = std::min(a + 1, n_ - 1);
      const double f = b == a ? 0.0 : t - 0.5 - a;
      steps_.push_back({k, a, b, 1.0 - f, f});
    }
  }
  speed_scale_ = std::pow(robot.limits.wheel_speed_mps, 2);
  steer_scale_ = std::pow(robot.limits.steer_rate_radps * start_time_s / n_, 2);
  scratch_.twist.resize(steps_.size());
  scratch_.jacobian.resize(steps_.size());
  scratch_.by_time.resize(steps_.size());
  scratch_.position.assign(steps_.size() + 1, Eigen::Vector2d::Zero());
  scratch_.displacement.resize(steps_.size());
  scratch_.heading.assign(steps_.size() + 1, 0.0);
}

Eigen::Vector3d Transcription::Twist(const double* x, const Step& step,
                                     Eigen::Matrix<double, 3, 12>* jacobian,
                                     Eigen::Vector3d* by_time) const {
  Eigen::Vector3d t = Eigen::Vector3d::Zero();
  if (by_time != nullptr) by_time->setZero();
  // Before the first middle the wheel has turned at most ρ times the time since the start
  // (FirstSteeringRad; the exact full-rate clamp left SLSQP's starts just outside the goal set).
  const double reach = robot_.limits.steer_rate_radps * x[0] * step.ramp;
  for (std::size_t i = 0; i < kNumWheels; ++i) {
    const double b_a = step.a < 0 ? 0.0 : x[beta(step.a, i)];
    double b = step.w_a * b_a + step.w_b * x[beta(step.b, i)];
    double w_b = step.w_b, by_reach = 0.0;
    if (step.a < 0) {
      const FirstSteering first = FirstSteeringRad(b, reach);
      b = first.rad;
      w_b = first.by_beta0;
      by_reach = first.by_reach;
    }
    const double s = x[speed(step.interval, i)];
    const Eigen::Vector2d along(std::cos(b), std::sin(b));
    const auto L_i = L_.middleCols<2>(2 * static_cast<int>(i));
    t += L_i * (s * along);
    if (jacobian == nullptr) continue;
    const Eigen::Vector3d turn = L_i * (s * Eigen::Vector2d(-along.y(), along.x()));
    const int col = static_cast<int>(i);
    jacobian->col(col) = step.w_a * turn;
    jacobian->col(col + 4) = w_b * turn;
    jacobian->col(col + 8) = L_i * along;
    if (by_time != nullptr)
      *by_time += by_reach * robot_.limits.steer_rate_radps * step.ramp * turn;  // ∂r/∂T = ρ ramp
  }
  return t;
}

void Transcription::Scatter(const Step& step, const Eigen::Matrix<double, 1, 12>& row,
                            double* g) const {
  for (std::size_t i = 0; i < kNumWheels; ++i) {
    const int col = static_cast<int>(i);
    if (step.a >= 0) g[beta(step.a, i)] += row[col];
    g[beta(step.b, i)] += row[col + 4];
    g[speed(step.interval, i)] += row[col + 8];
  }
}

void Transcription::Constraints(double* c, const double* x, double* grad) const {
  const int n = size();
  if (grad != nullptr) std::fill(grad, grad + constraints() * n, 0.0);
  const double T = x[0];
  const double v2 = robot_.limits.wheel_speed_mps * robot_.limits.wheel_speed_mps;
  const double rho_step = robot_.limits.steer_rate_radps / n_;
  int row = 0;
  Eigen::Matrix<double, 3, 12> J;
  Eigen::Vector3d J_T;
  for (const Step& step : steps_) {
    const Eigen::Vector3d t = Twist(x, step, &J, &J_T);
    for (std::size_t j = 0; j < kNumWheels; ++j, ++row) {
      const Eigen::Matrix<double, 2, 3> A = ContactJacobian(robot_.wheels[j].position_m);
      const Eigen::Vector2d a = A * t;
      c[row] = (a.squaredNorm() - v2) / speed_scale_;
      if (grad == nullptr) continue;
      Scatter(step, 2.0 * a.transpose() * A * J / speed_scale_, grad + row * n);
      grad[row * n] += 2.0 * a.dot(A * J_T) / speed_scale_;
    }
  }
  for (int k = 0; k < n_; ++k) {
    const double step = k == 0 ? rho_step / 2.0 : rho_step;
    for (std::size_t i = 0; i < kNumWheels; ++i, ++row) {
      const double change = x[beta(k, i)] - (k == 0 ? 0.0 : x[beta(k - 1, i)]);
      c[row] = (change * change - std::pow(step * T, 2)) / steer_scale_;
      if (grad == nullptr) continue;
      double* g = grad + row * n;
      g[beta(k, i)] = 2.0 * change / steer_scale_;
      if (k > 0) g[beta(k - 1, i)] = -2.0 * change / steer_scale_;
      g[0] = -2.0 * step * step * T / steer_scale_;
    }
  }
  GoalRows(c + row, x, grad == nullptr ? nullptr : grad + row * n);
}

// ‖p_N − p_G‖² ≤ ε_lin² and (θ_N − θ*)² ≤ ε_ang², over the steps j with ξ_j = t̂_j τ (τ = T/(N M)).
// With p_{j+1} = p_j + R(θ_j) d(ξ_j) and θ_{j+1} = θ_j + φ_j: ∂p/∂ξ_j = R(θ_j) ∂d/∂ξ_j, plus
// J (p_end − p_{j+1}) in the φ_j column (every later step turns with θ; J the quarter turn);
// then ∂ξ_j/∂(β, s) = τ ∂t̂_j and ∂ξ_j/∂T = t̂_j / (N M) + τ ∂t̂_j/∂T (the first steering's reach
// grows with T).
void Transcription::GoalRows(double* c, const double* x, double* grad) const {
  const std::size_t count = steps_.size();
  const double tau = x[0] / static_cast<double>(count);
  std::vector<Eigen::Vector3d>& twist = scratch_.twist;
  std::vector<Eigen::Matrix<double, 3, 12>>& jacobian = scratch_.jacobian;
  std::vector<Eigen::Vector3d>& by_time = scratch_.by_time;
  std::vector<Eigen::Vector2d>& p = scratch_.position;
  std::vector<Displacement>& d = scratch_.displacement;
  std::vector<double>& theta = scratch_.heading;
  for (std::size_t j = 0; j < count; ++j) {
    twist[j] = Twist(x, steps_[j], grad == nullptr ? nullptr : &jacobian[j],
                     grad == nullptr ? nullptr : &by_time[j]);
    d[j] = Exp(twist[j] * tau);
    p[j + 1] = p[j] + Rotation(theta[j]) * d[j].d;
    theta[j + 1] = theta[j] + twist[j].z() * tau;
  }
  const Eigen::Vector2d miss = p[count] - goal_;
  const double turn_miss = theta[count] - target_theta_;
  const double lin2 = tolerance_.distance_m * tolerance_.distance_m;
  const double ang2 = tolerance_.angle_rad * tolerance_.angle_rad;
  c[0] = miss.squaredNorm() / lin2 - 1.0;
  c[1] = turn_miss * turn_miss / ang2 - 1.0;
  if (grad == nullptr) return;
  double* g_lin = grad;
  double* g_ang = grad + size();
  for (std::size_t j = 0; j < count; ++j) {
    Eigen::Matrix<double, 2, 3> dp = Rotation(theta[j]) * d[j].jacobian;
    const Eigen::Vector2d later = p[count] - p[j + 1];
    dp.col(2) += Eigen::Vector2d(-later.y(), later.x());
    const Eigen::RowVector3d lin_xi = 2.0 * miss.transpose() * dp / lin2;
    const Eigen::RowVector3d ang_xi(0.0, 0.0, 2.0 * turn_miss / ang2);
    Scatter(steps_[j], tau * lin_xi * jacobian[j], g_lin);
    Scatter(steps_[j], tau * ang_xi * jacobian[j], g_ang);
    g_lin[0] += lin_xi.dot(twist[j]) / static_cast<double>(count) + tau * lin_xi.dot(by_time[j]);
    g_ang[0] += ang_xi.dot(twist[j]) / static_cast<double>(count) + tau * ang_xi.dot(by_time[j]);
  }
}

Transcription::Violation Transcription::Violations(const std::vector<double>& x) const {
  const double h = x[0] / n_;
  const double v = robot_.limits.wheel_speed_mps;
  Violation worst;
  for (const Step& step : steps_) {
    const Eigen::Vector3d t = Twist(x.data(), step, nullptr);
    for (const WheelGeometry& w : robot_.wheels)
      worst.limits = std::max(worst.limits, ContactMotion(w.position_m, t).norm() / v - 1.0);
  }
  for (int k = 0; k < n_; ++k) {
    const double step = robot_.limits.steer_rate_radps * h * (k == 0 ? 0.5 : 1.0);
    for (std::size_t i = 0; i < kNumWheels; ++i) {
      worst.limits = std::max(worst.limits, std::abs(x[speed(k, i)]) / v - 1.0);
      const double change = x[beta(k, i)] - (k == 0 ? 0.0 : x[beta(k - 1, i)]);
      worst.limits = std::max(worst.limits, std::abs(change) / step - 1.0);
    }
  }
  double goal[2];
  GoalRows(goal, x.data(), nullptr);
  worst.goal = std::max({0.0, std::sqrt(std::max(goal[0] + 1.0, 0.0)) - 1.0,
                         std::sqrt(std::max(goal[1] + 1.0, 0.0)) - 1.0});
  return worst;
}

void Transcription::SlowedDown(double factor, std::vector<double>* x) const {
  (*x)[0] *= factor;
  for (int k = 0; k < n_; ++k)
    for (std::size_t i = 0; i < kNumWheels; ++i) (*x)[speed(k, i)] /= factor;
}

MinimumTimeTrajectory Transcription::Trajectory(const std::vector<double>& x) const {
  MinimumTimeTrajectory out;
  out.time_s = x[0];
  for (const Step& step : steps_) {
    const Eigen::Vector3d t = Twist(x.data(), step, nullptr);
    out.step_twists.push_back({t.x(), t.y(), t.z()});
  }
  for (int k = 0; k < n_; ++k) {
    std::array<double, kNumWheels> directions{}, speeds{};
    for (std::size_t i = 0; i < kNumWheels; ++i) {
      directions[i] = x[beta(k, i)];
      speeds[i] = x[speed(k, i)];
    }
    out.directions_rad.push_back(directions);
    out.speeds_mps.push_back(speeds);
  }
  return out;
}

}  // namespace serl::minimum_time
