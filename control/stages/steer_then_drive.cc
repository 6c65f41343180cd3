// A wheel drives as far as it points where it is going (eq. A1's cosine, docs/control.md
// "Time"): each rigid wheel's speed times the cosine of the steer it has still to turn, after
// the deadbands decided that steer. Off with independent wheels and with
// env.drive_while_steering (eq. A2). The cosine comes after the deadbands, not inside the rigid
// twist, so that a band reads the speed a wheel is asked for, not the speed it is allowed while
// it steers: with the cosine first, a wheel a quarter turn from its new steer got no speed, so
// the cross-speed band held its steer, so it stayed a quarter turn off, and a robot with a dead
// motor could stand still until its episode ran out.
#include "serl/kinematics/steer_then_drive.h"

#include "stages.h"

namespace serl {
namespace {

class CosineDrive final : public ActionStage {
 public:
  const StageDeclaration& declaration() const override { return kSteerThenDriveStage; }
  std::vector<StageParameter> Parameters() const override { return {}; }

  void Apply(const StageInputs& in, ChainSignal* signal) override {
    signal->commands = CompensateMisalignment(signal->commands, in.measured);
  }

  std::optional<StageCpp> Cpp() const override {
    return StageCpp{
        "", "",
        "    detail::CompensateMisalignment(m.steer_rad, commands);  // steer_then_drive: "
        "speed times cos(steer error)\n"};
  }
};

}  // namespace

const StageDeclaration kSteerThenDriveStage{
    "steer_then_drive",
    "each rigid wheel's speed times the cosine of its remaining steering error (A1), unless the "
    "wheels drive while they steer (A2)",
    [](ConfigVisitor& v, ControllerConfig* c) {
      v.Field("drive_while_steering", &c->drive_while_steering);
    },
    [](const StageSetup& s) -> std::unique_ptr<ActionStage> {
      if (s.config.wheel_commands == WheelCommandMode::kIndependent ||
          s.config.drive_while_steering)
        return nullptr;
      return std::make_unique<CosineDrive>();
    },
    false};

}  // namespace serl
