#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "serl/dynamics/env_config.h"
#include "serl/dynamics/simulator.h"
#include "serl/kinematics/pose_filter.h"
#include "serl/kinematics/swerve_kinematics.h"

namespace serl {

// Paper §II-D: per wheel (speed, sin β, cos β), each in [-1, 1]; index 3i + k for wheel i.
inline constexpr int kActionSize = 12;

// The names of the observation's values, in its order (UpdateIdealAndObservation fixes it):
// e_lin, e_ang, ideal_vx, ideal_vy, <w>_dvx, <w>_dvy for each wheel, ideal_omega, omega, and
// with paper_steer <w>_sin_steer, <w>_cos_steer for each wheel (<w> = fl, fr, rl, rr), and with
// previous_action prev_<action name> for each of the action's values.
std::vector<std::string> ObservationNames(ObservationLayout layout, bool previous_action);
// The action's 12 values, per wheel in order: <w>_speed, <w>_sin, <w>_cos.
std::vector<std::string> ActionNames();
using Action = std::array<double, kActionSize>;

enum class Truncation { kNone, kTimeLimit, kUnhealthy };
std::string_view ToString(Truncation truncation);  // "none", "time_limit", "unhealthy"

struct StepResult {
  double reward{0.0};
  bool terminated{false};  // reached the goal set S_g: the return ends here
  bool truncated{false};   // cut short (time limit, unhealthy simulator): the return goes on
  Truncation truncation{Truncation::kNone};
  std::string truncation_reason;  // the simulator's words when unhealthy
  double distance_m{0.0};         // d_lin after the step
  double angle_rad{0.0};          // d_ang after the step
};

// What the observation and eq. (1) read of the robot, apart from the goal: the measured state,
// the previous action and the steering the motors were last told. With the episode's start pose
// this is enough to compute both for any other goal (goal relabeling, docs/algorithms.md "Goal
// relabeling").
struct EnvSnapshot {
  SimState state;
  Action previous_action{};
  std::array<double, kNumWheels> commanded_steer_rad{};  // at a reset: the measured steer
};

// A step recomputed toward another goal: what Step would have returned for it.
struct RelabeledStep {
  double reward{0.0};
  bool terminated{false};
};

// The pose-regulation task of paper §II on any Simulator: the robot starts at (0, 0, 0) and must
// reach a goal pose. Reset and Step reuse preallocated storage and do not allocate.
class PoseRegulationEnv {
 public:
  PoseRegulationEnv(std::unique_ptr<Simulator> simulator, const RobotParams& robot_file,
                    const EnvConfig& config);

  int ObservationSize() const;
  static constexpr int ActionSize() { return kActionSize; }

  // Starts an episode toward X_WG; `seed` drives the simulator's sensor noise.
  const Eigen::VectorXd& Reset(const Pose2& X_WG, std::uint64_t seed);
  // One control step of the policy's action (through the steering filter, if any).
  const StepResult& Step(const Action& policy_action);
  const Eigen::VectorXd& Observation() const { return observation_; }

  // What the controllers see of the robot (policy observation, reward, goal test, the
  // analytic controller): the sensors' state, its pose the PoseFilter's estimate when
  // env.pose_estimate is filtered.
  const SimState& sensed_state() const { return sensed_; }
  // The state the next step starts from, and the (sensed) pose the episode started at.
  EnvSnapshot Snapshot() const { return {sensed_, previous_action_, commanded_steer_rad_}; }
  const Pose2& start_pose() const { return start_; }
  // The step from `before` to `after` (both of the current episode, the one since the last
  // Reset) as if the goal had been `goal`: its observations, eq. (1)'s reward and whether it ended
  // in the goal set, by the same functions Reset and Step use. `observation` and `next_observation`
  // must have ObservationSize() rows. Not for residual control: the base's share of the action
  // depended on the goal.
  RelabeledStep Relabel(const EnvSnapshot& before, const EnvSnapshot& after, const Pose2& goal,
                        Eigen::VectorXd* observation, Eigen::VectorXd* next_observation) const;

  // The wheel commands an action means: steer = atan2(sin, cos) less the file's offset (a zero
  // (sin, cos) keeps the current steer), spin = clip(g · speed, −1, 1) · v_max / r_i (g the
  // action speed gain), the (sin, cos) clipped to [-1, 1].
  WheelCommands DecodeAction(const Action& action) const;
  // The action that decodes to `commands` (speed = spin · r_i / (g v_max), direction = steer
  // plus the file's offset): how a controller that thinks in motor commands speaks to the env.
  Action EncodeAction(const WheelCommands& commands) const;

