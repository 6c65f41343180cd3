#include "transcription.h"

#include <algorithm>
#include <array>
#include <cmath>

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

double RollingDirection(const Eigen::Vector2d& u, double near) {
  if (u.norm() < 1e-12) return near;
  double beta = std::atan2(u.y(), u.x());
  while (beta - near > kPi / 2.0) beta -= kPi;
  while (beta - near < -kPi / 2.0) beta += kPi;
  return beta;
}

Transcription::Transcription(const RobotParams& robot, const Pose2& X_SG,
                             const GoalTolerance& tolerance, int intervals, double target_theta_rad,
                             double start_time_s)
    : robot_(robot),
      goal_(X_SG.x_m, X_SG.y_m),
      target_theta_(target_theta_rad),
      tolerance_(tolerance),
      n_(intervals) {
  const double h0 = start_time_s / n_;
  roll_scale_ = robot.limits.wheel_speed_mps * h0;
  speed_scale_ = roll_scale_ * roll_scale_;
  steer_scale_ = std::pow(robot.limits.steer_rate_radps * h0, 2);
}

Eigen::Vector3d Transcription::Xi(const double* x, int k) const {
  return {x[xi(k)], x[xi(k) + 1], x[xi(k) + 2]};
}

void Transcription::Rolling(double* c, const double* x, double* grad) const {
  const int n = size();
  if (grad != nullptr) std::fill(grad, grad + equalities() * n, 0.0);
  for (int k = 0; k < n_; ++k) {
    const Eigen::Vector3d xi_k = Xi(x, k);
    for (std::size_t i = 0; i < kNumWheels; ++i) {
      const Eigen::Matrix<double, 2, 3> A = ContactJacobian(robot_.wheels[i].position_m);
      const Eigen::Vector2d u = A * xi_k;
      const double b = x[beta(k, i)], s = std::sin(b), co = std::cos(b);
      const int row = static_cast<int>(kNumWheels) * k + static_cast<int>(i);
      c[row] = (u.x() * s - u.y() * co) / roll_scale_;
      if (grad == nullptr) continue;
      double* g = grad + row * n;
      const Eigen::RowVector3d du = Eigen::RowVector2d(s, -co) * A;
      for (int j = 0; j < 3; ++j) g[xi(k) + j] = du[j] / roll_scale_;
      g[beta(k, i)] = (u.x() * co + u.y() * s) / roll_scale_;  // the signed speed
    }
  }
}

