// serl export: a policy file as an ONNX model, a dependency-free C++ header, or a policy file
// whose environment was changed after training.
#include <cstdio>

#include "serl/cli/cli_options.h"
#include "serl/evaluation/actor_policy.h"
#include "serl/evaluation/environment_factory.h"
#include "serl/io/atomic_file.h"
#include "serl/io/data_paths.h"
#include "serl/io/policy_export.h"
#include "serl/io/policy_provenance.h"
#include "serl/io/robot_file.h"
#include "serl/io/train_config.h"

namespace serl {
namespace {

namespace po = boost::program_options;

constexpr char kUsage[] =
    "usage: serl export --policy FILE --format onnx|cpp|policy --out FILE [--env ENV.yaml]\n"
    "                   [--robot FILE]\n"
    "Writes the policy for use outside serl (docs/export.md):\n"
    "  onnx    an ONNX model of the actor (opset 13, Gemm/Relu/Tanh): input 'observation'\n"
    "          [N, obs] float32, output 'action' [N, 12] float32; layouts, the controller's\n"
    "          chain (serl.controller), robot file and provenance in its metadata_props\n"
    "  cpp     one C++17 header without dependencies: namespace serl_policy, the whole\n"
    "          controller (class Controller: Reset, Update) and Act(), the weights as\n"
    "          constexpr float arrays\n"
    "  policy  a serl policy file: the same actor, its provenance's environment changed by --env\n"
    "--env ENV.yaml puts the env: section of ENV.yaml on top of the policy's environment before\n"
    "writing (the stop tolerance, the pose estimate, the steering smoothing; the keys that\n"
    "change what the actor was trained on are refused); the provenance names the keys changed\n"
    "(serl_policy.env_after_training).\n"
    "The robot file (default: the policy's) gives the controller's kinematic model.";

}  // namespace

int RunExport(const CommandArgs& args) {
  return RunGuarded("export", [&] {
    std::string policy_path, format, out, robot_path, env_file;
    po::options_description options("options");
    options.add_options()("policy", po::value(&policy_path)->required(), "policy file")(
        "format", po::value(&format)->required(), "onnx, cpp or policy")(
        "out", po::value(&out)->required(), "output file")(
        "env", po::value(&env_file), "ENV.yaml: its env: keys on top of the policy's environment")(
        "robot", po::value(&robot_path), "robot file (default: the policy's)");
    po::variables_map values;
    if (!ParseCommandLine(args, options, kUsage, &values)) return 0;
    RequireOutputFile("out", out);
    if (format != "onnx" && format != "cpp" && format != "policy")
      throw ConfigError("--format: expected onnx, cpp or policy, got '" + format + "'");
    Policy policy = ParsePolicyFile(ReadFile(policy_path), policy_path);
    TrainConfig config = PolicyTrainConfig(policy, policy_path);
    if (!env_file.empty()) {
      const TrainConfig trained = config;
      ApplyEnvAfterTraining(env_file, &config);
      policy.provenance = ProvenanceAfterTraining(policy.provenance, trained, config);
    }
    if (robot_path.empty()) robot_path = ResolveDataPath(config.robot);
    const RobotParams robot = LoadRobotFile(robot_path);
    if (format == "policy") {
      // A policy must still read what its environment gives (checked before writing).
      CheckActorFits(policy.actor, MakeEnvironment(config, robot, SimKind::kKinematic),
                     policy_path);
      WriteFileAtomically(out, PolicyFileBytes(policy.actor, policy.provenance));
    } else {
      const PolicyExport exported =
          DescribePolicy(policy, policy_path, config, robot, ReadFile(robot_path));
      WriteFileAtomically(out,
                          format == "onnx" ? OnnxModelBytes(exported) : CppHeaderText(exported));
    }
    std::printf("%s: %s (%d observations -> %d actions)\n", format.c_str(), out.c_str(),
                policy.actor.inputs(), policy.actor.outputs());
    return 0;
  });
}

}  // namespace serl
