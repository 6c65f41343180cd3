#include "serl/dynamics/env_config.h"

#include "serl/kinematics/validate.h"

namespace serl {

bool EnvConfig::Validate(std::string* error) const {
  std::string ideal_error;
  if (!ideal.Validate(&ideal_error)) {
    if (error != nullptr) *error = "ideal." + ideal_error;
    return false;
  }
  return CheckInRange(error, "control_dt_s", control_dt_s, 1e-3, 1.0) &&
         CheckInRange(error, "max_steps", max_steps, 1, 1e6) &&
         CheckPositive(error, "success_distance_m", success_distance_m) &&
         CheckPositive(error, "success_angle_rad", success_angle_rad) &&
         CheckNonNegative(error, "reward.linear", reward.linear) &&
         CheckNonNegative(error, "reward.angular", reward.angular) &&
         CheckNonNegative(error, "reward.wheel_velocity", reward.wheel_velocity) &&
         CheckNonNegative(error, "reward.yaw_rate", reward.yaw_rate) &&
         CheckInRange(error, "observation_clip", observation_clip, 1.0, 1e3);
}

std::string_view ToString(WheelReference reference) {
  return reference == WheelReference::kCom ? "com" : "ik";
}

std::string_view ToString(ObservationLayout layout) {
  return layout == ObservationLayout::kPaper ? "paper" : "paper_steer";
}

bool Parse(std::string_view name, WheelReference* reference) {
  for (WheelReference r : {WheelReference::kCom, WheelReference::kIk}) {
    if (name == ToString(r)) {
      *reference = r;
      return true;
    }
  }
  return false;
}

bool Parse(std::string_view name, ObservationLayout* layout) {
  for (ObservationLayout l : {ObservationLayout::kPaper, ObservationLayout::kPaperSteer}) {
    if (name == ToString(l)) {
      *layout = l;
      return true;
    }
  }
  return false;
}

}  // namespace serl
