#pragma once

#include "serl/kinematics/wheel.h"

namespace serl::testing {

// Every wheel commanded to the same steer and spin rate.
inline WheelCommands AllWheels(double steer_rad, double spin_radps) {
  WheelCommands c;
  for (WheelCommand& w : c) w = {steer_rad, spin_radps};
  return c;
}

}  // namespace serl::testing
