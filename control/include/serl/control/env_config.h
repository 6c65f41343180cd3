#pragma once

#include <string>

#include "serl/base/config_visitor.h"
#include "serl/kinematics/ideal_reference.h"

namespace serl {

// Which velocity each wheel is compared with in the observation and in eq. (1)'s e^{V_xy}:
// the ideal CoM velocity (paper) or the wheel's own inverse-kinematics velocity for the ideal
// twist (which does not penalize the rotation part of the ideal motion).
enum class WheelReference { kCom, kIk };

// The paper's 14 values, or those plus sin/cos of the four steering angles (22), since the
// paper's observation does not show where the wheels point.
enum class ObservationLayout { kPaper, kPaperSteer };

// Weights of the four terms of eq. (1); the paper's are all 1.
struct RewardWeights {
  double linear{1.0};          // d_lin
  double angular{1.0};         // d_ang
  double wheel_velocity{1.0};  // e^{V_xy}
  double yaw_rate{1.0};        // e^{ω^i}
  // Ours, not the paper's: per radian of commanded steering change, Σ_i |Δβ_i| per step, a
  // price on steering chatter (docs/control.md "Smoothness").
  double steer_change{0.0};
  // Ours: a constant cost per step until the goal set is reached, a price on time itself.
  double step_cost{0.0};
  // Ours: per step, the fraction of it lost against eq. (K10)'s bound on the time to the goal,
  // 1 − (B(s) − B(s'))/Δt: 0 while the farthest wheel's contact point runs at the speed limit
  // straight to where the goal puts it, 1 standing still. Over an episode the terms sum to
  // (T − B(s_0))/Δt, so it prices time as the step cost does, but on the step that loses it
  // (docs/control.md "Time").
  double time_lost{0.0};
};

// How the decoded action reaches the motors: each wheel as the policy commands it (the paper's
// eight motors), or made rigid — the least-squares body twist of the eight commanded
// contact-velocity components (eq. K3), then that twist's wheel commands (K2, turned the short
// way) with each speed times the cosine of its wheel's remaining steering error, as the
// analytic controller drives. Wheels commanded to push different ways lock a robot by friction
// (measured on ODE: policies stalled for the whole episode, all four drive motors at full
// command and none turning); rigid commands cannot disagree. Rigid and paced: the same twist's
// direction and shape, scaled so that its fastest wheel moves as fast as the fastest commanded
// speed — four asks that disagree in direction keep their pace instead of averaging it away
// (docs/control.md "Time"); asks that already form one twist pass unchanged either way.
enum class WheelCommandMode { kIndependent, kRigid, kRigidPaced };

// The pose the controllers see (policy observation, reward, goal test, analytic and residual
// base): the pose sensor's, or the PoseFilter's fusion of it with wheel odometry (K8).
enum class PoseEstimate { kMeasured, kFiltered };

// The longest steering average EnvConfig::steer_average_steps allows.
inline constexpr int kMaxSteerAverageSteps = 4;
// The widest steering deadband EnvConfig::steer_deadband_rad allows (about 11°): a wheel that
// may point further off its command would scrub more than it steers.
inline constexpr double kMaxSteerDeadband_rad = 0.2;
// The largest EnvConfig::steer_deadband_cross_speed: a wheel told to move at half the limit or
// less may then never steer, which leaves too little of the wheels to turn the robot.
inline constexpr double kMaxSteerDeadbandCrossSpeed = 0.5;
// The smallest EnvConfig::stop_tolerance_scale: a stop within a tenth of the tolerance (5 mm
// of the paper's 5 cm) is already at what a pose sensor resolves; below it a robot may never
// stop.
inline constexpr double kMinStopToleranceScale = 0.1;
// The smallest EnvConfig::pose_filter_gain: below it the estimate is odometry alone, corrected
// by the sensor over more than 100 steps (5 s at 20 Hz), and drifts with every slip.
inline constexpr double kMinPoseFilterGain = 0.01;
// The largest EnvConfig::action_speed_gain: beyond it, half the policy's range would mean the
// limit.
inline constexpr double kMaxActionSpeedGain = 2.0;

// What the controller on the robot runs with (serl::Controller): its rate, the tolerance it
// normalizes and stops by, the observation, the pose estimate and the action stages
// (control/stages/). Every key is in the env: section of a config, as the robot-side half of it.
struct ControllerConfig {
  double control_dt_s{0.05};        // 20 Hz
  double success_distance_m{0.05};  // ε_lin
  double success_angle_rad{0.05};   // ε_ang
  WheelReference wheel_reference{WheelReference::kCom};
  ObservationLayout observation{ObservationLayout::kPaper};
  IdealReferenceConfig ideal;
  // Observations are clipped to ±this (normalized errors can exceed 1 when the robot runs away).
  double observation_clip{5.0};
  // Appends the previous step's action (12 values, zeros after a reset) to the observation: a
  // memory of what the motors were told, which the paper's observation lacks. With the steering
  // filter below, the filtered action: the filter's state.
  bool previous_action{false};
  // α of the steering filter: each step every wheel's commanded (sin, cos) pair moves this
  // fraction of the way to the policy's, f ← f + α (a − f) from f = 0 at a reset, so the wheel
  // points along a weighted mean of the recent commands (the first step's exactly). A policy that
  // swings its steering back and forth by ±A each step moves the wheels by α A / (2 − α); a
  // steady turn passes with a lag of about (1 − α)/α steps. The speeds pass unfiltered.
  // 1 (the default) is no filter.
  double steer_filter_gain{1.0};
  // N of the steering average: each wheel's commanded (sin, cos) pair is the binomial-weighted
  // mean of the policy's last N pairs ([1, 1]/2 at N = 2, [1, 2, 1]/4 at N = 3, [1, 3, 3, 1]/8
  // at N = 4; fewer after a reset, the weights of those there renormalized). Its gain at the
  // step rate's Nyquist frequency is zero, so a swing that reverses every step (the chatter
  // measured on ODE) does not reach the wheels, and a steady turn lags by only (N − 1)/2 steps.
  // Applied before the filter above; the speeds pass unaveraged. 1 (the default) is none.
  int steer_average_steps{1};
  // A deadband on every wheel's steering setpoint: the steer the simulator is told changes only
  // when the new command is more than this away from the one it holds (after the average and
  // filter above, and after a residual's base is added), so a command that wanders by less
  // never moves the steering motor. The wheel then points up to this far off the command.
  // 0 (the default) is none.
  double steer_deadband_rad{0.0};
  // A deadband on the velocity error the held steer leaves instead of on its angle, as a
  // fraction c of the wheel-speed limit: the steer also holds while the commanded contact
  // velocity's component across the held direction, |v| sin |Δβ| (|v| for |Δβ| ≥ 90°), is at
  // most c · v_max. A fast wheel then holds for less than a slow one (asin(c v_max / |v|)), and
  // one told to move at c · v_max or slower never steers. With steer_deadband_rad the wider of
  // the two bands holds. 0 (the default) is none.
  double steer_deadband_cross_speed{0.0};
  WheelCommandMode wheel_commands{WheelCommandMode::kIndependent};
  // Rigid wheel commands drive each wheel at its twist's speed while it steers, as the screw law
  // (eq. A2) does, instead of times the cosine of its remaining steering error (eq. A1's way).
  // Only with rigid wheel commands: independent ones are driven as the policy asks.
  bool drive_while_steering{false};
  // g of the action's speeds: a wheel is told clip(g · a, −1, 1) · v_max. At 1 (the default,
  // the paper's) a tanh policy reaches the wheel-speed limit only at its asymptote; above 1
  // it reaches it at a = 1/g, inside the range where its gradient still moves it.
  double action_speed_gain{1.0};
  PoseEstimate pose_estimate{PoseEstimate::kMeasured};
  double pose_filter_gain{0.2};  // g of (K8), in (0, 1]
  // The episode ends when the controllers' pose is within this fraction of ε_lin and ε_ang.
  // Below 1 a controller keeps driving past the tolerance's edge, so that a few mm of
  // estimate error still leave the true pose, on which success is scored, inside it.
  double stop_tolerance_scale{1.0};
  // The stop also asks the measured pose to be inside the success tolerances themselves. A
  // filtered estimate (K8) integrates the encoders, which overstate a turn that slipping wheels
  // made, and corrects only g of the difference each step; the estimate can then be inside the
  // stop set while the robot is outside the tolerance. The sensor confirms the arrival, and
  // until it does the controller drives on. false (the default) stops on the estimate alone.
  bool stop_checks_measurement{false};

