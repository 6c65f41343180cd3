#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "serl/agents/checkpoint.h"
#include "serl/io/train_config.h"
#include "serl/kinematics/robot_params.h"

namespace serl {

// A policy file as it leaves serl: the actor, the layouts of what it reads and writes, the
// controller's chain around it, the robot that decodes its action, and where it came from.
struct PolicyExport {
  Mlp<float> actor;
  ControllerConfig controller;            // the env: keys the chain runs with
  std::optional<AnalyticGains> residual;  // a residual policy's analytic base
  double residual_scale{0.3};
  std::vector<std::string> observation_names;  // ObservationNames of its training config
  std::vector<std::string> action_names;       // ActionNames
  RobotParams robot;
  std::string robot_text;  // the robot file, as exported beside the weights
  std::string provenance;  // the policy file's
  std::string source;      // the policy file's path
};

// Checks, against the policy's training config (PolicyTrainConfig), that the actor reads
// that config's observation and writes the environment's 12 action values; ConfigError naming
// `policy_path` otherwise.
PolicyExport DescribePolicy(const Policy& policy, const std::string& policy_path,
                            const TrainConfig& config, const RobotParams& robot,
                            const std::string& robot_text);

// The controller's chain of a policy (its stages, in order, with their parameters) as JSON:
// {"control_dt_s": .., ..., "stages": [{"name": "decode", "action_speed_gain": 1.25}, ...]}.
std::string ControllerChainJson(const PolicyExport& policy);

// An ONNX model (IR 8, opset 13) of the actor: input "observation" [N, obs] float32, output
// "action" [N, 12] float32, nodes Gemm, Relu and Tanh only; the layouts, the decoding, the
// controller's chain (serl.controller, ControllerChainJson), the robot file and the provenance in
// metadata_props.
std::string OnnxModelBytes(const PolicyExport& policy);

// A dependency-free C++17 header: namespace serl_policy, kObservationSize, kActionSize, the
// weights as constexpr float arrays, Act(observation, action), and the whole controller as
// serl::Controller runs it, class Controller with Reset(goal) and Update(measurement, commands)
// (docs/export.md). ConfigError naming the stage when a stage of the chain has no C++ form.
std::string CppHeaderText(const PolicyExport& policy);

}  // namespace serl
