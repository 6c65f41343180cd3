#pragma once

#include <array>

#include "serl/dynamics/pose_regulation_env.h"

namespace serl {

// What a controller asks of its motors, step by step (docs/control.md "Comparisons"): effort,
// the mean over steps of Σ_i (commanded wheel speed / v_max)², and steering reversals, the
// commanded steer of a wheel moving one way by more than 0.01 rad and then the other, summed
// over the wheels. serl compare, serl eval and the test protocol report both.
class SmoothnessMeter {
 public:
  explicit SmoothnessMeter(const RobotParams& robot) : robot_(robot) {}

  // At the start of every episode: the steer history starts at 0 with no direction.
  void StartEpisode();
  // The commands the environment applied in one step.
  void Step(const WheelCommands& applied);

  double mean_effort() const {
    return steps_ > 0 ? effort_sum_ / static_cast<double>(steps_) : 0.0;
  }
  double reversals_per_episode() const { return episodes_ > 0 ? reversals_ / episodes_ : 0.0; }

 private:
  RobotParams robot_;
  std::array<double, kNumWheels> last_steer_{}, last_change_{};
  double effort_sum_{0.0}, reversals_{0.0};
  long steps_{0};
  int episodes_{0};
};

}  // namespace serl
