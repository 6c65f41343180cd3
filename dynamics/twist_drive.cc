#include "serl/dynamics/twist_drive.h"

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
  // While any wheel is far from its direction the four wheels do not share one instantaneous
  // centre of rotation, and a real robot (ODE) stays locked by friction where the kinematic
  // model would let the wheels slip. So the robot first stops with its wheels as they are
  // (steering a rolling wheel scrubs it sideways), then steers, then drives; once aligned,
  // cosine compensation keeps small misalignments from pushing sideways.
  double worst_error = 0.0;
  bool rolling = false;
  for (std::size_t i = 0; i < kNumWheels; ++i) {
    worst_error =
        std::max(worst_error, std::abs(WrapAngle(commands[i].steer_rad - measured[i].steer_rad)));
    rolling = rolling || std::abs(measured[i].spin_rate_radps) > kStoppedSpin_radps;
  }
  for (std::size_t i = 0; i < kNumWheels; ++i) {
    if (worst_error <= kAlignedSteer_rad) {
      commands[i].spin_rate_radps *=
          std::cos(WrapAngle(commands[i].steer_rad - measured[i].steer_rad));
    } else {
      commands[i].spin_rate_radps = 0.0;
      if (rolling) commands[i].steer_rad = measured[i].steer_rad;
    }
  }
  return commands;
}

WheelCommands SteerThenDrive(const SwerveKinematics& kinematics, const Twist2& V,
                             const WheelStates& measured) {
  std::array<double, kNumWheels> steer;
  for (std::size_t i = 0; i < kNumWheels; ++i) steer[i] = measured[i].steer_rad;
  return AlignBeforeDriving(kinematics.ToWheelCommands(V, steer), measured);
}

std::vector<DriveSample> DriveTwist(Simulator& simulator, const SwerveKinematics& kinematics,
                                    const Twist2& V, double seconds, double control_dt_s) {
  simulator.Reset(Pose2{}, 0);
  const int steps = static_cast<int>(std::lround(seconds / control_dt_s));
  std::vector<DriveSample> samples;
  samples.reserve(steps + 1);
  samples.push_back({0.0, simulator.State(), {}});
  for (int k = 1; k <= steps; ++k) {
    const WheelCommands commands = SteerThenDrive(kinematics, V, simulator.State().wheels);
    simulator.Command(commands);
    simulator.Advance(control_dt_s);
    samples.push_back({k * control_dt_s, simulator.State(), commands});
    if (!simulator.Healthy()) break;
  }
  return samples;
}

}  // namespace serl
