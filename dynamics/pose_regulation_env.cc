#include "serl/dynamics/pose_regulation_env.h"

#include <algorithm>
#include <cmath>

#include "serl/base/enum_names.h"
#include "serl/kinematics/angle.h"
#include "serl/kinematics/ideal_reference.h"
#include "serl/kinematics/normalized_distance.h"
#include "serl/kinematics/steer_then_drive.h"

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

constexpr int kPaperObservationSize = 14;
constexpr EnumNames<Truncation, 3> kTruncationNames{{{Truncation::kNone, "none"},
                                                     {Truncation::kTimeLimit, "time_limit"},
                                                     {Truncation::kUnhealthy, "unhealthy"}}};
constexpr int kSteerObservationSize = 2 * static_cast<int>(kNumWheels);

}  // namespace

std::string_view ToString(Truncation truncation) { return NameOf(kTruncationNames, truncation); }

double LinearDistance(const Pose2& X_WR, const Pose2& X_WG) {
  return std::hypot(X_WG.x_m - X_WR.x_m, X_WG.y_m - X_WR.y_m);
}

double AngularDistance(const Pose2& X_WR, const Pose2& X_WG) {
  return std::abs(WrapAngle(X_WG.theta_rad - X_WR.theta_rad));
}

PoseRegulationEnv::PoseRegulationEnv(std::unique_ptr<Simulator> simulator,
                                     const RobotParams& robot_file, const EnvConfig& config)
    : simulator_(std::move(simulator)),
      kinematics_(robot_file),
      config_(config),
      max_yaw_rate_radps_(MaxYawRate(robot_file)),
      observation_(Eigen::VectorXd::Zero(ObservationSize())) {
  if (config_.pose_estimate == PoseEstimate::kFiltered)
    pose_filter_.emplace(kinematics_, config_.pose_filter_gain);
}

bool PoseRegulationEnv::SensedFinite() const {
  double sum = sensed_.pose.x_m + sensed_.pose.y_m + sensed_.pose.theta_rad + sensed_.twist.vx_mps +
               sensed_.twist.vy_mps + sensed_.twist.omega_radps;
  for (const WheelState& w : sensed_.wheels) sum += w.steer_rad + w.spin_rate_radps;
  return std::isfinite(sum);
}

void PoseRegulationEnv::Sense(bool reset) {
  sensed_ = simulator_->State();
  if (!pose_filter_) return;
  if (reset) {
    pose_filter_->Reset(sensed_.pose, sensed_.wheels);
  } else {
    sensed_.pose = pose_filter_->Update(sensed_.pose, sensed_.wheels, config_.control_dt_s);
  }
}

std::vector<std::string> ObservationNames(ObservationLayout layout, bool previous_action) {
  std::vector<std::string> names = {"e_lin", "e_ang", "ideal_vx", "ideal_vy"};
  for (std::string_view w : kWheelNames) {
    names.push_back(std::string(w) + "_dvx");
    names.push_back(std::string(w) + "_dvy");
  }
  names.push_back("ideal_omega");
  names.push_back("omega");
  if (layout == ObservationLayout::kPaperSteer) {
    for (std::string_view w : kWheelNames) {
      names.push_back(std::string(w) + "_sin_steer");
      names.push_back(std::string(w) + "_cos_steer");
    }
  }
  if (previous_action)
    for (const std::string& a : ActionNames()) names.push_back("prev_" + a);
  return names;
}

std::vector<std::string> ActionNames() {
  std::vector<std::string> names;
  for (std::string_view w : kWheelNames)
    for (const char* part : {"_speed", "_sin", "_cos"}) names.push_back(std::string(w) + part);
  return names;
}

int PoseRegulationEnv::ObservationSize() const {
  const int layout = config_.observation == ObservationLayout::kPaper
                         ? kPaperObservationSize
                         : kPaperObservationSize + kSteerObservationSize;
  return layout + (config_.previous_action ? kActionSize : 0);
}

const Eigen::VectorXd& PoseRegulationEnv::Reset(const Pose2& X_WG, std::uint64_t seed) {
  goal_ = X_WG;
  steps_ = 0;
  applied_ = WheelCommands{};
  previous_action_ = Action{};
  policy_history_size_ = 0;
  simulator_->Reset(Pose2{}, seed);
  Sense(true);
  for (std::size_t i = 0; i < kNumWheels; ++i)
    commanded_steer_rad_[i] = sensed_.wheels[i].steer_rad;
  start_ = sensed_.pose;
  initial_distance_m_ = LinearDistance(start_, goal_);
  initial_angle_rad_ = AngularDistance(start_, goal_);
  result_ = StepResult{};
  result_.distance_m = initial_distance_m_;
  result_.angle_rad = initial_angle_rad_;
  UpdateIdealAndObservation();
  return observation_;
}

