// Rigid wheel commands (env.wheel_commands, docs/control.md "Time"): the least-squares body twist
// of the eight commanded contact-velocity components (eq. K3), then that twist's wheel commands
// (K2, from the measured steer). Paced: the twist scaled so that its fastest wheel moves as fast
// as the fastest commanded speed. Whether a wheel waits while it steers is the steer_then_drive
// stage's, after the deadbands.
#include <algorithm>

#include "stages.h"

namespace serl {
namespace {

class RigidTwist final : public ActionStage {
 public:
  explicit RigidTwist(bool paced) : paced_(paced) {}

  const StageDeclaration& declaration() const override { return kRigidTwistStage; }
  std::vector<StageParameter> Parameters() const override {
    return {{"paced", paced_ ? 1.0 : 0.0}};
  }

  void Apply(const StageInputs& in, ChainSignal* signal) override {
    const SwerveKinematics& kinematics = in.kinematics;
    // Each command read as the wheel state it asks for.
    WheelStates commanded;
    for (std::size_t i = 0; i < kNumWheels; ++i)
      commanded[i] = {signal->commands[i].steer_rad, signal->commands[i].spin_rate_radps};
    Twist2 V = kinematics.ToBodyTwist(commanded).twist;
    if (paced_) {
      // The fit's wheels are the asks projected onto one twist: asks that disagree in direction
      // shrink it. Paced, its fastest wheel moves at the fastest ask instead.
      double fastest_ask_mps = 0.0;
      for (std::size_t i = 0; i < kNumWheels; ++i)
        fastest_ask_mps =
            std::max(fastest_ask_mps, kinematics.ContactVelocity(commanded[i], i).norm());
      const double fastest_fit_mps = kinematics.MaxWheelSpeed(V);
      V = Scaled(V, fastest_fit_mps > kNoFit_mps ? fastest_ask_mps / fastest_fit_mps : 0.0);
    }
    V = kinematics.Desaturate(V);
    signal->commands = kinematics.ToWheelCommandsFrom(V, in.measured);
    for (std::size_t i = 0; i < kNumWheels; ++i)
      signal->asked_steer_rad[i] = signal->commands[i].steer_rad;
  }

  std::optional<StageCpp> Cpp() const override {
    std::string apply =
        "    {  // rigid_twist: the commands' least-squares twist (K3), its wheels (K2)\n"
        "      double steer[4], spin[4];\n"
        "      for (int i = 0; i < 4; ++i) {\n"
        "        steer[i] = commands[i].steer_rad;\n"
        "        spin[i] = commands[i].spin_radps;\n"
        "      }\n"
        "      detail::Twist V = detail::BodyTwist(steer, spin);\n";
    if (paced_) {
      apply +=
          "      double fastest_ask = 0.0;\n"
          "      for (int i = 0; i < 4; ++i) {\n"
          "        double ux, uy;\n"
          "        detail::MeasuredContact(i, steer[i], spin[i], &ux, &uy);\n"
          "        fastest_ask = detail::Max(fastest_ask, std::sqrt(ux * ux + uy * uy));\n"
          "      }\n"
          "      const double fastest_fit = detail::MaxWheelSpeed(V);\n"
          "      V = detail::Scaled(V, fastest_fit > " +
          CppDouble(kNoFit_mps) + " ? fastest_ask / fastest_fit : 0.0);\n";
    }
    apply +=
        "      V = detail::Desaturate(V);\n"
        "      detail::TwistCommands(V, m.steer_rad, commands);\n"
        "      for (int i = 0; i < 4; ++i) asked_steer_[i] = commands[i].steer_rad;\n"
        "    }\n";
    return StageCpp{"  double asked_steer_[4] = {};  // rigid_twist's steers, before a band\n", "",
                    apply};
  }

 private:
  static constexpr double kNoFit_mps = 1e-9;  // asks that cancel out fit no direction to pace
  bool paced_;
};

}  // namespace

const StageDeclaration kRigidTwistStage{
    "rigid_twist",
    "independent, rigid (the commands' least-squares twist) or rigid_paced (that twist at the "
    "fastest commanded speed)",
    [](ConfigVisitor& v, ControllerConfig* c) {
      EnumField(v, "wheel_commands", &c->wheel_commands, "independent, rigid, rigid_paced");
    },
    [](const StageSetup& s) -> std::unique_ptr<ActionStage> {
      if (s.config.wheel_commands == WheelCommandMode::kIndependent) return nullptr;
      return std::make_unique<RigidTwist>(s.config.wheel_commands == WheelCommandMode::kRigidPaced);
    },
    false};

}  // namespace serl
