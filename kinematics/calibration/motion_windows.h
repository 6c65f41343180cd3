#pragma once

#include <array>
#include <cstddef>
#include <vector>

#include "serl/kinematics/motion_log.h"
#include "serl/kinematics/pose2.h"

namespace serl::calibration {

// Rows [begin, end] (both included) of one log over which measured and predicted motion are
// compared: consecutive windows share their boundary row, none spans a gap in the log.
struct MotionWindow {
  const MotionLog* log{nullptr};
  std::size_t begin{0};
  std::size_t end{0};
  Pose2 measured_delta;  // X_{R_begin R_end}: the measured motion in the first row's frame
  // Wheels whose drive was off (WheelCommand::coasting) in every period of the window: they may
  // slide sideways, and (K3) of all four wheels does not hold; and wheels that coasted in some
  // periods only, which neither form of (K9) describes.
  std::array<bool, kNumWheels> coasting{};
  std::array<bool, kNumWheels> partly_coasting{};

  double CentreTime() const;
  bool AllDriven() const;
};

// A step longer than this (five times the log's median time step) is a gap: the log was
// paused, or several drives were concatenated.
double GapThreshold(const MotionLog& log);

// Cuts every log into windows of at least window_s; no window spans a gap.
std::vector<MotionWindow> CutWindows(const std::vector<MotionLog>& logs, double window_s);

}  // namespace serl::calibration
