// Robot files: parsed and validated, and an accepted one must simulate on ODE without an
// abort (ODE faults become an unhealthy simulator).
#include "fuzz_support.h"
#include "serl/dynamics/ode_simulator.h"
#include "serl/io/robot_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace serl;
  return fuzz::Expect([&] {
    const RobotParams robot = ParseRobotFile(std::string(fuzz::Bytes(data, size)), "robot.yaml");
    OdeSimulator sim(robot, PlantOptions{});
    sim.Reset(Pose2{}, 1);
    WheelCommands drive;
    for (WheelCommand& c : drive)
      c = {0.3, robot.limits.wheel_speed_mps / robot.wheels[0].radius_m};
    sim.Command(drive);
    for (int k = 0; k < 5 && sim.Healthy(); ++k) sim.Advance(0.05);
  });
}
