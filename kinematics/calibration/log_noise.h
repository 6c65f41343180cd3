#pragma once

#include <vector>

#include "serl/kinematics/calibration.h"
#include "serl/kinematics/motion_log.h"

namespace serl::calibration {

// The pose sensor's noise (1σ per reading, position per axis and heading), estimated from the
// logs alone: second differences of consecutive readings, x_{k+1} − 2x_k + x_{k−1}, are 6σ² of
// white noise plus the motion's acceleration, which the median of their magnitudes ignores
// where the robot mostly holds its speed (σ = 1.4826 · median|Δ²| / √6). Steps across a gap
// (GapThreshold) are skipped.
ResidualRms PoseNoise(const std::vector<MotionLog>& logs);

// What that noise alone leaves in the (K7) window residual: both ends of a window are noisy, so
// the position error's RMS is 2σ (two axes, two readings) and the heading's √2 σ.
ResidualRms NoiseExplainedResidual(const ResidualRms& pose_noise);

}  // namespace serl::calibration
