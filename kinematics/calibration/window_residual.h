#pragma once

#include "motion_windows.h"
#include "serl/kinematics/angle.h"
#include "serl/kinematics/forward_kinematics.h"
#include "serl/kinematics/pose2.h"

namespace serl::calibration {

// Layout of the parameter vector θ: for each wheel i, θ[4i..4i+3] = (x_i, y_i, r_i, δ_i).
inline constexpr int kParametersPerWheel = 4;
inline constexpr int kNumParameters = kParametersPerWheel * static_cast<int>(kNumWheels);
enum ParameterSlot { kX = 0, kY = 1, kRadius = 2, kSteerOffset = 3 };

template <typename T>
WheelParamSet<T> UnpackWheels(const T* theta) {
  WheelParamSet<T> wheels;
  for (std::size_t i = 0; i < kNumWheels; ++i) {
    const T* w = theta + kParametersPerWheel * i;
    wheels[i] = {w[kX], w[kY], w[kRadius], w[kSteerOffset]};
  }
  return wheels;
}

// Eq. (K7): the motion over one window predicted from the encoders — row k's readings are the
// means over the period (t_{k−1}, t_k] that ends at it (docs/file-formats.md "Calibration logs"),
// so the (K3) twist of row k is held over that period and integrated by (K5) — against the measured
// motion, scaled to residual units: (Δx, Δy)/position_scale, Δθ/angle_scale.
class WindowResidual {
 public:
  WindowResidual(const MotionWindow& window, double position_scale_m, double angle_scale_rad)
      : window_(window), position_scale_m_(position_scale_m), angle_scale_rad_(angle_scale_rad) {}

  template <typename T>
  bool operator()(const T* theta, T* residual) const {
    const WheelParamSet<T> wheels = UnpackWheels(theta);
    const std::vector<MotionSample>& s = window_.log->samples;
    Pose2T<T> predicted{T(0.0), T(0.0), T(0.0)};
    for (std::size_t k = window_.begin + 1; k <= window_.end; ++k) {
      predicted =
          Integrate(predicted, LeastSquaresTwist(wheels, s[k].measured), s[k].t_s - s[k - 1].t_s);
    }
    const Pose2& measured = window_.measured_delta;
    residual[0] = (measured.x_m - predicted.x_m) / position_scale_m_;
    residual[1] = (measured.y_m - predicted.y_m) / position_scale_m_;
    residual[2] = WrapAngle(measured.theta_rad - predicted.theta_rad) / angle_scale_rad_;
    return true;
  }

 private:
  MotionWindow window_;
  double position_scale_m_;
  double angle_scale_rad_;
};

// The priors: (θ_k − start_k) / σ_k for every parameter, σ_k from CalibrationOptions.
class ParameterPrior {
 public:
  ParameterPrior(const double* start, const double* sigma) {
    for (int k = 0; k < kNumParameters; ++k) {
      start_[k] = start[k];
      sigma_[k] = sigma[k];
    }
  }

  template <typename T>
  bool operator()(const T* theta, T* residual) const {
    for (int k = 0; k < kNumParameters; ++k) residual[k] = (theta[k] - start_[k]) / sigma_[k];
    return true;
  }

 private:
  double start_[kNumParameters];
  double sigma_[kNumParameters];
};

}  // namespace serl::calibration
