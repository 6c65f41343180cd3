#pragma once

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "serl/agents/analytic_controller.h"
#include "serl/base/config_visitor.h"
#include "serl/control/env_config.h"
#include "serl/kinematics/swerve_kinematics.h"

namespace serl {

// Paper §II-D: per wheel (speed, sin β, cos β), each in [-1, 1]; index 3i + k for wheel i.
inline constexpr int kActionSize = 12;
using Action = std::array<double, kActionSize>;

// What the action stages pass along: the policy's 12 values as the stages so far made them,
// then (from the decoding on) the wheel commands they mean; for rigid wheels, also each wheel's
// steer as the twist asks it, before a deadband holds it (rigid_twist writes it, steer_then_drive
// reads it).
struct ChainSignal {
  Action action{};
  WheelCommands commands{};
  std::array<double, kNumWheels> asked_steer_rad{};
};

// What a stage reads besides the signal: the model, this step's readings and estimate, the goal,
// and the steer each wheel was last commanded.
struct StageInputs {
  const SwerveKinematics& kinematics;
  const Pose2& pose;  // the controller's estimate
  const Pose2& goal;
  const WheelStates& measured;
  const std::array<double, kNumWheels>& held_steer_rad;
};

// What a stage is built from: the env: keys, the robot file the controller believes, and for a
// residual policy its analytic base.
struct StageSetup {
  const ControllerConfig& config;
  const RobotParams& robot;
  const AnalyticController* residual_base;  // null unless residual
  double residual_scale;
};

// One of a stage's parameters as it describes itself (ONNX metadata, the header's comments).
struct StageParameter {
  std::string key;
  double value;
};

// A double as a C++ literal that reads back to the same bits (17 significant digits): the
// constants of the exported header.
std::string CppDouble(double value);

// The C++17 a stage adds to the exported header's serl_policy::Controller (docs/export.md):
// member declarations, their reset, and the statements of its step. The statements see
// `action` (double[12]), `commands` (WheelCommand[4]), `m` (the Measurement), `estimate_`,
// `goal_`, `held_steer_` and the header's kinematic helpers.
struct StageCpp {
  std::string members;
  std::string reset;
  std::string apply;
};

class ActionStage;

// A stage of the chain, declared once: its name, what it does, its env: keys and how it is made
// (null result: off in this config). control/stage_list.cc orders them.
struct StageDeclaration {
  std::string_view name;
  std::string_view summary;
  void (*visit_keys)(ConfigVisitor& v, ControllerConfig* config);  // null: none of env:
  std::unique_ptr<ActionStage> (*make)(const StageSetup& setup);
  // Whether its keys may change on a trained policy (TunableAfterTraining): a smoothing of the
  // actor's steering, which leaves what an action means as it was trained.
  bool tunable_after_training;
};

// One transform of the action on its way to the motors. Apply neither throws nor allocates.
class ActionStage {
 public:
  virtual ~ActionStage() = default;
  virtual const StageDeclaration& declaration() const = 0;
  // True for the stages that shape the policy's own action, before any base is added or it is
  // decoded: the observation's previous action is the signal after the last of them.
  virtual bool shapes_policy_action() const { return false; }
  virtual std::vector<StageParameter> Parameters() const = 0;
  // At the first measurement of an approach.
  virtual void Reset() {}
  virtual void Apply(const StageInputs& in, ChainSignal* signal) = 0;
  // The header's code of this stage; nullopt makes `serl export --format cpp` refuse, naming it.
  virtual std::optional<StageCpp> Cpp() const = 0;
};

// Every stage serl knows, in the order the chain applies them (control/stage_list.cc).
const std::vector<const StageDeclaration*>& StageList();

// The stages `setup` turns on, in order; the decoding is always among them.
std::vector<std::unique_ptr<ActionStage>> MakeStages(const StageSetup& setup);

}  // namespace serl
