// The steering average (env.steer_average_steps, docs/control.md "Smoothness"): each wheel's
// commanded (sin, cos) pair is the binomial-weighted mean of the policy's last N pairs.
#include <algorithm>
#include <cmath>

#include "stages.h"

namespace serl {
namespace {

class SteerAverage final : public ActionStage {
 public:
  explicit SteerAverage(int steps) : steps_(steps) {}

  const StageDeclaration& declaration() const override { return kSteerAverageStage; }
  bool shapes_policy_action() const override { return true; }
  std::vector<StageParameter> Parameters() const override {
    return {{"steer_average_steps", static_cast<double>(steps_)}};
  }
  void Reset() override { history_size_ = 0; }

  void Apply(const StageInputs&, ChainSignal* signal) override {
    Action& action = signal->action;
    Action clamped = action;
    for (double& a : clamped) a = std::clamp(a, -1.0, 1.0);
    // Binomial weights C(n − 1, k) / 2^(n − 1) over the n actions there are, k = 0 the newest.
    const int taps = std::min(steps_, history_size_ + 1);
    std::array<double, kMaxSteerAverageSteps> weight{1.0};
    for (int n = 1; n < taps; ++n)
      for (int k = n; k > 0; --k) weight[k] += weight[k - 1];
    const double scale = std::ldexp(1.0, 1 - taps);
    for (std::size_t i = 0; i < kNumWheels; ++i) {
      for (const std::size_t c : kSteerComponents) {
        const std::size_t j = 3 * i + c;
        double sum = weight[0] * clamped[j];
        for (int k = 1; k < taps; ++k) sum += weight[k] * history_[k - 1][j];
        action[j] = scale * sum;
      }
    }
    std::copy_backward(history_.begin(), history_.end() - 1, history_.end());
    history_[0] = clamped;
    history_size_ = std::min(history_size_ + 1, kMaxSteerAverageSteps - 1);
  }

  std::optional<StageCpp> Cpp() const override {
    const std::string n = std::to_string(steps_);
    return StageCpp{
        "  double average_history_[" + std::to_string(kMaxSteerAverageSteps - 1) +
            "][12] = {};\n  int average_history_size_ = 0;\n",
        "    average_history_size_ = 0;\n",
        "    {  // steer_average: binomial mean of the last " + n +
            " (sin, cos) pairs\n"
            "      double clamped[12];\n"
            "      for (int j = 0; j < 12; ++j) clamped[j] = detail::Clamp(action[j], -1.0, 1.0);\n"
            "      const int taps = average_history_size_ + 1 < " +
            n + " ? average_history_size_ + 1 : " + n +
            ";\n"
            "      double weight[" +
            std::to_string(kMaxSteerAverageSteps) +
            "] = {1.0};\n"
            "      for (int n = 1; n < taps; ++n)\n"
            "        for (int k = n; k > 0; --k) weight[k] += weight[k - 1];\n"
            "      const double scale = std::ldexp(1.0, 1 - taps);\n"
            "      for (int i = 0; i < 4; ++i) {\n"
            "        for (int c = 1; c <= 2; ++c) {\n"
            "          const int j = 3 * i + c;\n"
            "          double sum = weight[0] * clamped[j];\n"
            "          for (int k = 1; k < taps; ++k) sum += weight[k] * average_history_[k - "
            "1][j];\n"
            "          action[j] = scale * sum;\n"
            "        }\n"
            "      }\n"
            "      for (int k = " +
            std::to_string(kMaxSteerAverageSteps - 2) +
            "; k > 0; --k)\n"
            "        for (int j = 0; j < 12; ++j) average_history_[k][j] = average_history_[k - "
            "1][j];\n"
            "      for (int j = 0; j < 12; ++j) average_history_[0][j] = clamped[j];\n"
            "      if (average_history_size_ < " +
            std::to_string(kMaxSteerAverageSteps - 1) +
            ") ++average_history_size_;\n"
            "    }\n"};
  }

 private:
  int steps_;
  // The policy's last actions, the newest first, and how many of them this approach has had.
  std::array<Action, kMaxSteerAverageSteps - 1> history_{};
  int history_size_{0};
};

}  // namespace

const StageDeclaration kSteerAverageStage{
    "steer_average",
    "each wheel's (sin, cos) is the binomial mean of the policy's last N (1: none)",
    [](ConfigVisitor& v, ControllerConfig* c) {
      v.Field("steer_average_steps", &c->steer_average_steps);
    },
    [](const StageSetup& s) -> std::unique_ptr<ActionStage> {
      if (s.config.steer_average_steps <= 1) return nullptr;
      return std::make_unique<SteerAverage>(s.config.steer_average_steps);
    },
    true};

}  // namespace serl
