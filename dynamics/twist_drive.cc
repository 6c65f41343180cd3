#include "serl/dynamics/twist_drive.h"

#include <algorithm>
#include <cmath>

#include "serl/kinematics/angle.h"

namespace serl {
namespace {

// Steering error below which the wheels count as aligned and may drive.
constexpr double kAlignedSteer_rad = 0.1;

}  // namespace

std::vector<DriveSample> DriveTwist(Simulator& simulator, const SwerveKinematics& kinematics,
                                    const Twist2& V, double seconds, double control_dt_s) {
  simulator.Reset(Pose2{}, 0);
  const int steps = static_cast<int>(std::lround(seconds / control_dt_s));
  std::vector<DriveSample> samples;
  samples.reserve(steps + 1);
  samples.push_back({0.0, simulator.State(), {}});
  for (int k = 1; k <= steps; ++k) {
    std::array<double, kNumWheels> steer;
    for (std::size_t i = 0; i < kNumWheels; ++i) steer[i] = simulator.State().wheels[i].steer_rad;
    WheelCommands commands = kinematics.ToWheelCommands(V, steer);
    // Steer first, then drive: while any wheel is far from its direction the four wheels do
    // not share one instantaneous centre of rotation, and a real robot (ODE) stays locked by
    // friction where the kinematic model would let the wheels slip. Once aligned, cosine
    // compensation keeps small misalignments from pushing sideways.
    double worst_error = 0.0;
    for (std::size_t i = 0; i < kNumWheels; ++i)
      worst_error = std::max(worst_error, std::abs(WrapAngle(commands[i].steer_rad - steer[i])));
    for (std::size_t i = 0; i < kNumWheels; ++i) {
      commands[i].spin_rate_radps *= worst_error > kAlignedSteer_rad
                                         ? 0.0
                                         : std::cos(WrapAngle(commands[i].steer_rad - steer[i]));
    }
    simulator.Command(commands);
    simulator.Advance(control_dt_s);
    samples.push_back({k * control_dt_s, simulator.State(), commands});
    if (!simulator.Healthy()) break;
  }
  return samples;
}

}  // namespace serl
