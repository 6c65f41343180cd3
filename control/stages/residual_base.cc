// Residual control (docs/control.md "Residual RL"): the policy's action, times the scale, added
// to the action that makes the analytic controller's commands, a = clip(a_base + scale · a).
#include <algorithm>

#include "serl/control/action_codec.h"
#include "stages.h"

namespace serl {
namespace {

class ResidualBase final : public ActionStage {
 public:
  ResidualBase(const AnalyticController& base, double scale, double speed_gain)
      : base_(base), scale_(scale), speed_gain_(speed_gain) {}

  const StageDeclaration& declaration() const override { return kResidualBaseStage; }
  std::vector<StageParameter> Parameters() const override {
    return {{"scale", scale_},
            {"position_gain_per_s", base_.gains().position_gain_per_s},
            {"heading_gain_per_s", base_.gains().heading_gain_per_s},
            {"screw_law", base_.gains().law == AnalyticLaw::kScrew ? 1.0 : 0.0}};
  }

  void Apply(const StageInputs& in, ChainSignal* signal) override {
    const Action base = EncodeAction(base_.Command(in.pose, in.goal, in.measured),
                                     in.kinematics.robot(), speed_gain_);
    for (int j = 0; j < kActionSize; ++j)
      signal->action[j] = std::clamp(base[j] + scale_ * signal->action[j], -1.0, 1.0);
  }

  std::optional<StageCpp> Cpp() const override {
    return StageCpp{
        "", "",
        "    {  // residual_base: a = clip(a_base + scale a), a_base the analytic law's action\n"
        "      WheelCommand base[4];\n"
        "      detail::AnalyticCommands(estimate_, goal_, m.steer_rad, " +
            CppDouble(base_.gains().position_gain_per_s) + ", " +
            CppDouble(base_.gains().heading_gain_per_s) + ", " +
            (base_.gains().law == AnalyticLaw::kScrew ? "true" : "false") +
            ", base);\n"
            "      double base_action[12];\n"
            "      detail::Encode(base, " +
            CppDouble(speed_gain_) +
            ", base_action);\n"
            "      for (int j = 0; j < 12; ++j)\n"
            "        action[j] = detail::Clamp(base_action[j] + " +
            CppDouble(scale_) +
            " * action[j], -1.0, 1.0);\n"
            "    }\n"};
  }

 private:
  AnalyticController base_;
  double scale_;
  double speed_gain_;
};

}  // namespace

const StageDeclaration kResidualBaseStage{
    "residual_base",
    "adds the analytic controller's action to the policy's, times residual.scale (residual "
    "policies)",
    nullptr,  // its keys are the policy's: residual: and analytic:
    [](const StageSetup& s) -> std::unique_ptr<ActionStage> {
      if (s.residual_base == nullptr) return nullptr;
      return std::make_unique<ResidualBase>(*s.residual_base, s.residual_scale,
                                            s.config.action_speed_gain);
    },
    false};

}  // namespace serl
