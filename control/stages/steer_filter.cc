// The steering filter (env.steer_filter_gain): each step every wheel's commanded (sin, cos) pair
// moves a fraction α of the way to the policy's, f ← f + α (a − f), from f = 0 at a reset.
#include <algorithm>

#include "stages.h"

namespace serl {
namespace {

class SteerFilter final : public ActionStage {
 public:
  explicit SteerFilter(double gain) : gain_(gain) {}

  const StageDeclaration& declaration() const override { return kSteerFilterStage; }
  bool shapes_policy_action() const override { return true; }
  std::vector<StageParameter> Parameters() const override { return {{"steer_filter_gain", gain_}}; }
  void Reset() override { filtered_ = Action{}; }

  void Apply(const StageInputs&, ChainSignal* signal) override {
    for (std::size_t i = 0; i < kNumWheels; ++i) {
      for (const std::size_t c : kSteerComponents) {
        const std::size_t j = 3 * i + c;
        const double a = std::clamp(signal->action[j], -1.0, 1.0);
        filtered_[j] += gain_ * (a - filtered_[j]);
        signal->action[j] = filtered_[j];
      }
    }
  }

  std::optional<StageCpp> Cpp() const override {
    return StageCpp{"  double filtered_[12] = {};\n", "    for (double& f : filtered_) f = 0.0;\n",
                    "    for (int i = 0; i < 4; ++i) {  // steer_filter: f <- f + alpha (a - f)\n"
                    "      for (int c = 1; c <= 2; ++c) {\n"
                    "        const int j = 3 * i + c;\n"
                    "        filtered_[j] += " +
                        CppDouble(gain_) +
                        " * (detail::Clamp(action[j], -1.0, 1.0) - filtered_[j]);\n"
                        "        action[j] = filtered_[j];\n"
                        "      }\n"
                        "    }\n"};
  }

 private:
  double gain_;
  Action filtered_{};  // the filter's state: its last (sin, cos) outputs
};

}  // namespace

const StageDeclaration kSteerFilterStage{
    "steer_filter",
    "each wheel's (sin, cos) follows the policy's through a first-order filter of gain α "
    "(1: none)",
    [](ConfigVisitor& v, ControllerConfig* c) {
      v.Field("steer_filter_gain", &c->steer_filter_gain);
    },
    [](const StageSetup& s) -> std::unique_ptr<ActionStage> {
      if (s.config.steer_filter_gain >= 1.0) return nullptr;
      return std::make_unique<SteerFilter>(s.config.steer_filter_gain);
    },
    true};

}  // namespace serl
