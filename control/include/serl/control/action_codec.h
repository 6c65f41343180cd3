#pragma once

#include "serl/control/action_stage.h"
#include "serl/kinematics/robot_params.h"

namespace serl {

// The wheel commands an action means (paper §II-D): steer = atan2(sin, cos) less the file's
// offset (a zero (sin, cos) keeps the measured steer), spin = clip(g · speed, −1, 1) · v_max / r_i
// (g the action speed gain), the (sin, cos) clipped to [-1, 1].
WheelCommands DecodeAction(const Action& action, const RobotParams& robot, double speed_gain,
                           const WheelStates& measured);
// The action that decodes to `commands` (speed = spin · r_i / (g v_max), direction = steer plus
// the file's offset): how a controller that thinks in motor commands speaks through the chain.
Action EncodeAction(const WheelCommands& commands, const RobotParams& robot, double speed_gain);

}  // namespace serl
