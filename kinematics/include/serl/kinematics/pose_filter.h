#pragma once

#include "serl/kinematics/pose2.h"
#include "serl/kinematics/swerve_kinematics.h"
#include "serl/kinematics/wheel.h"

namespace serl {

// A pose estimate from the wheel encoders and a noisy pose sensor (kinematics/README.md
// eq. (K8)): odometry — the body twist of the least-squares forward kinematics (K3) from the
// encoder readings, the mean of the step's first and last, held over the step and integrated
// exactly (K5) — pulled toward the measured pose by a complementary filter,
//   X̂ = X̂⁻ + g (z − X̂⁻)   per component, the heading's difference wrapped to (−π, π]
// (the estimate's heading stays continuous, as odometry's).
// g = 1 is the raw measurement; a smaller g trusts odometry more: for white measurement noise
// the estimate's noise is √(g / (2 − g)) of the measurement's (a first-order low-pass), and
// odometry's drift (wheel slip, a wrong radius) is corrected with a time constant of about
// dt / g. Allocates nothing after construction.
class PoseFilter {
 public:
  PoseFilter(const SwerveKinematics& kinematics, double gain);

  // Starts at the measured pose, with the encoders' current twist.
  void Reset(const Pose2& measured, const WheelStates& wheels);
  // One control period of dt_s later: the encoders and the pose sensor now.
  const Pose2& Update(const Pose2& measured, const WheelStates& wheels, double dt_s);
  const Pose2& estimate() const { return estimate_; }
  double gain() const { return gain_; }

 private:
  SwerveKinematics kinematics_;  // a copy: the filter may outlive or move apart from its owner's
  double gain_;
  Pose2 estimate_;
  Twist2 last_twist_;
};

}  // namespace serl
