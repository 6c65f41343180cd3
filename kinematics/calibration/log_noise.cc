#include "log_noise.h"

#include <algorithm>
#include <cmath>

#include "motion_windows.h"
#include "serl/kinematics/angle.h"

namespace serl::calibration {
namespace {

// σ of white noise from the magnitudes of its second differences (normal: median|Δ²| = 0.6745
// · √6 σ).
double SigmaFromSecondDifferences(std::vector<double>& magnitudes) {
  if (magnitudes.empty()) return 0.0;
  const auto middle = magnitudes.begin() + static_cast<std::ptrdiff_t>(magnitudes.size() / 2);
  std::nth_element(magnitudes.begin(), middle, magnitudes.end());
  return 1.4826 * *middle / std::sqrt(6.0);
}

}  // namespace

ResidualRms PoseNoise(const std::vector<MotionLog>& logs) {
  std::vector<double> position, heading;
  for (const MotionLog& log : logs) {
    const double gap_s = GapThreshold(log);
    const std::vector<MotionSample>& s = log.samples;
    for (std::size_t k = 1; k + 1 < s.size(); ++k) {
      if (s[k].t_s - s[k - 1].t_s > gap_s || s[k + 1].t_s - s[k].t_s > gap_s) continue;
      const Pose2& a = s[k - 1].pose;
      const Pose2& b = s[k].pose;
      const Pose2& c = s[k + 1].pose;
      position.push_back(std::abs(c.x_m - 2.0 * b.x_m + a.x_m));
      position.push_back(std::abs(c.y_m - 2.0 * b.y_m + a.y_m));
      heading.push_back(
          std::abs(WrapAngle(c.theta_rad - b.theta_rad) - WrapAngle(b.theta_rad - a.theta_rad)));
    }
  }
  return {SigmaFromSecondDifferences(position), SigmaFromSecondDifferences(heading)};
}

ResidualRms NoiseExplainedResidual(const ResidualRms& pose_noise) {
  return {2.0 * pose_noise.position_m, std::sqrt(2.0) * pose_noise.heading_rad};
}

}  // namespace serl::calibration
