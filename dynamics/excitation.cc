#include "serl/dynamics/excitation.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <string>

#include "serl/base/enum_names.h"
#include "serl/base/uniform_random.h"
#include "serl/kinematics/angle.h"
#include "serl/kinematics/ideal_reference.h"
#include "serl/kinematics/steer_then_drive.h"

namespace serl {
namespace {

constexpr EnumNames<Excitation, 4> kExcitationNames{{{Excitation::kRandom, "random"},
                                                     {Excitation::kSweep, "sweep"},
                                                     {Excitation::kIcr, "icr"},
                                                     {Excitation::kTrail, "trail"}}};

// Wheel speeds change by at most this, so that the wheels do not slip (a 10 N·m motor spins a
// wheel up faster than friction can follow) and the log obeys the no-slip model it calibrates.
constexpr double kMaxAcceleration_mps2 = 1.0;

// The sweep's cycle, as fractions of (v_max, v_max, ω_max), each held kSweepHold_s.
constexpr double kSweepHold_s = 3.0;
constexpr double kSweepCycle[][3] = {
    {0.8, 0.0, 0.0},   {0.0, 0.8, 0.0},    {-0.8, 0.0, 0.0},    {0.0, -0.8, 0.0},
    {0.55, 0.55, 0.0}, {-0.55, 0.55, 0.0}, {-0.55, -0.55, 0.0}, {0.55, -0.55, 0.0},
    {0.0, 0.0, 0.8},   {0.0, 0.0, -0.8},   {0.6, 0.0, 0.5},     {0.6, 0.0, -0.5},
    {0.0, 0.6, 0.5},   {0.0, -0.6, -0.5},  {0.4, 0.4, 0.6},     {-0.4, 0.4, -0.6},
};

// The icr cycle: a twist whose centre of rotation is c (body frame) turns at ω about it, so
// v = ω × (0 − c) = (ω c_y, −ω c_x); desaturated (K4) so every wheel stays within v_max. The
// centres: the robot's centre, each wheel, and points 0.5 and 1.5 m out on both axes; then
// crabs at 8 angles (no rotation); each both ways.
std::vector<Twist2> IcrCycle(const SwerveKinematics& kinematics) {
  const RobotParams& robot = kinematics.robot();
  const double v_max = robot.limits.wheel_speed_mps;
  const double w_max = MaxYawRate(robot);
  std::vector<Eigen::Vector2d> centres{{0.0, 0.0}};
  for (const WheelGeometry& g : robot.wheels) centres.push_back(g.position_m);
  for (double d : {0.5, 1.5})
    for (const Eigen::Vector2d& axis : {Eigen::Vector2d(1, 0), Eigen::Vector2d(0, 1)})
      for (double sign : {1.0, -1.0}) centres.push_back(sign * d * axis);
  std::vector<Twist2> cycle;
  for (const Eigen::Vector2d& c : centres) {
    for (double sign : {1.0, -1.0}) {
      const double omega = sign * 0.8 * w_max;
      cycle.push_back(kinematics.Desaturate({omega * c.y(), -omega * c.x(), omega}));
    }
  }
  for (int k = 0; k < 8; ++k) {
    const double angle = k * kPi / 4.0 + kPi / 8.0;
    cycle.push_back(
        kinematics.Desaturate({0.8 * v_max * std::cos(angle), 0.8 * v_max * std::sin(angle), 0.0}));
  }
  return cycle;
}

// The trail cycle. A coasting wheel dragged at γ to the motion of its contact point slides
// sideways, but its encoder still measures that motion along the wheel's true direction:
// r φ̇ = v cos γ, so the (K9) error along it moves by v sin γ per radian of offset and by
// v cos γ / r per metre of radius. 30° gives both at least half of v, at a scrub of v/2; both
// signs of γ separate the two. The twists, as fractions of (v_max, v_max, ω_max): crabs along
// x and y and a rotation, each with the trailing wheel at +γ and −γ; after each wheel's six, an
// arc with every wheel driving. Every other cycle drives each twist the other way.
constexpr double kTrailAngle_rad = kPi / 6.0;
constexpr double kTrailTwists[][3] = {{0.5, 0.0, 0.0}, {0.0, 0.5, 0.0}, {0.0, 0.0, 0.5}};
constexpr double kTrailArc[3] = {0.4, 0.0, 0.4};

struct TrailStep {
  Twist2 twist;
  int trailing_wheel;  // −1: every wheel drives
  double angle_rad;    // γ of the trailing wheel
};

std::vector<TrailStep> TrailCycle(const SwerveKinematics& kinematics) {
  const RobotParams& robot = kinematics.robot();
  const double v_max = robot.limits.wheel_speed_mps;
  const double w_max = MaxYawRate(robot);
  auto twist = [&](const double* f, double sign) {
    return kinematics.Desaturate({sign * f[0] * v_max, sign * f[1] * v_max, sign * f[2] * w_max});
  };
  std::vector<TrailStep> cycle;
  for (double sign : {1.0, -1.0}) {
    for (int wheel = 0; wheel < static_cast<int>(kNumWheels); ++wheel) {
      for (const double* f : kTrailTwists) {
        for (double gamma : {kTrailAngle_rad, -kTrailAngle_rad})
          cycle.push_back({twist(f, sign), wheel, gamma});
      }
      cycle.push_back({twist(kTrailArc, sign), -1, 0.0});
    }
  }
  return cycle;
}

}  // namespace

std::string_view ToString(Excitation excitation) { return NameOf(kExcitationNames, excitation); }
bool Parse(std::string_view name, Excitation* excitation) {
  return ValueOf(kExcitationNames, name, excitation);
}

ExcitationSchedule::ExcitationSchedule(Excitation excitation, const SwerveKinematics& kinematics,
                                       double seconds, std::uint64_t seed)
    : robot_(kinematics.robot()) {
  const double v_max = robot_.limits.wheel_speed_mps;
  const double w_max = MaxYawRate(robot_);
  std::mt19937_64 rng(seed);
  auto uniform = [&rng](double lo, double hi) { return UniformIn(rng, lo, hi); };
  const std::vector<Twist2> icr = IcrCycle(kinematics);
  const std::vector<TrailStep> trail = TrailCycle(kinematics);
  double t = 0.0;
  for (std::size_t k = 0; t < seconds; ++k) {
    Segment segment;
    if (excitation == Excitation::kIcr) {
      const Twist2& twist = icr[k % icr.size()];
      for (std::size_t i = 0; i < kNumWheels; ++i)
        segment.contact_velocity[i] = kinematics.ContactVelocity(twist, i);
      t += kSweepHold_s;
    } else if (excitation == Excitation::kTrail) {
      const TrailStep& step = trail[k % trail.size()];
      for (std::size_t i = 0; i < kNumWheels; ++i)
        segment.contact_velocity[i] = kinematics.ContactVelocity(step.twist, i);
      if (step.trailing_wheel >= 0) {
        // Steered γ off its contact point's motion, commanded the speed it will roll at.
        const std::size_t i = static_cast<std::size_t>(step.trailing_wheel);
        segment.contact_velocity[i] =
            std::cos(step.angle_rad) *
            (Eigen::Rotation2Dd(step.angle_rad) * segment.contact_velocity[i]);
        segment.coasting[i] = true;
      }
      t += kSweepHold_s;
    } else if (excitation == Excitation::kSweep) {
      const double* f = kSweepCycle[k % std::size(kSweepCycle)];
      const Twist2 twist = kinematics.Desaturate({f[0] * v_max, f[1] * v_max, f[2] * w_max});
      for (std::size_t i = 0; i < kNumWheels; ++i)
        segment.contact_velocity[i] = kinematics.ContactVelocity(twist, i);
      t += kSweepHold_s;
    } else {
      const Twist2 twist = kinematics.Desaturate(
          {uniform(-v_max, v_max), uniform(-v_max, v_max), uniform(-w_max, w_max)});
      for (std::size_t i = 0; i < kNumWheels; ++i) {
        const double angle = uniform(-kPi, kPi);
        Eigen::Vector2d u =
            kinematics.ContactVelocity(twist, i) +
            uniform(0.0, 0.4 * v_max) * Eigen::Vector2d(std::cos(angle), std::sin(angle));
        if (u.norm() > v_max) u *= v_max / u.norm();
        segment.contact_velocity[i] = u;
      }
      t += uniform(2.0, 4.0);
    }
    segment.end_s = t;
    segments_.push_back(segment);
  }
}

WheelCommands ExcitationSchedule::Commands(double t_s, double dt_s,
                                           const WheelStates& measured) const {
  auto it = std::upper_bound(segments_.begin(), segments_.end(), t_s,
                             [](double t, const Segment& s) { return t < s.end_s; });
  if (it == segments_.end()) --it;
  WheelCommands commands;
  for (std::size_t i = 0; i < kNumWheels; ++i) {
    commands[i] = ToWheelCommand(it->contact_velocity[i], robot_.wheels[i], measured[i].steer_rad,
                                 /*allow_flip=*/true);
    commands[i].coasting = it->coasting[i];
  }
  commands = AlignBeforeDriving(commands, measured);
  // Every driven wheel moves the same fraction of the way from its measured spin rate to its
  // command, that fraction chosen so that no wheel's speed changes by more than a_max·dt:
  // consistent wheels stay consistent while they speed up or slow down.
  double fraction = 1.0;
  for (std::size_t i = 0; i < kNumWheels; ++i) {
    if (commands[i].coasting) continue;
    const double change_mps = std::abs(commands[i].spin_rate_radps - measured[i].spin_rate_radps) *
                              robot_.wheels[i].radius_m;
    if (change_mps > 0.0) fraction = std::min(fraction, kMaxAcceleration_mps2 * dt_s / change_mps);
  }
  for (std::size_t i = 0; i < kNumWheels; ++i) {
    const double spin = measured[i].spin_rate_radps;
    commands[i].spin_rate_radps = spin + fraction * (commands[i].spin_rate_radps - spin);
  }
  return commands;
}

MotionLog RecordMotionLog(Simulator& simulator, const ExcitationSchedule& schedule, double seconds,
                          double control_dt_s, double physics_dt_s, std::uint64_t seed) {
  simulator.Reset(Pose2{}, seed);
  const int steps = static_cast<int>(std::lround(seconds / control_dt_s));
  const int substeps = PhysicsStepsIn(control_dt_s, physics_dt_s);
  const double substep_s = control_dt_s / substeps;
  MotionLog log;
  log.samples.reserve(steps + 1);
  WheelStates period_mean = simulator.State().wheels;
  for (int k = 0;; ++k) {
    const double t = k * control_dt_s;
    const WheelCommands commands = schedule.Commands(t, control_dt_s, period_mean);
    log.samples.push_back({t, simulator.State().pose, commands, period_mean});
    if (k == steps) return log;
    simulator.Command(commands);
    std::array<double, kNumWheels> sum_cos{}, sum_sin{}, sum_spin{};
    for (int j = 0; j < substeps; ++j) {
      simulator.Advance(substep_s);
      if (!simulator.Healthy()) {
        throw std::runtime_error(
            "the simulator became unhealthy at t = " + std::to_string(t + (j + 1) * substep_s) +
            " s: " + simulator.UnhealthyReason());
      }
      for (std::size_t i = 0; i < kNumWheels; ++i) {
        const WheelState& w = simulator.State().wheels[i];
        sum_cos[i] += std::cos(w.steer_rad);
        sum_sin[i] += std::sin(w.steer_rad);
        sum_spin[i] += w.spin_rate_radps;
      }
    }
    for (std::size_t i = 0; i < kNumWheels; ++i)
      period_mean[i] = {std::atan2(sum_sin[i], sum_cos[i]), sum_spin[i] / substeps};
  }
}

}  // namespace serl