WheelCommands PoseRegulationEnv::DecodeAction(const Action& action) const {
  const RobotParams& robot = kinematics_.robot();
  const WheelStates& wheels = sensed_.wheels;
  WheelCommands commands;
  for (std::size_t i = 0; i < kNumWheels; ++i) {
    const double speed = std::clamp(config_.action_speed_gain * action[3 * i], -1.0, 1.0) *
                         robot.limits.wheel_speed_mps;
    const double sin_beta = std::clamp(action[3 * i + 1], -1.0, 1.0);
    const double cos_beta = std::clamp(action[3 * i + 2], -1.0, 1.0);
    const bool has_direction = std::hypot(sin_beta, cos_beta) > 1e-6;
    commands[i].steer_rad =
        has_direction ? WrapAngle(std::atan2(sin_beta, cos_beta) - robot.wheels[i].steer_offset_rad)
                      : wheels[i].steer_rad;
    commands[i].spin_rate_radps = speed / robot.wheels[i].radius_m;
  }
  return commands;
}

Action PoseRegulationEnv::EncodeAction(const WheelCommands& commands) const {
  const RobotParams& robot = kinematics_.robot();
  Action action;
  for (std::size_t i = 0; i < kNumWheels; ++i) {
    const double direction = commands[i].steer_rad + robot.wheels[i].steer_offset_rad;
    action[3 * i] = commands[i].spin_rate_radps * robot.wheels[i].radius_m /
                    (robot.limits.wheel_speed_mps * config_.action_speed_gain);
    action[3 * i + 1] = std::sin(direction);
    action[3 * i + 2] = std::cos(direction);
  }
  return action;
}

void PoseRegulationEnv::SetBaseController(BaseController base, double scale) {
  base_ = std::move(base);
  residual_scale_ = scale;
}

Action PoseRegulationEnv::SteeringSmoothed(const Action& policy_action) {
  constexpr std::size_t kSteerComponents[] = {1, 2};  // <w>_sin, <w>_cos of wheel w's triple
  Action smoothed = policy_action;
  const int average_steps = config_.steer_average_steps;
  if (average_steps > 1) {
    Action clamped = policy_action;
    for (double& a : clamped) a = std::clamp(a, -1.0, 1.0);
    // Binomial weights C(n − 1, k) / 2^(n − 1) over the n actions there are, k = 0 the newest.
    const int taps = std::min(average_steps, policy_history_size_ + 1);
    std::array<double, kMaxSteerAverageSteps> weight{1.0};
    for (int n = 1; n < taps; ++n)
      for (int k = n; k > 0; --k) weight[k] += weight[k - 1];
    const double scale = std::ldexp(1.0, 1 - taps);
    for (std::size_t i = 0; i < kNumWheels; ++i) {
      for (const std::size_t c : kSteerComponents) {
        const std::size_t j = 3 * i + c;
        double sum = weight[0] * clamped[j];
        for (int k = 1; k < taps; ++k) sum += weight[k] * policy_history_[k - 1][j];
        smoothed[j] = scale * sum;
      }
    }
    std::copy_backward(policy_history_.begin(), policy_history_.end() - 1, policy_history_.end());
    policy_history_[0] = clamped;
    policy_history_size_ = std::min(policy_history_size_ + 1, kMaxSteerAverageSteps - 1);
  }
  const double alpha = config_.steer_filter_gain;
  if (alpha >= 1.0) return smoothed;
  for (std::size_t i = 0; i < kNumWheels; ++i) {
    for (const std::size_t c : kSteerComponents) {
      const std::size_t j = 3 * i + c;
      const double a = std::clamp(smoothed[j], -1.0, 1.0);
      smoothed[j] = previous_action_[j] + alpha * (a - previous_action_[j]);
    }
  }
  return smoothed;
}

