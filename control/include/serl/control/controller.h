#pragma once

#include <Eigen/Core>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "serl/agents/analytic_controller.h"
#include "serl/agents/mlp.h"
#include "serl/control/action_stage.h"
#include "serl/control/deployed_actor.h"
#include "serl/control/env_config.h"
#include "serl/control/measurement.h"
#include "serl/kinematics/pose_filter.h"

namespace serl {

// The default timeout in control periods: a few lost measurements, not a stalled sensor.
inline constexpr double kTimeoutPeriods = 5.0;

// Why the controller commanded a stop (spin 0, steering held) instead of driving.
enum class StopReason {
  kNone,         // it drove
  kInactive,     // not configured and activated, or deactivated
  kGoalReached,  // the estimate is inside the stop tolerance
  kNonFinite,    // a reading was NaN or infinite
  kNotNewer,     // the measurement is not newer than the last one
  kStale,        // more than the timeout since the last measurement
  kPolicyFault,  // the observation or the policy's action was not finite
};
std::string_view ToString(StopReason reason);

// The policy at the head of the chain: an actor alone, the analytic law alone, or the actor as
// a residual on the law. In training the learner acts in the actor's place (no actor here).
struct ControlPolicy {
  std::optional<Mlp<float>> actor;
  std::optional<AnalyticGains> analytic;  // the law alone, or a residual's base
  bool residual{false};                   // the action is a residual on the law
  double residual_scale{0.3};
};

// The action that makes the chain send the analytic law's commands (EncodeAction of them).
Action AnalyticAction(const AnalyticController& law, const ControllerConfig& config,
                      const Pose2& estimate, const Pose2& goal, const WheelStates& measured);

// The stop set: both distances of the estimate within stop_tolerance_scale of the success
// tolerances and, with stop_checks_measurement, both of the measured pose within the tolerances.
bool InStopSet(const ControllerConfig& config, const Pose2& estimate, const Pose2& measured,
               const Pose2& goal);

// The whole robot-side chain (docs/control.md "The controller"): a measurement in, then the pose
// estimate (K8), the observation with the ideal reference (K6), the policy, every action stage
// of control/stages/ and the stop, and wheel commands out. serl's environment runs it between
// the simulator and the learner; a robot runs it between its sensors and its motors.
// Lifecycle as ros2_control's: Configure, Activate, Update each period, Deactivate. Update
// neither throws nor allocates.
class Controller {
 public:
  Controller(const RobotParams& robot, const ControllerConfig& config, ControlPolicy policy);

  // Checks the config and the actor's sizes against it; false (with the reason) if they do not
  // fit, and the controller then stays inactive.
  bool Configure(std::string* error);
  void Activate();
  void Deactivate();
  bool active() const { return active_; }

  // A new goal: the next measurement starts the approach (estimate, start pose, stages).
  void Reset(const Pose2& goal);
  // One period: the commands for measurement m. False when it commanded a stop (stop_reason()).
  bool Update(const Measurement& m, WheelCommands* commands) noexcept;
  StopReason stop_reason() const { return stop_reason_; }

  // The chain in pieces, as the environment drives it in training (an outside action in place
  // of the policy's): sense, then act or take an action, then command.
  void Sense(const Measurement& m);
  // The policy's action for the current observation.
  void Act(Action* action) const;
  // The action through every stage; the commands the motors are told.
  const WheelCommands& Command(const Action& policy_action);
  bool InStopSet() const;
  // Commands the safe stop (spin 0, steering held) for `reason`; the commands it sets.
  const WheelCommands& Halt(StopReason reason);
  static bool FiniteAction(const Action& action);

  const ControllerConfig& config() const { return config_; }
  const SwerveKinematics& kinematics() const { return kinematics_; }
  const std::vector<std::unique_ptr<ActionStage>>& stages() const { return stages_; }
  // The analytic law (null for an actor alone).
  const AnalyticController* analytic() const { return analytic_ ? &*analytic_ : nullptr; }
  bool residual() const { return residual_; }
  double residual_scale() const { return residual_scale_; }
  int observation_size() const { return static_cast<int>(observation_.size()); }
  const Eigen::VectorXd& observation() const { return observation_; }
  const Pose2& estimate() const { return estimate_; }
  const WheelStates& measured_wheels() const { return wheels_; }
  const Pose2& goal() const { return goal_; }
  const Pose2& start() const { return start_; }
  const Twist2& ideal_twist() const { return ideal_; }
  const Action& previous_action() const { return previous_action_; }
  const std::array<double, kNumWheels>& held_steer_rad() const { return held_steer_rad_; }
  const WheelCommands& commands() const { return commands_; }

 private:
  bool Stop(StopReason reason, WheelCommands* commands) {
    *commands = Halt(reason);
    return false;
  }

  SwerveKinematics kinematics_;
  ControllerConfig config_;
  std::optional<AnalyticController> analytic_;  // the law alone, or a residual's base
  std::vector<std::unique_ptr<ActionStage>> stages_;
  std::optional<PoseFilter> pose_filter_;
  // The actor as the exported header computes it; its workspaces are scratch of Act, which
  // leaves the controller's state as it was.
  std::optional<DeployedActor> actor_;
  bool residual_;
  double residual_scale_;

  bool configured_{false}, active_{false};
  bool started_{false};  // the approach has had its first measurement
  double timeout_s_;     // kTimeoutPeriods control periods: a later measurement stops the robot
  double last_time_s_{0.0};
  StopReason stop_reason_{StopReason::kInactive};
  Pose2 goal_, start_, estimate_, measured_pose_;
  WheelStates wheels_{};
  Twist2 ideal_;
  Eigen::VectorXd observation_;
  Action previous_action_{};
  std::array<double, kNumWheels> held_steer_rad_{};
  WheelCommands commands_{};
};

}  // namespace serl
