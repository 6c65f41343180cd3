#include "serl/dynamics/pose_regulation_env.h"

#include <algorithm>
#include <cmath>

#include "serl/base/enum_names.h"
#include "serl/kinematics/angle.h"
#include "serl/kinematics/minimum_time_bound.h"

namespace serl {
namespace {

// Σ_i |Δβ_i|: how far the steering commands moved, each the short way round. A total-variation
// (L1) penalty on it stays as strong for small back-and-forth swings as for large ones.
double SteerChange(const std::array<double, kNumWheels>& before,
                   const std::array<double, kNumWheels>& after) {
  double total = 0.0;
  for (std::size_t i = 0; i < kNumWheels; ++i) total += std::abs(WrapAngle(after[i] - before[i]));
  return total;
}

constexpr EnumNames<Truncation, 4> kTruncationNames{
    {{Truncation::kNone, "none"},
     {Truncation::kTimeLimit, "time_limit"},
     {Truncation::kUnhealthy, "unhealthy"},
     {Truncation::kControllerFault, "controller_fault"}}};

}  // namespace

std::string_view ToString(Truncation truncation) { return NameOf(kTruncationNames, truncation); }

PoseRegulationEnv::PoseRegulationEnv(std::unique_ptr<Simulator> simulator,
                                     const RobotParams& robot_file, const EnvConfig& config,
                                     ControlPolicy policy)
    : simulator_(std::move(simulator)),
      config_(config),
      controller_(robot_file, config, std::move(policy)),
      zero_observation_(Eigen::VectorXd::Zero(controller_.observation_size())) {}

bool PoseRegulationEnv::SensedFinite() const {
  double sum = sensed_.pose.x_m + sensed_.pose.y_m + sensed_.pose.theta_rad + sensed_.twist.vx_mps +
               sensed_.twist.vy_mps + sensed_.twist.omega_radps;
  for (const WheelState& w : sensed_.wheels) sum += w.steer_rad + w.spin_rate_radps;
  return std::isfinite(sum);
}

void PoseRegulationEnv::Sense() {
  sensed_ = simulator_->State();
  measurement_ = {steps_ * config_.control_dt_s, sensed_.pose, sensed_.wheels};
  controller_.Sense(measurement_);
  sensed_.pose = controller_.estimate();
}

const Eigen::VectorXd& PoseRegulationEnv::Reset(const Pose2& X_WG, std::uint64_t seed) {
  steps_ = 0;
  unhealthy_ = false;
  simulator_->Reset(Pose2{}, seed);
  controller_.Reset(X_WG);
  Sense();
  commanded_from_ = measurement_;
  initial_distance_m_ = LinearDistance(start_pose(), X_WG);
  initial_angle_rad_ = AngularDistance(start_pose(), X_WG);
  result_ = StepResult{};
  result_.distance_m = initial_distance_m_;
  result_.angle_rad = initial_angle_rad_;
  return Observation();
}

const StepResult& PoseRegulationEnv::Step(const Action& policy_action) {
  const Twist2 ideal_before = controller_.ideal_twist();
  const Pose2 pose_before = sensed_.pose;
  const std::array<double, kNumWheels> commanded_before = controller_.held_steer_rad();
  commanded_from_ = measurement_;
  const bool fault = !Controller::FiniteAction(policy_action);
  simulator_->Command(fault ? controller_.Halt(StopReason::kPolicyFault)
                            : controller_.Command(policy_action));
  simulator_->Advance(config_.control_dt_s);
  ++steps_;

  Sense();
  const Pose2& X_WR = sensed_.pose;
  result_.distance_m = LinearDistance(X_WR, goal());
  result_.angle_rad = AngularDistance(X_WR, goal());
  result_.reward =
      Reward(ideal_before, pose_before, sensed_, goal(), result_.distance_m, result_.angle_rad,
             SteerChange(commanded_before, controller_.held_steer_rad()));
  result_.terminated = controller_.InStopSet();
  result_.truncation = Truncation::kNone;
  result_.truncation_reason.clear();
  if (!simulator_->Healthy() || !SensedFinite()) {
    result_.truncation = Truncation::kUnhealthy;
    // A simulator that calls a non-finite state healthy is unhealthy all the same.
    result_.truncation_reason = simulator_->Healthy()
                                    ? std::string("the simulator reported non-finite readings")
                                    : simulator_->UnhealthyReason();
    result_.terminated = false;
    result_.reward = 0.0;  // the state is meaningless; do not feed NaN to the learner
  } else if (fault) {
    result_.truncation = Truncation::kControllerFault;
    result_.truncation_reason = "the controller's action was not finite: it stopped the robot";
    result_.terminated = false;
    result_.reward = 0.0;
  } else if (!result_.terminated && steps_ >= config_.max_steps) {
    result_.truncation = Truncation::kTimeLimit;
  }
  result_.truncated = result_.truncation != Truncation::kNone;
  unhealthy_ = result_.truncation == Truncation::kUnhealthy;
  return result_;
}

RelabeledStep PoseRegulationEnv::Relabel(const EnvSnapshot& before, const EnvSnapshot& after,
                                         const Pose2& goal, Eigen::VectorXd* observation,
                                         Eigen::VectorXd* next_observation) const {
  const SwerveKinematics& k = kinematics();
  const Pose2& start = start_pose();
  const Twist2 ideal_before = WriteObservation(
      k, config_, {before.state.pose, before.state.wheels, before.previous_action, goal, start},
      observation);
  WriteObservation(k, config_,
                   {after.state.pose, after.state.wheels, after.previous_action, goal, start},
                   next_observation);
  const double distance_m = LinearDistance(after.state.pose, goal);
  const double angle_rad = AngularDistance(after.state.pose, goal);
  return {Reward(ideal_before, before.state.pose, after.state, goal, distance_m, angle_rad,
                 SteerChange(before.commanded_steer_rad, after.commanded_steer_rad)),
          InStopSet(config_, after.state.pose, after.measured_pose, goal)};
}

double PoseRegulationEnv::Reward(const Twist2& ideal_before, const Pose2& pose_before,
                                 const SimState& state, const Pose2& goal, double distance_m,
                                 double angle_rad, double steer_change_rad) const {
  // Eq. (1): r = −d_lin − d_ang − Σ_i ‖u_i − V_i^ref‖² − |ω − ω^i|, each term weighted; then
  // our steering term −w_β Σ_i |Δβ_i|, step cost −w_t and time lost against eq. (K10)
  // −w_l (1 − (B(s) − B(s'))/Δt) (not in the paper; 0 by default).
  const SwerveKinematics& k = kinematics();
  double wheel_error = 0.0;
  for (std::size_t i = 0; i < kNumWheels; ++i) {
    wheel_error += (k.ContactVelocity(state.wheels[i], i) -
                    WheelReferenceVelocity(k, config_.wheel_reference, ideal_before, i))
                       .squaredNorm();
  }
  const double yaw_error = std::abs(state.twist.omega_radps - ideal_before.omega_radps);
  const RewardWeights& w = config_.reward;
  double time_lost = 0.0;
  if (w.time_lost > 0.0) {
    // B to the stop set, the set the episode ends in.
    const GoalTolerance stop_set{config_.stop_tolerance_scale * config_.success_distance_m,
                                 config_.stop_tolerance_scale * config_.success_angle_rad};
    const double bound_saved_s = MinimumTimeBoundS(k.robot(), pose_before, goal, stop_set) -
                                 MinimumTimeBoundS(k.robot(), state.pose, goal, stop_set);
    time_lost = 1.0 - bound_saved_s / config_.control_dt_s;
  }
  return -w.linear * distance_m - w.angular * angle_rad - w.wheel_velocity * wheel_error -
         w.yaw_rate * yaw_error - w.steer_change * steer_change_rad - w.step_cost -
         w.time_lost * time_lost;
}

}  // namespace serl
