// serl export: a policy file as an ONNX model or a dependency-free C++ header.
#include <cstdio>

#include "serl/cli/cli_options.h"
#include "serl/io/atomic_file.h"
#include "serl/io/data_paths.h"
#include "serl/io/policy_export.h"
#include "serl/io/robot_file.h"
#include "serl/io/train_config.h"

namespace serl {
namespace {

namespace po = boost::program_options;

constexpr char kUsage[] =
    "usage: serl export --policy FILE --format onnx|cpp --out FILE [--robot FILE]\n"
    "Writes the policy's actor for use outside serl (docs/export.md):\n"
    "  onnx  an ONNX model (opset 13, Gemm/Relu/Tanh): input 'observation' [N, obs] float32,\n"
    "        output 'action' [N, 12] float32; layouts, decoding, robot file and provenance in\n"
    "        its metadata_props\n"
    "  cpp   one C++17 header without dependencies: namespace serl_policy, Act() and\n"
    "        DecodeAction(), the weights as constexpr float arrays\n"
    "The robot file (default: the policy's) gives the decoding's radii, offsets and speed.";

}  // namespace

int RunExport(const CommandArgs& args) {
  return RunGuarded("export", [&] {
    std::string policy_path, format, out, robot_path;
    po::options_description options("options");
    options.add_options()("policy", po::value(&policy_path)->required(), "policy file")(
        "format", po::value(&format)->required(), "onnx or cpp")(
        "out", po::value(&out)->required(), "output file")("robot", po::value(&robot_path),
                                                           "robot file (default: the policy's)");
    po::variables_map values;
    if (!ParseCommandLine(args, options, kUsage, &values)) return 0;
    RequireOutputFile("out", out);
    if (format != "onnx" && format != "cpp")
      throw ConfigError("--format: expected onnx or cpp, got '" + format + "'");
    const Policy policy = ParsePolicyFile(ReadFile(policy_path), policy_path);
    const TrainConfig config = PolicyTrainConfig(policy, policy_path);
    if (robot_path.empty()) robot_path = ResolveDataPath(config.robot);
    const PolicyExport exported = DescribePolicy(policy, policy_path, config,
                                                 LoadRobotFile(robot_path), ReadFile(robot_path));
    WriteFileAtomically(out, format == "onnx" ? OnnxModelBytes(exported) : CppHeaderText(exported));
    std::printf("%s: %s (%d observations -> %d actions)\n", format.c_str(), out.c_str(),
                exported.actor.inputs(), exported.actor.outputs());
    return 0;
  });
}

}  // namespace serl
