#include "serl/dynamics/twist_drive.h"

#include <cmath>

namespace serl {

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
