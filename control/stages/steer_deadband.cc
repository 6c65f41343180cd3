// The steering deadbands (env.steer_deadband_rad, env.steer_deadband_cross_speed): a wheel keeps
// its last commanded steer while the new command is within the angle band of it, or leaves a
// cross-track velocity |v| sin |Δβ| within c · v_max; the wider of the two bands holds.
#include <algorithm>
#include <cmath>

#include "serl/kinematics/angle.h"
#include "stages.h"

namespace serl {
namespace {

class SteerDeadband final : public ActionStage {
 public:
  SteerDeadband(double band_rad, double cross_speed_mps)
      : band_rad_(band_rad), cross_speed_mps_(cross_speed_mps) {}

  const StageDeclaration& declaration() const override { return kSteerDeadbandStage; }
  std::vector<StageParameter> Parameters() const override {
    return {{"steer_deadband_rad", band_rad_}, {"cross_speed_mps", cross_speed_mps_}};
  }

  void Apply(const StageInputs& in, ChainSignal* signal) override {
    const RobotParams& robot = in.kinematics.robot();
    for (std::size_t i = 0; i < kNumWheels; ++i) {
      double& steer = signal->commands[i].steer_rad;
      const double move_rad = std::abs(WrapAngle(steer - in.held_steer_rad[i]));
      // The velocity the wheel misses by pointing along the held steer: its commanded contact
      // velocity's component across that direction.
      const auto cross_mps = [&] {
        const double speed_mps =
            std::abs(signal->commands[i].spin_rate_radps) * robot.wheels[i].radius_m;
        return speed_mps * std::sin(std::min(move_rad, kPi / 2));
      };
      if (move_rad <= band_rad_ || (cross_speed_mps_ > 0.0 && cross_mps() <= cross_speed_mps_))
        steer = in.held_steer_rad[i];
    }
  }

  std::optional<StageCpp> Cpp() const override {
    const std::string band = CppDouble(band_rad_), cross = CppDouble(cross_speed_mps_);
    return StageCpp{
        "", "",
        "    for (int i = 0; i < 4; ++i) {  // steer_deadband: hold the steer within the bands\n"
        "      const double move = std::fabs(detail::Wrap(commands[i].steer_rad - "
        "held_steer_[i]));\n"
        "      const double cross = std::fabs(commands[i].spin_radps) * detail::kRadius[i] *\n"
        "                           std::sin(move < detail::kPi / 2 ? move : detail::kPi / 2);\n"
        "      if (move <= " +
            band + " || (" + cross + " > 0.0 && cross <= " + cross +
            "))\n"
            "        commands[i].steer_rad = held_steer_[i];\n"
            "    }\n"};
  }

 private:
  double band_rad_;
  double cross_speed_mps_;
};

}  // namespace

const StageDeclaration kSteerDeadbandStage{
    "steer_deadband",
    "a wheel keeps its steer while the command moves less than the angle band, or leaves less "
    "than the cross-speed band of v_max across it (0: none)",
    [](ConfigVisitor& v, ControllerConfig* c) {
      v.Field("steer_deadband_rad", &c->steer_deadband_rad);
      v.Field("steer_deadband_cross_speed", &c->steer_deadband_cross_speed);
    },
    [](const StageSetup& s) -> std::unique_ptr<ActionStage> {
      const double cross_mps = s.config.steer_deadband_cross_speed * s.robot.limits.wheel_speed_mps;
      if (s.config.steer_deadband_rad <= 0.0 && cross_mps <= 0.0) return nullptr;
      return std::make_unique<SteerDeadband>(s.config.steer_deadband_rad, cross_mps);
    },
    true};

}  // namespace serl
