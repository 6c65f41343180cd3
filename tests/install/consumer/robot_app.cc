// Uses the installed serl as code on a robot would: loads a policy file and a robot file into
// serl::Controller and runs its lifecycle (configure on load, activate, update, deactivate) on a
// few measurements of a robot at rest. Prints one line; exits 0 when the controller drives, then
// stops safely on a repeated measurement and after deactivate.
// Usage: robot_app POLICY_FILE ROBOT_FILE
#include <cstdio>

#include "serl/control/controller.h"
#include "serl/io/controller_file.h"

int main(int argc, char** argv) {
  if (argc != 3) return 2;
  serl::Controller controller = serl::LoadPolicyController(argv[1], argv[2]);
  controller.Activate();
  controller.Reset(serl::Pose2{1.0, 0.5, 0.3});
  serl::WheelCommands commands;
  bool driving = true;
  for (int k = 0; k < 5; ++k)
    driving = driving && controller.Update({0.05 * k, serl::Pose2{}, {}}, &commands);
  const bool repeated_stops = !controller.Update({0.2, serl::Pose2{}, {}}, &commands) &&
                              controller.stop_reason() == serl::StopReason::kNotNewer;
  controller.Deactivate();
  const bool inactive_stops = !controller.Update({0.25, serl::Pose2{}, {}}, &commands) &&
                              commands[0].spin_rate_radps == 0.0;
  std::printf("driving=%d repeated=%d inactive=%d spin=%.3f\n", driving, repeated_stops,
              inactive_stops, commands[0].spin_rate_radps);
  return driving && repeated_stops && inactive_stops ? 0 : 1;
}
