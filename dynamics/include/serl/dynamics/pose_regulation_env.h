#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "serl/control/controller.h"
#include "serl/control/env_config.h"
#include "serl/control/measurement.h"
#include "serl/control/observation.h"
#include "serl/dynamics/simulator.h"
#include "serl/kinematics/swerve_kinematics.h"

namespace serl {

// Why an episode was cut short: its time ran out, the simulator became unhealthy, or the
// controller gave an action that is not finite (it then commanded the safe stop instead).
enum class Truncation { kNone, kTimeLimit, kUnhealthy, kControllerFault };
// "none", "time_limit", "unhealthy", "controller_fault"
std::string_view ToString(Truncation truncation);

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
  SimState state;       // its pose the controller's estimate
  Pose2 measured_pose;  // the sensor's reading of it
  Action previous_action{};
  std::array<double, kNumWheels> commanded_steer_rad{};  // at a reset: the measured steer
};

// A step recomputed toward another goal: what Step would have returned for it.
struct RelabeledStep {
  double reward{0.0};
  bool terminated{false};
};

// The pose-regulation task of paper §II on any Simulator: the robot starts at (0, 0, 0) and must
// reach a goal pose. The environment is the plant, eq. (1)'s reward and the episode's end around
// the controller's chain (serl::Controller): every step it hands the controller the simulator's
// measurement and the action to take, and sends the controller's commands to the motors.
// Reset and Step reuse preallocated storage and do not allocate.
class PoseRegulationEnv {
 public:
  // `policy` is what the controller holds at the chain's head: for training, nothing (the
  // learner acts) or a residual's analytic base; for evaluation, the controller's own policy.
  PoseRegulationEnv(std::unique_ptr<Simulator> simulator, const RobotParams& robot_file,
                    const EnvConfig& config, ControlPolicy policy = {});

  int ObservationSize() const { return controller_.observation_size(); }
  static constexpr int ActionSize() { return kActionSize; }

  // Starts an episode toward X_WG; `seed` drives the simulator's sensor noise.
  const Eigen::VectorXd& Reset(const Pose2& X_WG, std::uint64_t seed);
  // One control step of the action through the controller's stages.
  const StepResult& Step(const Action& policy_action);
  const Eigen::VectorXd& Observation() const {
    return unhealthy_ ? zero_observation_ : controller_.observation();
  }
  // The controller's own action for the current observation (its actor or analytic law).
  void ControllerAction(Action* action) const { controller_.Act(action); }

  // What the controllers see of the robot (policy observation, reward, goal test, the
  // analytic controller): the sensors' state, its pose the controller's estimate.
  const SimState& sensed_state() const { return sensed_; }
  // The measurement the last command was computed from (after a reset: the reset's).
  const Measurement& commanded_from() const { return commanded_from_; }
  // The measurement of the state the last step reached: the one the next command (or the stop)
  // is decided on.
  const Measurement& measurement() const { return measurement_; }
  // The state the next step starts from, and the (sensed) pose the episode started at.
  EnvSnapshot Snapshot() const {
    return {sensed_, measurement_.pose, controller_.previous_action(),
            controller_.held_steer_rad()};
  }
  const Pose2& start_pose() const { return controller_.start(); }
  // The step from `before` to `after` (both of the current episode, the one since the last
  // Reset) as if the goal had been `goal`: its observations, eq. (1)'s reward and whether it ended
  // in the goal set, by the same functions Reset and Step use. `observation` and `next_observation`
  // must have ObservationSize() rows. Not for residual control: the base's share of the action
  // depended on the goal.
  RelabeledStep Relabel(const EnvSnapshot& before, const EnvSnapshot& after, const Pose2& goal,
                        Eigen::VectorXd* observation, Eigen::VectorXd* next_observation) const;

  const Simulator& simulator() const { return *simulator_; }
  // The simulated robot of the following episodes (Simulator::SetPlant).
  void SetPlant(const PlantOptions& options) { simulator_->SetPlant(options); }
  // The motor commands the last Step sent (after every stage).
  const WheelCommands& applied_commands() const { return controller_.commands(); }
  const Controller& controller() const { return controller_; }
  const SwerveKinematics& kinematics() const { return controller_.kinematics(); }
  const EnvConfig& config() const { return config_; }
  const Pose2& goal() const { return controller_.goal(); }
  int steps() const { return steps_; }
  double initial_distance_m() const { return initial_distance_m_; }
  double initial_angle_rad() const { return initial_angle_rad_; }
  // The ideal twist (V^CoM, ω^i) at the current state, as in the observation.
  const Twist2& ideal_twist() const { return controller_.ideal_twist(); }

 private:
  // The simulator's readings as the controller's measurement; sensed_ from them and the
  // controller's estimate.
  void Sense();
  bool SensedFinite() const;
  // Eq. (1) for a step: ideal and pose of the state the action was chosen in, measured wheel and
  // yaw velocities and pose of the state it produced, its distances to the goal.
  // `steer_change_rad` is Σ_i |Δβ_i| of the commanded steering over the step.
  double Reward(const Twist2& ideal_before, const Pose2& pose_before, const SimState& after,
                const Pose2& goal, double distance_m, double angle_rad,
                double steer_change_rad) const;

  std::unique_ptr<Simulator> simulator_;
  EnvConfig config_;
  Controller controller_;
  Measurement measurement_, commanded_from_;
  SimState sensed_;
  int steps_{0};
  bool unhealthy_{false};
  double initial_distance_m_{0.0};
  double initial_angle_rad_{0.0};
  Eigen::VectorXd zero_observation_;
  StepResult result_;
};

}  // namespace serl
