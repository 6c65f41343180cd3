#include "serl/kinematics/steer_then_drive.h"

#include <algorithm>
#include <cmath>

#include "serl/kinematics/angle.h"

namespace serl {
namespace {

// Steering error below which the wheels count as aligned and may drive.
constexpr double kAlignedSteer_rad = 0.1;
// Spin rate below which a wheel counts as stopped (2 cm/s at r = 0.1 m).
constexpr double kStoppedSpin_radps = 0.2;

}  // namespace

WheelCommands AlignBeforeDriving(WheelCommands commands, const WheelStates& measured) {
  double worst_error = 0.0;
  bool rolling = false;
  for (std::size_t i = 0; i < kNumWheels; ++i) {
    worst_error =
        std::max(worst_error, std::abs(WrapAngle(commands[i].steer_rad - measured[i].steer_rad)));
    rolling = rolling || std::abs(measured[i].spin_rate_radps) > kStoppedSpin_radps;
  }
  if (worst_error <= kAlignedSteer_rad) return CompensateMisalignment(commands, measured);
  for (std::size_t i = 0; i < kNumWheels; ++i) {
    commands[i].spin_rate_radps = 0.0;
    if (rolling) commands[i].steer_rad = measured[i].steer_rad;
  }
  return commands;
}

WheelCommands LimitDrag(const SwerveKinematics& kinematics, WheelCommands commands,
                        const WheelStates& measured) {
  WheelStates asked;
  for (std::size_t i = 0; i < kNumWheels; ++i)
    asked[i] = {measured[i].steer_rad, commands[i].spin_rate_radps};
  const double fastest_mps = kinematics.MaxWheelSpeed(kinematics.ToBodyTwist(asked).twist);
  const double limit_mps = kinematics.robot().limits.wheel_speed_mps;
  if (fastest_mps <= limit_mps) return commands;
  const double scale = limit_mps / fastest_mps;
  for (WheelCommand& c : commands) c.spin_rate_radps *= scale;
  return commands;
}

double MisalignmentScale(double asked_rad, double measured_rad) {
  return std::max(0.0, std::cos(WrapAngle(asked_rad - measured_rad)));
}

WheelCommands CompensateMisalignment(WheelCommands commands, const WheelStates& measured) {
  for (std::size_t i = 0; i < kNumWheels; ++i)
    commands[i].spin_rate_radps *= MisalignmentScale(commands[i].steer_rad, measured[i].steer_rad);
  return commands;
}

WheelCommands SteerThenDrive(const SwerveKinematics& kinematics, const Twist2& V,
                             const WheelStates& measured) {
  return AlignBeforeDriving(kinematics.ToWheelCommandsFrom(V, measured), measured);
}

}  // namespace serl
