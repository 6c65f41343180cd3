// A policy file into the robot's controller and its exported header: an accepted file gives a
// configured controller whose commands are finite, or a refusal naming the file; the header
// generator refuses or writes, never throws anything else.
#include <cmath>

#include "fuzz_support.h"
#include "serl/io/controller_file.h"
#include "serl/io/policy_export.h"
#include "serl/io/train_config.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace serl;
  return fuzz::Expect([&] {
    const Policy policy = ParsePolicyFile(fuzz::Bytes(data, size), "fuzz.policy");
    const RobotParams robot;
    Controller controller = PolicyController(policy, "fuzz.policy", robot);
    controller.Activate();
    controller.Reset({1.0, -0.5, 0.7});
    WheelCommands commands;
    for (int k = 0; k < 20; ++k) {
      Measurement m{0.05 * k, {0.01 * k, 0.0, 0.0}, {}};
      m.wheels[k % 4] = {0.1 * k, 3.0};
      controller.Update(m, &commands);
      for (const WheelCommand& c : commands)
        if (!std::isfinite(c.steer_rad) || !std::isfinite(c.spin_rate_radps)) std::abort();
    }
    const TrainConfig config = PolicyTrainConfig(policy, "fuzz.policy");
    CppHeaderText(DescribePolicy(policy, "fuzz.policy", config, robot, ""));
  });
}
