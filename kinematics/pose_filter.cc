#include "serl/kinematics/pose_filter.h"

#include "serl/kinematics/angle.h"

namespace serl {

PoseFilter::PoseFilter(const SwerveKinematics& kinematics, double gain)
    : kinematics_(kinematics), gain_(gain) {}

void PoseFilter::Reset(const Pose2& measured, const WheelStates& wheels) {
  estimate_ = measured;
  last_twist_ = kinematics_.ToBodyTwist(wheels).twist;
}

const Pose2& PoseFilter::Update(const Pose2& measured, const WheelStates& wheels, double dt_s) {
  // Prediction (K3, K5): the step's mean encoder twist, held over the step.
  const Twist2 twist = kinematics_.ToBodyTwist(wheels).twist;
  const Twist2 mean{0.5 * (last_twist_.vx_mps + twist.vx_mps),
                    0.5 * (last_twist_.vy_mps + twist.vy_mps),
                    0.5 * (last_twist_.omega_radps + twist.omega_radps)};
  last_twist_ = twist;
  const Pose2 predicted = Integrate(estimate_, mean, dt_s);
  // Correction (K8): a fraction g of the innovation.
  estimate_.x_m = predicted.x_m + gain_ * (measured.x_m - predicted.x_m);
  estimate_.y_m = predicted.y_m + gain_ * (measured.y_m - predicted.y_m);
  // The heading stays continuous, as odometry's: only the innovation is wrapped.
  estimate_.theta_rad =
      predicted.theta_rad + gain_ * WrapAngle(measured.theta_rad - predicted.theta_rad);
  return estimate_;
}

}  // namespace serl
