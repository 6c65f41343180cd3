#include "serl/control/action_codec.h"

#include <algorithm>
#include <cmath>

#include "serl/kinematics/angle.h"

namespace serl {

WheelCommands DecodeAction(const Action& action, const RobotParams& robot, double speed_gain,
                           const WheelStates& measured) {
  WheelCommands commands;
  for (std::size_t i = 0; i < kNumWheels; ++i) {
    const double speed =
        std::clamp(speed_gain * action[3 * i], -1.0, 1.0) * robot.limits.wheel_speed_mps;
    const double sin_beta = std::clamp(action[3 * i + 1], -1.0, 1.0);
    const double cos_beta = std::clamp(action[3 * i + 2], -1.0, 1.0);
    const bool has_direction = std::hypot(sin_beta, cos_beta) > 1e-6;
    commands[i].steer_rad =
        has_direction ? WrapAngle(std::atan2(sin_beta, cos_beta) - robot.wheels[i].steer_offset_rad)
                      : measured[i].steer_rad;
    commands[i].spin_rate_radps = speed / robot.wheels[i].radius_m;
  }
  return commands;
}

Action EncodeAction(const WheelCommands& commands, const RobotParams& robot, double speed_gain) {
  Action action;
  for (std::size_t i = 0; i < kNumWheels; ++i) {
    const double direction = commands[i].steer_rad + robot.wheels[i].steer_offset_rad;
    action[3 * i] = commands[i].spin_rate_radps * robot.wheels[i].radius_m /
                    (robot.limits.wheel_speed_mps * speed_gain);
    action[3 * i + 1] = std::sin(direction);
    action[3 * i + 2] = std::cos(direction);
  }
  return action;
}

}  // namespace serl