void Transcription::Limits(double* c, const double* x, double* grad) const {
  const int n = size();
  if (grad != nullptr) std::fill(grad, grad + inequalities() * n, 0.0);
  const double T = x[0];
  const double v_step = robot_.limits.wheel_speed_mps / n_;
  const double rho_step = robot_.limits.steer_rate_radps / n_;
  int row = 0;
  for (int k = 0; k < n_; ++k) {
    const Eigen::Vector3d xi_k = Xi(x, k);
    for (std::size_t i = 0; i < kNumWheels; ++i, ++row) {
      const Eigen::Matrix<double, 2, 3> A = ContactJacobian(robot_.wheels[i].position_m);
      const Eigen::Vector2d u = A * xi_k;
      c[row] = (u.squaredNorm() - std::pow(v_step * T, 2)) / speed_scale_;
      if (grad == nullptr) continue;
      double* g = grad + row * n;
      const Eigen::RowVector3d du = 2.0 * u.transpose() * A;
      for (int j = 0; j < 3; ++j) g[xi(k) + j] = du[j] / speed_scale_;
      g[0] = -2.0 * v_step * v_step * T / speed_scale_;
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

// ‖p_N − p_G‖² ≤ ε_lin² and (θ_N − θ*)² ≤ ε_ang². With p_{k+1} = p_k + R(θ_k) d(ξ_k) and
// θ_{k+1} = θ_k + φ_k: ∂p_N/∂ξ_j = R(θ_j) ∂d/∂ξ_j, plus J (p_N − p_{j+1}) in the φ_j column
// (every later step turns with θ; J the quarter turn).
void Transcription::GoalRows(double* c, const double* x, double* grad) const {
  std::vector<Eigen::Vector2d> p(n_ + 1, Eigen::Vector2d::Zero());
  std::vector<Displacement> d(n_);
  std::vector<double> theta(n_ + 1, 0.0);
  for (int k = 0; k < n_; ++k) {
    d[k] = Exp(Xi(x, k));
    p[k + 1] = p[k] + Rotation(theta[k]) * d[k].d;
    theta[k + 1] = theta[k] + x[xi(k) + 2];
  }
  const Eigen::Vector2d miss = p[n_] - goal_;
  const double turn_miss = theta[n_] - target_theta_;
  const double lin2 = tolerance_.distance_m * tolerance_.distance_m;
  const double ang2 = tolerance_.angle_rad * tolerance_.angle_rad;
  c[0] = miss.squaredNorm() / lin2 - 1.0;
  c[1] = turn_miss * turn_miss / ang2 - 1.0;
  if (grad == nullptr) return;
  double* g_lin = grad;
  double* g_ang = grad + size();
  for (int j = 0; j < n_; ++j) {
    Eigen::Matrix<double, 2, 3> dp = Rotation(theta[j]) * d[j].jacobian;
    const Eigen::Vector2d later = p[n_] - p[j + 1];
    dp.col(2) += Eigen::Vector2d(-later.y(), later.x());
    const Eigen::RowVector3d row = 2.0 * miss.transpose() * dp / lin2;
    for (int m = 0; m < 3; ++m) g_lin[xi(j) + m] = row[m];
    g_ang[xi(j) + 2] = 2.0 * turn_miss / ang2;
  }
}

double Transcription::Violation(const std::vector<double>& x) const {
  const double h = x[0] / n_;
  const double v_h = robot_.limits.wheel_speed_mps * h;
  double worst = 0.0;
  for (int k = 0; k < n_; ++k) {
    const Eigen::Vector3d xi_k = Xi(x.data(), k);
    const double step = robot_.limits.steer_rate_radps * h * (k == 0 ? 0.5 : 1.0);
    for (std::size_t i = 0; i < kNumWheels; ++i) {
      const Eigen::Vector2d u = ContactMotion(robot_.wheels[i].position_m, xi_k);
      const double b = x[beta(k, i)];
      worst = std::max(worst, u.norm() / v_h - 1.0);
      worst = std::max(worst, std::abs(u.x() * std::sin(b) - u.y() * std::cos(b)) / v_h);
      const double change = b - (k == 0 ? 0.0 : x[beta(k - 1, i)]);
      worst = std::max(worst, std::abs(change) / step - 1.0);
    }
  }
  double goal[2];
  GoalRows(goal, x.data(), nullptr);
  worst = std::max(worst, std::sqrt(std::max(goal[0] + 1.0, 0.0)) - 1.0);
  worst = std::max(worst, std::sqrt(std::max(goal[1] + 1.0, 0.0)) - 1.0);
  return worst;
}

MinimumTimeTrajectory Transcription::Trajectory(const std::vector<double>& x) const {
  MinimumTimeTrajectory out;
  out.time_s = x[0];
  const double h = x[0] / n_;
  for (int k = 0; k < n_; ++k) {
    const Eigen::Vector3d xi_k = Xi(x.data(), k);
    out.twists.push_back({xi_k.x() / h, xi_k.y() / h, xi_k.z() / h});
    std::array<double, kNumWheels> directions{}, speeds{};
    for (std::size_t i = 0; i < kNumWheels; ++i) {
      const double b = x[beta(k, i)];
      const Eigen::Vector2d u = ContactMotion(robot_.wheels[i].position_m, xi_k);
      directions[i] = b;  // unwrapped: consecutive entries differ by the steering done
      speeds[i] = (u.x() * std::cos(b) + u.y() * std::sin(b)) / h;
    }
    out.directions_rad.push_back(directions);
    out.speeds_mps.push_back(speeds);
  }
  return out;
}

}  // namespace serl::minimum_time
