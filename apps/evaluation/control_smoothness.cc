#include "serl/evaluation/control_smoothness.h"

#include <cmath>

#include "serl/kinematics/angle.h"

namespace serl {
namespace {

// A steering reversal: the commanded steer moving one way by more than this, then the other.
constexpr double kReversalStep_rad = 0.01;

}  // namespace

void SmoothnessMeter::StartEpisode() {
  last_steer_ = {};
  last_change_ = {};
  ++episodes_;
}

void SmoothnessMeter::Step(const WheelCommands& applied) {
  const double v_max = robot_.limits.wheel_speed_mps;
  ++steps_;
  for (std::size_t i = 0; i < kNumWheels; ++i) {
    const WheelCommand& c = applied[i];
    effort_sum_ += std::pow(c.spin_rate_radps * robot_.wheels[i].radius_m / v_max, 2);
    const double change = WrapAngle(c.steer_rad - last_steer_[i]);
    if (std::abs(change) > kReversalStep_rad) {
      if (change * last_change_[i] < 0.0) reversals_ += 1.0;
      last_change_[i] = change;
      last_steer_[i] = c.steer_rad;
    }
  }
}

}  // namespace serl
