#pragma once

#include <cmath>
#include <vector>

#include "motion_windows.h"
#include "serl/kinematics/angle.h"
#include "serl/kinematics/forward_kinematics.h"
#include "window_residual.h"

namespace serl::calibration {

// Eq. (K9): over one window, the track of wheel i's contact point that the pose log measured
// against the one its own encoder rolled, in the window's first frame:
//
//   measured  m_i(θ) = t_ab + R(θ_ab) q_i − q_i                        q_i = (x_i, y_i)
//   rolled    e_i(θ) = Σ_k Δt_k r_i φ̇_ik (cos(ψ_k + β_ik + δ_i), sin(ψ_k + β_ik + δ_i))
//
// ψ_k the measured heading (relative to the window's first row) in the middle of period k.
// Each wheel is compared with the body's measured motion on its own, so no least-squares
// projection (K3) mixes the four wheels' parameters. The error is split along and across the
// rolling direction: across, a wheel also slips sideways, which the lateral scale allows for.
//
// A wheel that coasts in the window (the trail excitation drags it at an angle to its motion)
// slides sideways at will, but nothing except the ground turns it, so its encoder measures the
// motion of its contact point along its true direction u_ik = (cos, sin)(ψ_k + β_ik + δ_i):
//
//   coasting  r_i(θ) = Σ_k ((c_ik − c_i,k−1)·u_ik − Δt_k r_i φ̇_ik) / s_p
//             c_ik = t_ak + R(θ_ak) q_i
//
// with c_ik the contact point at row k from the measured pose, in the window's first frame.
// Where the wheel is dragged at γ to its motion, δ_i moves this by v sin γ per radian; the
// along/across split above would not see δ_i at first order (it turns the rolled track, whose
// along component is second order in δ_i, and the sideways slide is not modelled).
class WheelTrackResidual {
 public:
  WheelTrackResidual(const MotionWindow& window, std::size_t wheel, double along_scale_m,
                     double lateral_scale_m)
      : window_(window),
        wheel_(wheel),
        along_scale_m_(along_scale_m),
        lateral_scale_m_(lateral_scale_m) {
    const std::vector<MotionSample>& s = window.log->samples;
    const double theta_a = s[window.begin].pose.theta_rad;
    if (window.coasting[wheel]) {
      for (std::size_t k = window.begin; k <= window.end; ++k) {
        const Pose2 relative = Between(s[window.begin].pose, s[k].pose);
        relative_poses_.push_back({relative.x_m, relative.y_m, std::cos(relative.theta_rad),
                                   std::sin(relative.theta_rad)});
      }
    }
    double sum_x = 0.0, sum_y = 0.0;
    for (std::size_t k = window.begin + 1; k <= window.end; ++k) {
      const double previous = WrapAngle(s[k - 1].pose.theta_rad - theta_a);
      const double heading =
          previous + 0.5 * WrapAngle(s[k].pose.theta_rad - s[k - 1].pose.theta_rad);
      periods_.push_back({s[k].t_s - s[k - 1].t_s, heading});
      const WheelState& w = s[k].measured[wheel];
      const double travel = periods_.back().dt_s * w.spin_rate_radps;
      rolled_rad_ += std::abs(travel);
      sum_x += travel * std::cos(heading + w.steer_rad);
      sum_y += travel * std::sin(heading + w.steer_rad);
    }
    // The rolling direction from the readings alone (not θ), so the split does not move with
    // the fit; any direction for a wheel that did not roll.
    rolling_direction_rad_ = std::atan2(sum_y, sum_x);
  }

  template <typename T>
  bool operator()(const T* theta, T* residual) const {
    using std::cos;
    using std::sin;
    const WheelParamsT<T> wheel = UnpackWheels(theta)[wheel_];
    const std::vector<MotionSample>& s = window_.log->samples;
    if (window_.coasting[wheel_]) {
      T along(0.0);
      for (std::size_t k = window_.begin + 1, p = 0; k <= window_.end; ++k, ++p) {
        const RelativePose& a = relative_poses_[p];
        const RelativePose& b = relative_poses_[p + 1];
        const T dcx = (b.x_m - a.x_m) + (b.cos - a.cos) * wheel.x_m - (b.sin - a.sin) * wheel.y_m;
        const T dcy = (b.y_m - a.y_m) + (b.sin - a.sin) * wheel.x_m + (b.cos - a.cos) * wheel.y_m;
        const WheelState& w = s[k].measured[wheel_];
        const T direction = periods_[p].heading_rad + w.steer_rad + wheel.steer_offset_rad;
        along += dcx * cos(direction) + dcy * sin(direction) -
                 wheel.radius_m * (periods_[p].dt_s * w.spin_rate_radps);
      }
      residual[0] = along / along_scale_m_;
      residual[1] = T(0.0);
      return true;
    }
    const Pose2& delta = window_.measured_delta;
    const double c = std::cos(delta.theta_rad), sn = std::sin(delta.theta_rad);
    T dx = delta.x_m + c * wheel.x_m - sn * wheel.y_m - wheel.x_m;
    T dy = delta.y_m + sn * wheel.x_m + c * wheel.y_m - wheel.y_m;
    for (std::size_t k = window_.begin + 1, p = 0; k <= window_.end; ++k, ++p) {
      const WheelState& w = s[k].measured[wheel_];
      const T travel = wheel.radius_m * (periods_[p].dt_s * w.spin_rate_radps);
      const T direction = periods_[p].heading_rad + w.steer_rad + wheel.steer_offset_rad;
      dx -= travel * cos(direction);
      dy -= travel * sin(direction);
    }
    const double ca = std::cos(rolling_direction_rad_), sa = std::sin(rolling_direction_rad_);
    residual[0] = (ca * dx + sa * dy) / along_scale_m_;
    residual[1] = (ca * dy - sa * dx) / lateral_scale_m_;
    return true;
  }

  // How far the wheel turned over the window (rad, either way): times its radius, the track's
  // length.
  double rolled_rad() const { return rolled_rad_; }

 private:
  struct Period {
    double dt_s;
    double heading_rad;  // ψ_k
  };
  struct RelativePose {  // X_{R_a R_k}, coasting windows only
    double x_m, y_m, cos, sin;
  };
  MotionWindow window_;
  std::size_t wheel_;
  double along_scale_m_;
  double lateral_scale_m_;
  std::vector<Period> periods_;
  std::vector<RelativePose> relative_poses_;
  double rolling_direction_rad_{0.0};
  double rolled_rad_{0.0};
};

}  // namespace serl::calibration
