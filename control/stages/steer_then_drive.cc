// How rigid wheels drive while they steer (docs/control.md "Time"): eq. (A1) drives each wheel
// at the part of its asked velocity along where it points now, its speed times the cosine
// between the twist's steer and the measured one (whether or not a deadband then held the steer);
// with env.drive_while_steering, eq. (A2), every wheel drives at once, its speeds scaled down
// only where the wheels, pointing where they point now, would drag a contact point faster than
// the limit (LimitDrag). Off with independent wheels. It comes after the deadbands, not inside
// the rigid twist, so that a band reads the speed a wheel is asked for, not the speed it is
// allowed while it steers: with the cosine first, a wheel a quarter turn from its new steer got
// no speed, so the cross-speed band held its steer, so it stayed a quarter turn off, and a
// robot with a dead motor could stand still until its episode ran out.
#include "serl/kinematics/steer_then_drive.h"

#include "stages.h"

namespace serl {
namespace {

class RigidWheelDrive final : public ActionStage {
 public:
  explicit RigidWheelDrive(bool drive_while_steering)
      : drive_while_steering_(drive_while_steering) {}

  const StageDeclaration& declaration() const override { return kSteerThenDriveStage; }
  std::vector<StageParameter> Parameters() const override {
    return {{"drive_while_steering", drive_while_steering_ ? 1.0 : 0.0}};
  }

  void Apply(const StageInputs& in, ChainSignal* signal) override {
    if (drive_while_steering_) {
      signal->commands = LimitDrag(in.kinematics, signal->commands, in.measured);
      return;
    }
    for (std::size_t i = 0; i < kNumWheels; ++i)
      signal->commands[i].spin_rate_radps *=
          MisalignmentScale(signal->asked_steer_rad[i], in.measured[i].steer_rad);
  }

  std::optional<StageCpp> Cpp() const override {
    return StageCpp{
        "", "",
        drive_while_steering_
            ? "    detail::LimitDrag(m.steer_rad, commands);  // steer_then_drive: A2\n"
            : "    for (int i = 0; i < 4; ++i)  // steer_then_drive: A1, the twist's "
              "steer's cosine\n"
              "      commands[i].spin_radps *= detail::MisalignmentScale(asked_steer_[i], "
              "m.steer_rad[i]);\n"};
  }

 private:
  bool drive_while_steering_;
};

}  // namespace

const StageDeclaration kSteerThenDriveStage{
    "steer_then_drive",
    "rigid wheels' speeds times the cosine of their remaining steering error (A1), or unscaled "
    "while they steer unless they would drag a contact point past the limit (A2)",
    [](ConfigVisitor& v, ControllerConfig* c) {
      v.Field("drive_while_steering", &c->drive_while_steering);
    },
    [](const StageSetup& s) -> std::unique_ptr<ActionStage> {
      if (s.config.wheel_commands == WheelCommandMode::kIndependent) return nullptr;
      return std::make_unique<RigidWheelDrive>(s.config.drive_while_steering);
    },
    false};

}  // namespace serl