void PoseRegulationEnv::MakeWheelCommandsRigid() {
  // Eq. (K3) of the commands, each read as the wheel state it asks for, then that twist's
  // commands (K2, from the measured steer) as the analytic controller sends them.
  WheelStates commanded;
  for (std::size_t i = 0; i < kNumWheels; ++i)
    commanded[i] = {applied_[i].steer_rad, applied_[i].spin_rate_radps};
  Twist2 V = kinematics_.ToBodyTwist(commanded).twist;
  if (config_.wheel_commands == WheelCommandMode::kRigidPaced) {
    // The fit's wheels are the asks projected onto one twist: asks that disagree in direction
    // shrink it. Paced, its fastest wheel moves at the fastest ask instead (no pace without one).
    double fastest_ask_mps = 0.0;
    for (std::size_t i = 0; i < kNumWheels; ++i)
      fastest_ask_mps =
          std::max(fastest_ask_mps, kinematics_.ContactVelocity(commanded[i], i).norm());
    constexpr double kNoFit_mps = 1e-9;  // asks that cancel out fit no direction to pace
    const double fastest_fit_mps = kinematics_.MaxWheelSpeed(V);
    V = Scaled(V, fastest_fit_mps > kNoFit_mps ? fastest_ask_mps / fastest_fit_mps : 0.0);
  }
  V = kinematics_.Desaturate(V);
  applied_ =
      CompensateMisalignment(kinematics_.ToWheelCommandsFrom(V, sensed_.wheels), sensed_.wheels);
}

void PoseRegulationEnv::ApplySteerDeadband() {
  const double band_rad = config_.steer_deadband_rad;
  const RobotParams& robot = kinematics_.robot();
  const double cross_speed_mps = config_.steer_deadband_cross_speed * robot.limits.wheel_speed_mps;
  if (band_rad <= 0.0 && cross_speed_mps <= 0.0) return;
  for (std::size_t i = 0; i < kNumWheels; ++i) {
    double& steer = applied_[i].steer_rad;
    const double move_rad = std::abs(WrapAngle(steer - commanded_steer_rad_[i]));
    // The velocity the wheel misses by pointing along the held steer: its commanded contact
    // velocity's component across that direction.
    const auto cross_mps = [&] {
      const double speed_mps = std::abs(applied_[i].spin_rate_radps) * robot.wheels[i].radius_m;
      return speed_mps * std::sin(std::min(move_rad, kPi / 2));
    };
    if (move_rad <= band_rad || (cross_speed_mps > 0.0 && cross_mps() <= cross_speed_mps))
      steer = commanded_steer_rad_[i];
  }
}

const StepResult& PoseRegulationEnv::Step(const Action& policy_action) {
  const Twist2 ideal_before = ideal_;
  const Action action = SteeringSmoothed(policy_action);
  if (base_) {
    Action total = EncodeAction(base_(*this));
    for (int j = 0; j < kActionSize; ++j)
      total[j] = std::clamp(total[j] + residual_scale_ * action[j], -1.0, 1.0);
    applied_ = DecodeAction(total);
  } else {
    applied_ = DecodeAction(action);
  }
  if (config_.wheel_commands != WheelCommandMode::kIndependent) MakeWheelCommandsRigid();
  ApplySteerDeadband();
  simulator_->Command(applied_);
  simulator_->Advance(config_.control_dt_s);
  const std::array<double, kNumWheels> commanded_before = commanded_steer_rad_;
  for (std::size_t i = 0; i < kNumWheels; ++i) commanded_steer_rad_[i] = applied_[i].steer_rad;
  ++steps_;
  for (int j = 0; j < kActionSize; ++j) previous_action_[j] = std::clamp(action[j], -1.0, 1.0);

  Sense(false);
  const Pose2& X_WR = sensed_.pose;
  result_.distance_m = LinearDistance(X_WR, goal_);
  result_.angle_rad = AngularDistance(X_WR, goal_);
  result_.reward = Reward(ideal_before, sensed_, result_.distance_m, result_.angle_rad,
                          SteerChange(commanded_before, commanded_steer_rad_));
  result_.terminated = InGoalSet(result_.distance_m, result_.angle_rad);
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
  } else if (!result_.terminated && steps_ >= config_.max_steps) {
    result_.truncation = Truncation::kTimeLimit;
  }
  result_.truncated = result_.truncation != Truncation::kNone;
  if (result_.truncation == Truncation::kUnhealthy) {
    observation_.setZero();
  } else {
    UpdateIdealAndObservation();
  }
  return result_;
}

Eigen::Vector2d PoseRegulationEnv::WheelReferenceVelocity(const Twist2& ideal,
                                                          std::size_t wheel) const {
  return config_.wheel_reference == WheelReference::kCom
             ? Eigen::Vector2d(ideal.vx_mps, ideal.vy_mps)
             : kinematics_.ContactVelocity(ideal, wheel);
}

