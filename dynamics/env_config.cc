#include "serl/dynamics/env_config.h"

#include "serl/base/enum_names.h"
#include "serl/base/validate.h"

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
         CheckNonNegative(error, "reward.steer_change", reward.steer_change) &&
         CheckNonNegative(error, "reward.step_cost", reward.step_cost) &&
         CheckInRange(error, "observation_clip", observation_clip, 1.0, 1e3) &&
         CheckPositive(error, "pose_filter_gain", pose_filter_gain) &&
         CheckInRange(error, "pose_filter_gain", pose_filter_gain, 0.0, 1.0) &&
         CheckPositive(error, "steer_filter_gain", steer_filter_gain) &&
         CheckInRange(error, "steer_filter_gain", steer_filter_gain, 0.0, 1.0) &&
         CheckInRange(error, "steer_average_steps", steer_average_steps, 1,
                      kMaxSteerAverageSteps) &&
         CheckInRange(error, "steer_deadband_rad", steer_deadband_rad, 0.0,
                      kMaxSteerDeadband_rad) &&
         CheckInRange(error, "steer_deadband_cross_speed", steer_deadband_cross_speed, 0.0,
                      kMaxSteerDeadbandCrossSpeed) &&
         CheckInRange(error, "action_speed_gain", action_speed_gain, 1.0, kMaxActionSpeedGain) &&
         CheckPositive(error, "stop_tolerance_scale", stop_tolerance_scale) &&
         CheckInRange(error, "stop_tolerance_scale", stop_tolerance_scale, 0.0, 1.0);
}

namespace {

constexpr EnumNames<WheelReference, 2> kWheelReferenceNames{
    {{WheelReference::kCom, "com"}, {WheelReference::kIk, "ik"}}};
constexpr EnumNames<ObservationLayout, 2> kObservationNames{
    {{ObservationLayout::kPaper, "paper"}, {ObservationLayout::kPaperSteer, "paper_steer"}}};

constexpr EnumNames<PoseEstimate, 2> kPoseEstimateNames{
    {{PoseEstimate::kMeasured, "measured"}, {PoseEstimate::kFiltered, "filtered"}}};

constexpr EnumNames<WheelCommandMode, 3> kWheelCommandNames{
    {{WheelCommandMode::kIndependent, "independent"},
     {WheelCommandMode::kRigid, "rigid"},
     {WheelCommandMode::kRigidPaced, "rigid_paced"}}};

}  // namespace

std::string_view ToString(WheelCommandMode mode) { return NameOf(kWheelCommandNames, mode); }
bool Parse(std::string_view name, WheelCommandMode* mode) {
  return ValueOf(kWheelCommandNames, name, mode);
}
std::string_view ToString(PoseEstimate estimate) { return NameOf(kPoseEstimateNames, estimate); }
bool Parse(std::string_view name, PoseEstimate* estimate) {
  return ValueOf(kPoseEstimateNames, name, estimate);
}
std::string_view ToString(WheelReference reference) {
  return NameOf(kWheelReferenceNames, reference);
}
std::string_view ToString(ObservationLayout layout) { return NameOf(kObservationNames, layout); }
bool Parse(std::string_view name, WheelReference* reference) {
  return ValueOf(kWheelReferenceNames, name, reference);
}
bool Parse(std::string_view name, ObservationLayout* layout) {
  return ValueOf(kObservationNames, name, layout);
}

}  // namespace serl
