#include "serl/control/env_config.h"

#include <algorithm>

#include "serl/base/enum_names.h"
#include "serl/base/validate.h"
#include "serl/control/action_stage.h"

namespace serl {

bool ControllerConfig::Validate(std::string* error) const {
  if (drive_while_steering && wheel_commands == WheelCommandMode::kIndependent) {
    if (error != nullptr)
      *error =
          "drive_while_steering: only with wheel_commands rigid or rigid_paced (independent "
          "wheels are driven as the policy asks)";
    return false;
  }
  std::string ideal_error;
  if (!ideal.Validate(&ideal_error)) {
    if (error != nullptr) *error = "ideal." + ideal_error;
    return false;
  }
  return CheckInRange(error, "control_dt_s", control_dt_s, 1e-3, 1.0) &&
         CheckPositive(error, "success_distance_m", success_distance_m) &&
         CheckPositive(error, "success_angle_rad", success_angle_rad) &&
         CheckInRange(error, "observation_clip", observation_clip, 1.0, 1e3) &&
         CheckInRange(error, "pose_filter_gain", pose_filter_gain, kMinPoseFilterGain, 1.0) &&
         CheckPositive(error, "steer_filter_gain", steer_filter_gain) &&
         CheckInRange(error, "steer_filter_gain", steer_filter_gain, 0.0, 1.0) &&
         CheckInRange(error, "steer_average_steps", steer_average_steps, 1,
                      kMaxSteerAverageSteps) &&
         CheckInRange(error, "steer_deadband_rad", steer_deadband_rad, 0.0,
                      kMaxSteerDeadband_rad) &&
         CheckInRange(error, "steer_deadband_cross_speed", steer_deadband_cross_speed, 0.0,
                      kMaxSteerDeadbandCrossSpeed) &&
         CheckInRange(error, "action_speed_gain", action_speed_gain, 1.0, kMaxActionSpeedGain) &&
         CheckInRange(error, "stop_tolerance_scale", stop_tolerance_scale, kMinStopToleranceScale,
                      1.0);
}

bool EnvConfig::Validate(std::string* error) const {
  return ControllerConfig::Validate(error) && CheckInRange(error, "max_steps", max_steps, 1, 1e6) &&
         CheckNonNegative(error, "reward.linear", reward.linear) &&
         CheckNonNegative(error, "reward.angular", reward.angular) &&
         CheckNonNegative(error, "reward.wheel_velocity", reward.wheel_velocity) &&
         CheckNonNegative(error, "reward.yaw_rate", reward.yaw_rate) &&
         CheckNonNegative(error, "reward.steer_change", reward.steer_change) &&
         CheckNonNegative(error, "reward.step_cost", reward.step_cost) &&
         CheckNonNegative(error, "reward.time_lost", reward.time_lost);
}

bool ResidualConfig::Validate(std::string* error) const {
  return CheckInRange(error, "scale", scale, 1e-3, 2.0);
}

void VisitControllerConfig(ConfigVisitor& v, ControllerConfig* c) {
  v.Field("control_dt_s", &c->control_dt_s);
  v.Field("success_distance_m", &c->success_distance_m);
  v.Field("success_angle_rad", &c->success_angle_rad);
  EnumField(v, "wheel_reference", &c->wheel_reference, "com, ik");
  EnumField(v, "observation", &c->observation, "paper, paper_steer");
  v.Field("observation_clip", &c->observation_clip);
  v.Field("previous_action", &c->previous_action);
  EnumField(v, "pose_estimate", &c->pose_estimate, "measured, filtered");
  v.Field("pose_filter_gain", &c->pose_filter_gain);
  v.Field("stop_tolerance_scale", &c->stop_tolerance_scale);
  v.Field("stop_checks_measurement", &c->stop_checks_measurement);
  v.Section("ideal", [&] {
    v.Field("slow_down_distance_m", &c->ideal.slow_down_distance_m);
    v.Field("slow_down_angle_rad", &c->ideal.slow_down_angle_rad);
  });
  // Each action stage names its own keys (control/stages/).
  for (const StageDeclaration* stage : StageList())
    if (stage->visit_keys != nullptr) stage->visit_keys(v, c);
}

void VisitEnvConfig(ConfigVisitor& v, EnvConfig* c) {
  VisitControllerConfig(v, c);
  v.Field("max_steps", &c->max_steps);
  v.Section("reward", [&] {
    v.Field("linear", &c->reward.linear);
    v.Field("angular", &c->reward.angular);
    v.Field("wheel_velocity", &c->reward.wheel_velocity);
    v.Field("yaw_rate", &c->reward.yaw_rate);
    v.Field("steer_change", &c->reward.steer_change);
    v.Field("step_cost", &c->reward.step_cost);
    v.Field("time_lost", &c->reward.time_lost);
  });
}

bool TunableAfterTraining(std::string_view key) {
  // The stop, the estimate and the episode's length surround the policy; none of them changes
  // what an observation value or an action value means.
  for (const std::string_view tunable : {"stop_tolerance_scale", "stop_checks_measurement",
                                         "pose_estimate", "pose_filter_gain", "max_steps"})
    if (key == tunable) return true;
  KeyNames names;
  ControllerConfig config;
  for (const StageDeclaration* stage : StageList())
    if (stage->tunable_after_training && stage->visit_keys != nullptr)
      stage->visit_keys(names, &config);
  return std::find(names.keys.begin(), names.keys.end(), key) != names.keys.end();
}

void VisitResidualConfig(ConfigVisitor& v, ResidualConfig* c) {
  v.Field("enabled", &c->enabled);
  v.Field("scale", &c->scale);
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
