#include "serl/kinematics/odometry_drift.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "serl/kinematics/angle.h"
#include "serl/kinematics/forward_kinematics.h"

namespace serl {

OdometryDrift DriftOf(const RobotParams& robot, const MotionLog& log) {
  OdometryDrift drift;
  if (log.samples.empty()) return drift;
  const WheelParamSet<double> wheels = WheelParamsOf(robot);
  const std::vector<MotionSample>& s = log.samples;
  for (const MotionSample& sample : s) {
    for (const WheelCommand& command : sample.commanded) {
      if (!command.coasting) continue;
      char message[160];
      std::snprintf(message, sizeof message,
                    ": a wheel coasts at t = %.6g s; odometry needs a log in which every wheel "
                    "drives",
                    sample.t_s);
      throw std::invalid_argument(log.source + message);
    }
  }
  drift.path.reserve(s.size());
  Pose2 odometry = s.front().pose;
  double sum_m = 0.0, sum_rad = 0.0;
  for (std::size_t k = 0; k < s.size(); ++k) {
    // Row k's readings are the means over the period ending at it (as in eq. K7).
    if (k > 0)
      odometry =
          Integrate(odometry, LeastSquaresTwist(wheels, s[k].measured), s[k].t_s - s[k - 1].t_s);
    drift.path.push_back(odometry);
    const double error_m = std::hypot(odometry.x_m - s[k].pose.x_m, odometry.y_m - s[k].pose.y_m);
    const double error_rad = std::abs(WrapAngle(odometry.theta_rad - s[k].pose.theta_rad));
    sum_m += error_m * error_m;
    sum_rad += error_rad * error_rad;
    drift.final_m = error_m;
    drift.final_rad = error_rad;
  }
  const double n = static_cast<double>(s.size());
  drift.rms_m = std::sqrt(sum_m / n);
  drift.rms_rad = std::sqrt(sum_rad / n);
  return drift;
}

}  // namespace serl