  bool Validate(std::string* error) const;
};

// The environment's config: the controller's, and what only a simulated episode has, its
// length and eq. (1)'s reward.
struct EnvConfig : ControllerConfig {
  int max_steps{400};  // 20 s at 20 Hz, then truncated
  RewardWeights reward;

  bool Validate(std::string* error) const;
};

// Residual RL (docs/control.md "Residual RL"): the policy's action is added, times `scale`, to
// the analytic controller's (the config's `analytic` gains, the robot file it believes).
struct ResidualConfig {
  bool enabled{false};
  double scale{0.3};

  bool Validate(std::string* error) const;
};

// The keys of the env: section (the controller's, then the episode's and the reward's) and of
// the residual: section, named once for reading and writing (ConfigVisitor).
void VisitControllerConfig(ConfigVisitor& v, ControllerConfig* config);
void VisitEnvConfig(ConfigVisitor& v, EnvConfig* config);
void VisitResidualConfig(ConfigVisitor& v, ResidualConfig* config);

// Whether the env: key `key` ("steer_deadband_rad", "ideal.slow_down_distance_m") may change on
// a trained policy (serl export --env, serl compare --env): the keys of the stages declared
// tunable after training, the stop tolerance, the pose estimate and the episode's length. Every
// other key changes what the actor was trained to read or what its action means.
bool TunableAfterTraining(std::string_view key);

std::string_view ToString(WheelReference reference);
std::string_view ToString(ObservationLayout layout);
std::string_view ToString(PoseEstimate estimate);
std::string_view ToString(WheelCommandMode mode);
bool Parse(std::string_view name, WheelCommandMode* mode);
bool Parse(std::string_view name, PoseEstimate* estimate);
// False if `name` is not one of the ToString values.
bool Parse(std::string_view name, WheelReference* reference);
bool Parse(std::string_view name, ObservationLayout* layout);

}  // namespace serl