RelabeledStep PoseRegulationEnv::Relabel(const EnvSnapshot& before, const EnvSnapshot& after,
                                         const Pose2& goal, Eigen::VectorXd* observation,
                                         Eigen::VectorXd* next_observation) const {
  const Twist2 ideal_before =
      ObservationFor(before.state, before.previous_action, goal, observation);
  ObservationFor(after.state, after.previous_action, goal, next_observation);
  const double distance_m = LinearDistance(after.state.pose, goal);
  const double angle_rad = AngularDistance(after.state.pose, goal);
  return {Reward(ideal_before, after.state, distance_m, angle_rad,
                 SteerChange(before.commanded_steer_rad, after.commanded_steer_rad)),
          InGoalSet(distance_m, angle_rad)};
}

double PoseRegulationEnv::Reward(const Twist2& ideal_before, const SimState& state,
                                 double distance_m, double angle_rad,
                                 double steer_change_rad) const {
  // Eq. (1): r = −d_lin − d_ang − Σ_i ‖u_i − V_i^ref‖² − |ω − ω^i|, each term weighted; then
  // our steering term −w_β Σ_i |Δβ_i| and step cost −w_t (not in the paper; 0 by default).
  double wheel_error = 0.0;
  for (std::size_t i = 0; i < kNumWheels; ++i) {
    wheel_error +=
        (kinematics_.ContactVelocity(state.wheels[i], i) - WheelReferenceVelocity(ideal_before, i))
            .squaredNorm();
  }
  const double yaw_error = std::abs(state.twist.omega_radps - ideal_before.omega_radps);
  const RewardWeights& w = config_.reward;
  return -w.linear * distance_m - w.angular * angle_rad - w.wheel_velocity * wheel_error -
         w.yaw_rate * yaw_error - w.steer_change * steer_change_rad - w.step_cost;
}

void PoseRegulationEnv::UpdateIdealAndObservation() {
  ideal_ = ObservationFor(sensed_, previous_action_, goal_, &observation_);
}

Twist2 PoseRegulationEnv::ObservationFor(const SimState& state, const Action& previous,
                                         const Pose2& goal, Eigen::VectorXd* observation) const {
  // The single place that fixes the observation's index order (paper §II-D):
  //   0 e_l   linear error / max(initial, ε_lin)
  //   1 e_a   signed heading error / max(initial, ε_ang)
  //   2,3     ideal V_x^CoM, V_y^CoM (body frame) / v_max
  //   4+2i,5+2i  wheel i's contact velocity minus its reference (WheelReference), x and y, / v_max
  //   12      ideal yaw rate ω^i / ω_max
  //   13      measured yaw rate ω / ω_max
  //   14+2i,15+2i (paper_steer only) sin β_i, cos β_i of the encoder angle
  //   then, with previous_action, the previous step's action (clipped to [−1, 1])
  const Twist2 ideal = IdealTwist(state.pose, goal, kinematics_, config_.ideal);
  const double v_max = kinematics_.robot().limits.wheel_speed_mps;
  const Pose2 X_RG = Between(state.pose, goal);
  Eigen::VectorXd& o = *observation;
  o[0] = NormalizedDistance(LinearDistance(state.pose, goal), LinearDistance(start_, goal),
                            config_.success_distance_m);
  o[1] =
      NormalizedDistance(X_RG.theta_rad, AngularDistance(start_, goal), config_.success_angle_rad);
  o[2] = ideal.vx_mps / v_max;
  o[3] = ideal.vy_mps / v_max;
  for (std::size_t i = 0; i < kNumWheels; ++i) {
    const Eigen::Vector2d error =
        kinematics_.ContactVelocity(state.wheels[i], i) - WheelReferenceVelocity(ideal, i);
    o[4 + 2 * i] = error.x() / v_max;
    o[5 + 2 * i] = error.y() / v_max;
  }
  o[12] = ideal.omega_radps / max_yaw_rate_radps_;
  o[13] = state.twist.omega_radps / max_yaw_rate_radps_;
  if (config_.observation == ObservationLayout::kPaperSteer) {
    for (std::size_t i = 0; i < kNumWheels; ++i) {
      o[kPaperObservationSize + 2 * i] = std::sin(state.wheels[i].steer_rad);
      o[kPaperObservationSize + 2 * i + 1] = std::cos(state.wheels[i].steer_rad);
    }
  }
  if (config_.previous_action) {
    const int first = static_cast<int>(o.size()) - kActionSize;
    for (int j = 0; j < kActionSize; ++j) o[first + j] = previous[j];
  }
  o = o.cwiseMax(-config_.observation_clip).cwiseMin(config_.observation_clip);
  return ideal;
}

}  // namespace serl
