// The decoding (paper §II-D, with our speed gain): the 12 values become steering angles and spin
// rates (DecodeAction).
#include "serl/control/action_codec.h"
#include "stages.h"

namespace serl {
namespace {

class Decode final : public ActionStage {
 public:
  explicit Decode(double speed_gain) : speed_gain_(speed_gain) {}

  const StageDeclaration& declaration() const override { return kDecodeStage; }
  std::vector<StageParameter> Parameters() const override {
    return {{"action_speed_gain", speed_gain_}};
  }

  void Apply(const StageInputs& in, ChainSignal* signal) override {
    signal->commands =
        DecodeAction(signal->action, in.kinematics.robot(), speed_gain_, in.measured);
  }

  std::optional<StageCpp> Cpp() const override {
    return StageCpp{"", "",
                    "    detail::Decode(action, " + CppDouble(speed_gain_) +
                        ", m.steer_rad, commands);  // decode: speed gain g\n"};
  }

 private:
  double speed_gain_;
};

}  // namespace

const StageDeclaration kDecodeStage{
    "decode", "speed = clip(g a, -1, 1) v_max / r_i, steer = atan2(sin, cos) less the offset",
    [](ConfigVisitor& v, ControllerConfig* c) {
      v.Field("action_speed_gain", &c->action_speed_gain);
    },
    [](const StageSetup& s) -> std::unique_ptr<ActionStage> {
      return std::make_unique<Decode>(s.config.action_speed_gain);
    },
    false};

}  // namespace serl
