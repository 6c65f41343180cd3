#pragma once

#include <string>
#include <utility>
#include <vector>

#include "serl/agents/checkpoint.h"
#include "serl/io/train_config.h"
#include "serl/kinematics/robot_params.h"

namespace serl {

// A policy file as it leaves serl: the actor, the layouts of what it reads and writes, the robot
// that decodes its action, and where it came from.
struct PolicyExport {
  Mlp<float> actor;
  std::vector<std::string> observation_names;  // ObservationNames of its training config
  std::vector<std::string> action_names;       // ActionNames
  // How the action becomes motor commands: DecodeAction's rule, and with rigid wheel commands
  // (env.wheel_commands) the step the robot's side adds after it.
  std::string action_decoding;
  RobotParams robot;
  std::string robot_text;  // the robot file, as exported beside the weights
  std::string provenance;  // the policy file's
  std::string source;      // the policy file's path
};

// Checks, against the policy's training config (PolicyTrainConfig), that the actor reads
// that config's observation and writes the environment's 12 action values, and that the
// policy is not a residual one (whose action the actor alone does not give); ConfigError
// naming `policy_path` otherwise.
PolicyExport DescribePolicy(const Policy& policy, const std::string& policy_path,
                            const TrainConfig& config, const RobotParams& robot,
                            const std::string& robot_text);

// An ONNX model (IR 8, opset 13) of the actor: input "observation" [N, obs] float32, output
// "action" [N, 12] float32, nodes Gemm, Relu and Tanh only; the layouts, the decoding, the
// robot file and the provenance in metadata_props.
std::string OnnxModelBytes(const PolicyExport& policy);

// A dependency-free C++17 header: namespace serl_policy, kObservationSize, kActionSize, the
// weights as constexpr float arrays, Act(observation, action) and DecodeAction(action,
// commands) to wheel commands, the layouts in its comments.
std::string CppHeaderText(const PolicyExport& policy);

}  // namespace serl
