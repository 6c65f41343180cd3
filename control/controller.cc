#include "serl/control/controller.h"

#include <algorithm>
#include <cmath>

#include "serl/base/enum_names.h"
#include "serl/control/action_codec.h"
#include "serl/control/observation.h"

namespace serl {
namespace {

constexpr EnumNames<StopReason, 7> kStopReasonNames{{{StopReason::kNone, "none"},
                                                     {StopReason::kInactive, "inactive"},
                                                     {StopReason::kGoalReached, "goal_reached"},
                                                     {StopReason::kNonFinite, "non_finite_reading"},
                                                     {StopReason::kNotNewer, "not_newer"},
                                                     {StopReason::kStale, "stale"},
                                                     {StopReason::kPolicyFault, "policy_fault"}}};

bool Finite(const Measurement& m) {
  double sum = m.time_s + m.pose.x_m + m.pose.y_m + m.pose.theta_rad;
  for (const WheelState& w : m.wheels) sum += w.steer_rad + w.spin_rate_radps;
  return std::isfinite(sum);
}

}  // namespace

std::string_view ToString(StopReason reason) { return NameOf(kStopReasonNames, reason); }

Action AnalyticAction(const AnalyticController& law, const ControllerConfig& config,
                      const Pose2& estimate, const Pose2& goal, const WheelStates& measured) {
  return EncodeAction(law.Command(estimate, goal, measured), law.robot(), config.action_speed_gain);
}

Controller::Controller(const RobotParams& robot, const ControllerConfig& config,
                       ControlPolicy policy)
    : kinematics_(robot),
      config_(config),
      actor_(policy.actor ? std::optional<DeployedActor>(*policy.actor) : std::nullopt),
      residual_(policy.residual && policy.analytic.has_value()),
      residual_scale_(policy.residual_scale),
      timeout_s_(kTimeoutPeriods * config.control_dt_s),
      observation_(Eigen::VectorXd::Zero(ObservationSize(config))) {
  if (policy.analytic) analytic_.emplace(robot, *policy.analytic);
  stages_ = MakeStages({config_, robot, residual_ ? &*analytic_ : nullptr, residual_scale_});
  if (config_.pose_estimate == PoseEstimate::kFiltered)
    pose_filter_.emplace(kinematics_, config_.pose_filter_gain);
}

bool Controller::Configure(std::string* error) {
  std::string why;
  configured_ = false;
  if (!config_.Validate(&why)) {
    if (error != nullptr) *error = "env." + why;
    return false;
  }
  if (actor_ && (actor_->inputs() != observation_size() || actor_->outputs() != kActionSize)) {
    if (error != nullptr)
      *error = "the actor takes " + std::to_string(actor_->inputs()) + " observations and gives " +
               std::to_string(actor_->outputs()) + " actions; the controller's config has " +
               std::to_string(observation_size()) + " and " + std::to_string(kActionSize);
    return false;
  }
  if (analytic_ && !analytic_->gains().Validate(&why)) {
    if (error != nullptr) *error = "analytic." + why;
    return false;
  }
  if (!actor_ && (!analytic_ || residual_)) {
    if (error != nullptr)
      *error = "the controller has no policy: neither an actor nor analytic gains";
    return false;
  }
  configured_ = true;
  return true;
}

void Controller::Activate() { active_ = configured_; }

void Controller::Deactivate() { active_ = false; }

void Controller::Reset(const Pose2& goal) {
  goal_ = goal;
  started_ = false;
}

void Controller::Sense(const Measurement& m) {
  wheels_ = m.wheels;
  measured_pose_ = m.pose;
  if (!started_) {
    estimate_ = m.pose;
    if (pose_filter_) pose_filter_->Reset(m.pose, m.wheels);
    start_ = estimate_;
    for (std::size_t i = 0; i < kNumWheels; ++i) held_steer_rad_[i] = m.wheels[i].steer_rad;
    previous_action_ = Action{};
    commands_ = WheelCommands{};
    for (const auto& stage : stages_) stage->Reset();
    started_ = true;
  } else {
    // The policy acts once a period: odometry integrates over the period it was trained at.
    estimate_ =
        pose_filter_ ? pose_filter_->Update(m.pose, m.wheels, config_.control_dt_s) : m.pose;
  }
  last_time_s_ = m.time_s;
  ideal_ = WriteObservation(kinematics_, config_,
                            {estimate_, wheels_, previous_action_, goal_, start_}, &observation_);
}

void Controller::Act(Action* action) const {
  if (actor_) {
    actor_->Act(observation_.data(), action->data());
    return;
  }
  if (!analytic_ || residual_) {  // no policy of its own: the learner acts (training)
    action->fill(0.0);
    return;
  }
  *action = AnalyticAction(*analytic_, config_, estimate_, goal_, wheels_);
}

const WheelCommands& Controller::Command(const Action& policy_action) {
  ChainSignal signal{policy_action, {}};
  const StageInputs in{kinematics_, estimate_, goal_, wheels_, held_steer_rad_};
  bool recorded = false;
  for (const auto& stage : stages_) {
    if (!recorded && !stage->shapes_policy_action()) {
      for (int j = 0; j < kActionSize; ++j)
        previous_action_[j] = std::clamp(signal.action[j], -1.0, 1.0);
      recorded = true;
    }
    stage->Apply(in, &signal);
  }
  commands_ = signal.commands;
  for (std::size_t i = 0; i < kNumWheels; ++i) held_steer_rad_[i] = commands_[i].steer_rad;
  return commands_;
}

bool InStopSet(const ControllerConfig& config, const Pose2& estimate, const Pose2& measured,
               const Pose2& goal) {
  const bool estimate_inside =
      LinearDistance(estimate, goal) < config.stop_tolerance_scale * config.success_distance_m &&
      AngularDistance(estimate, goal) < config.stop_tolerance_scale * config.success_angle_rad;
  return estimate_inside && (!config.stop_checks_measurement ||
                             (LinearDistance(measured, goal) < config.success_distance_m &&
                              AngularDistance(measured, goal) < config.success_angle_rad));
}

bool Controller::InStopSet() const {
  return serl::InStopSet(config_, estimate_, measured_pose_, goal_);
}

const WheelCommands& Controller::Halt(StopReason reason) {
  stop_reason_ = reason;
  for (std::size_t i = 0; i < kNumWheels; ++i) commands_[i] = {held_steer_rad_[i], 0.0};
  return commands_;
}

bool Controller::FiniteAction(const Action& action) {
  for (const double a : action)
    if (!std::isfinite(a)) return false;
  return true;
}

bool Controller::Update(const Measurement& m, WheelCommands* commands) noexcept {
  if (!active_) return Stop(StopReason::kInactive, commands);
  if (!Finite(m)) return Stop(StopReason::kNonFinite, commands);
  if (started_ && !(m.time_s > last_time_s_)) return Stop(StopReason::kNotNewer, commands);
  if (started_ && m.time_s - last_time_s_ > timeout_s_) {
    // The estimate cannot be carried over the gap: it starts afresh from this measurement (the
    // approach's start pose, which normalizes the observation, is kept).
    const Pose2 start = start_;
    started_ = false;
    Sense(m);
    start_ = start;
    return Stop(StopReason::kStale, commands);
  }
  Sense(m);
  if (InStopSet()) return Stop(StopReason::kGoalReached, commands);
  Action action;
  Act(&action);
  if (!FiniteAction(action) || !observation_.allFinite())
    return Stop(StopReason::kPolicyFault, commands);
  *commands = Command(action);
  stop_reason_ = StopReason::kNone;
  return true;
}

}  // namespace serl