  // Residual RL: from now on every action a is applied as clip(a_base + scale · a), a_base the
  // encoded commands of `base` at the current state. An empty `base` removes it.
  using BaseController = std::function<WheelCommands(const PoseRegulationEnv&)>;
  void SetBaseController(BaseController base, double scale);

  const Simulator& simulator() const { return *simulator_; }
  // The simulated robot of the following episodes (Simulator::SetPlant).
  void SetPlant(const PlantOptions& options) { simulator_->SetPlant(options); }
  // The motor commands the last Step sent (after the residual sum, if any).
  const WheelCommands& applied_commands() const { return applied_; }
  const SwerveKinematics& kinematics() const { return kinematics_; }
  const EnvConfig& config() const { return config_; }
  const Pose2& goal() const { return goal_; }
  int steps() const { return steps_; }
  double initial_distance_m() const { return initial_distance_m_; }
  double initial_angle_rad() const { return initial_angle_rad_; }
  // The ideal twist (V^CoM, ω^i) at the current state, as in the observation.
  const Twist2& ideal_twist() const { return ideal_; }

 private:
  void UpdateIdealAndObservation();
  // sensed_ from the simulator's sensors (and the pose filter), after a reset or a step.
  void Sense(bool reset);
  bool SensedFinite() const;
  // The action after the steering average and filter (EnvConfig::steer_average_steps,
  // steer_filter_gain); `action` itself when both are off. Records `action` in the average's
  // history.
  Action SteeringSmoothed(const Action& action);
  // EnvConfig::wheel_commands = rigid: applied_ becomes the commands of its least-squares twist;
  // rigid_paced: of that twist scaled to the fastest commanded wheel's speed.
  void MakeWheelCommandsRigid();
  // Holds every wheel of applied_ at its last commanded steer while the new command is within
  // EnvConfig::steer_deadband_rad of it or leaves a cross-track velocity within
  // EnvConfig::steer_deadband_cross_speed of the limit.
  void ApplySteerDeadband();
  // The observation of `state` (with the previous action) toward `goal` in the current
  // episode (its normalizers are the start pose's distances to `goal`); returns the ideal twist
  // it holds.
  Twist2 ObservationFor(const SimState& state, const Action& previous, const Pose2& goal,
                        Eigen::VectorXd* observation) const;
  // Eq. (1) for a step: ideal of the state the action was chosen in, measured wheel and yaw
  // velocities of the state it produced, its distances to the goal.
  // `steer_change_rad` is Σ_i |Δβ_i| of the commanded steering over the step.
  double Reward(const Twist2& ideal_before, const SimState& after, double distance_m,
                double angle_rad, double steer_change_rad) const;
  bool InGoalSet(double distance_m, double angle_rad) const {
    return distance_m < config_.stop_tolerance_scale * config_.success_distance_m &&
           angle_rad < config_.stop_tolerance_scale * config_.success_angle_rad;
  }
  // Wheel i's reference velocity for the ideal twist (WheelReference).
  Eigen::Vector2d WheelReferenceVelocity(const Twist2& ideal, std::size_t wheel) const;

  std::unique_ptr<Simulator> simulator_;
  SwerveKinematics kinematics_;
  BaseController base_;
  // The last Step's action, filtered (EnvConfig::previous_action, steer_filter_gain).
  Action previous_action_{};
  // The policy's last actions, the newest first, and how many of them this episode has had
  // (EnvConfig::steer_average_steps).
  std::array<Action, kMaxSteerAverageSteps - 1> policy_history_{};
  int policy_history_size_{0};
  double residual_scale_{1.0};
  WheelCommands applied_{};
  std::array<double, kNumWheels> commanded_steer_rad_{};  // EnvSnapshot::commanded_steer_rad
  EnvConfig config_;
  double max_yaw_rate_radps_;
  Pose2 goal_;
  Pose2 start_;
  std::optional<PoseFilter> pose_filter_;
  SimState sensed_;
  int steps_{0};
  double initial_distance_m_{0.0};
  double initial_angle_rad_{0.0};
  Twist2 ideal_;
  Eigen::VectorXd observation_;
  StepResult result_;
};

// Linear and angular distance of pose X_WR to goal X_WG (paper §II-C).
double LinearDistance(const Pose2& X_WR, const Pose2& X_WG);
double AngularDistance(const Pose2& X_WR, const Pose2& X_WG);

}  // namespace serl
