#include "serl/io/policy_export.h"

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <sstream>

#include "serl/dynamics/pose_regulation_env.h"
#include "serl/io/config_error.h"
#include "serl/io/csv_table.h"
#include "serl/io/train_config.h"

namespace serl {
namespace {

// The policy's layers as the parameter vector holds them: W_l (outputs × inputs, column-major)
// then b_l.
struct Layer {
  int inputs, outputs;
  const float* weights;  // column-major: W(o, i) = weights[i * outputs + o]
  const float* bias;
};

std::vector<Layer> LayersOf(const Mlp<float>& actor) {
  std::vector<Layer> layers;
  const float* p = actor.parameters().data();
  const std::vector<int>& sizes = actor.sizes();
  for (std::size_t l = 0; l + 1 < sizes.size(); ++l) {
    const Layer layer{sizes[l], sizes[l + 1], p, p + sizes[l] * sizes[l + 1]};
    layers.push_back(layer);
    p = layer.bias + layer.outputs;
  }
  return layers;
}

constexpr char kDecoding[] =
    "per wheel (fl, fr, rl, rr) three values in [-1, 1]: speed, sin b, cos b. Each is clipped "
    "to [-1, 1]; the wheel's contact speed is speed * max_wheel_speed, its spin rate that over "
    "the wheel's radius (rad/s); its steering angle is atan2(sin b, cos b) minus the robot "
    "file's steer_offset_rad of that wheel, wrapped to [-pi, pi) (the current angle is kept when "
    "sin b and cos b are both ~0)";
constexpr char kRigidDecoding[] =
    "; then, since the policy was trained with rigid wheel commands (env.wheel_commands: "
    "rigid), those four wheels' least-squares body twist (kinematics/README.md eq. K3, scaled "
    "into the wheel limit by K4) is what the motors drive: its wheel commands (K2, each wheel "
    "turned the short way from its measured steer) with each spin rate times the cosine of the "
    "wheel's remaining steering error, as serl::SwerveKinematics::ToBodyTwist, "
    "ToWheelCommandsFrom and serl::CompensateMisalignment compute them (serl::kinematics)";
constexpr char kPacedDecoding[] =
    "; paced (env.wheel_commands: rigid_paced): before that scaling the twist is scaled so that "
    "its fastest wheel's contact speed equals the fastest of the four decoded contact speeds "
    "(zero when the twist's fastest wheel is below 1e-9 m/s)";

// The steering deadbands (EnvConfig::steer_deadband_rad, steer_deadband_cross_speed), with their
// values: they sit between the decoding and the steering motors.
std::string SteerDeadbandDecoding(const EnvConfig& env) {
  if (env.steer_deadband_rad <= 0.0 && env.steer_deadband_cross_speed <= 0.0) return "";
  char text[512];
  std::snprintf(text, sizeof text,
                "; last, each wheel's steering setpoint keeps its previous value (the measured "
                "steer after a reset) while the new one is within %.9g rad of it, the short way "
                "round (env.steer_deadband_rad), or while the decoded contact velocity's "
                "component across the kept direction is at most %.9g * max_wheel_speed "
                "(env.steer_deadband_cross_speed; the whole velocity beyond 90 degrees); the "
                "spin rate passes unchanged",
                env.steer_deadband_rad, env.steer_deadband_cross_speed);
  return text;
}

// Protocol Buffers' wire format, as much of it as an ONNX model needs: varints and
// length-delimited fields (https://protobuf.dev/programming-guides/encoding/).
class ProtoWriter {
 public:
  ProtoWriter& Int(int field, std::uint64_t value) {
    Varint(static_cast<std::uint64_t>(field) << 3);
    Varint(value);
    return *this;
  }
  ProtoWriter& Bytes(int field, const std::string& bytes) {
    Varint((static_cast<std::uint64_t>(field) << 3) | 2);
    Varint(bytes.size());
    out_ += bytes;
    return *this;
  }
  ProtoWriter& Message(int field, const ProtoWriter& message) { return Bytes(field, message.out_); }
  const std::string& bytes() const { return out_; }

 private:
  void Varint(std::uint64_t v) {
    do {
      const auto low = static_cast<char>(v & 0x7f);
      v >>= 7;
      out_ += static_cast<char>(low | (v ? 0x80 : 0));
    } while (v);
  }
  std::string out_;
};

// onnx.proto field numbers.
namespace onnx {
enum Model {
  kIrVersion = 1,
  kProducerName = 2,
  kProducerVersion = 3,
  kGraph = 7,
  kOpset = 8,
  kMetadata = 14
};
enum Graph { kNode = 1, kGraphName = 2, kInitializer = 5, kInput = 11, kOutput = 12 };
enum Node { kNodeInput = 1, kNodeOutput = 2, kNodeName = 3, kOpType = 4 };
enum Tensor { kDims = 1, kDataType = 2, kTensorName = 8, kRawData = 9 };
constexpr int kFloat = 1;  // TensorProto.DataType.FLOAT
}  // namespace onnx

ProtoWriter Node(const std::string& op, const std::vector<std::string>& inputs,
                 const std::string& output) {
  ProtoWriter node;
  for (const std::string& in : inputs) node.Bytes(onnx::kNodeInput, in);
  node.Bytes(onnx::kNodeOutput, output).Bytes(onnx::kNodeName, output).Bytes(onnx::kOpType, op);
  return node;
}

ProtoWriter FloatTensor(const std::string& name, const std::vector<std::int64_t>& dims,
                        const float* data, std::size_t count) {
  ProtoWriter t;
  for (std::int64_t d : dims) t.Int(onnx::kDims, static_cast<std::uint64_t>(d));
  t.Int(onnx::kDataType, onnx::kFloat).Bytes(onnx::kTensorName, name);
  std::string raw(count * sizeof(float), '\0');  // little-endian, as ONNX's raw_data is
  std::memcpy(raw.data(), data, raw.size());
  return t.Bytes(onnx::kRawData, raw);
}

// A float tensor [N, width] with N symbolic.
ProtoWriter BatchValueInfo(const std::string& name, int width) {
  ProtoWriter batch, features, shape, tensor, type, info;
  batch.Bytes(2, "N");                                 // Dimension.dim_param
  features.Int(1, static_cast<std::uint64_t>(width));  // Dimension.dim_value
  shape.Message(1, batch).Message(1, features);        // TensorShapeProto.dim
  tensor.Int(1, onnx::kFloat).Message(2, shape);       // TypeProto.Tensor
  type.Message(1, tensor);                             // TypeProto.tensor_type
  return info.Bytes(1, name).Message(2, type);         // ValueInfoProto
}

std::string FloatLiteral(float v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.9ef", static_cast<double>(v));  // round-trips a float
  return text;
}

}  // namespace

PolicyExport DescribePolicy(const Policy& policy, const std::string& policy_path,
                            const TrainConfig& config, const RobotParams& robot,
                            const std::string& robot_text) {
  if (config.residual.enabled) {
    throw ConfigError(policy_path +
                      ": a residual policy (residual.enabled) acts as the analytic controller's "
                      "action plus its actor's; export and act run the actor alone");
  }
  std::string decoding = kDecoding;
  if (config.env.wheel_commands != WheelCommandMode::kIndependent) decoding += kRigidDecoding;
  if (config.env.wheel_commands == WheelCommandMode::kRigidPaced) decoding += kPacedDecoding;
  decoding += SteerDeadbandDecoding(config.env);
  PolicyExport e{policy.actor,
                 ObservationNames(config.env.observation, config.env.previous_action),
                 ActionNames(),
                 std::move(decoding),
                 robot,
                 robot_text,
                 policy.provenance,
                 policy_path};
  if (policy.actor.inputs() != static_cast<int>(e.observation_names.size()) ||
      policy.actor.outputs() != kActionSize) {
    throw ConfigError(policy_path + ": the actor reads " + std::to_string(policy.actor.inputs()) +
                      " values and writes " + std::to_string(policy.actor.outputs()) +
                      "; its config's observation '" +
                      std::string(ToString(config.env.observation)) + "' has " +
                      std::to_string(e.observation_names.size()) + " and the action " +
                      std::to_string(kActionSize) + ": it cannot be exported");
  }
  return e;
}

std::string OnnxModelBytes(const PolicyExport& policy) {
  const std::vector<Layer> layers = LayersOf(policy.actor);
  ProtoWriter graph;
  std::string x = "observation";
  for (std::size_t l = 0; l < layers.size(); ++l) {
    const Layer& layer = layers[l];
    const bool last = l + 1 == layers.size();
    const bool tanh = last && policy.actor.output_activation() == OutputActivation::kTanh;
    const std::string index = std::to_string(l);
    std::string w = "W", b = "b";  // (appended, not "W" + index: GCC 12 bug 105329 warns)
    w += index;
    b += index;
    // Gemm computes x·B + b; W's column-major block is exactly B = Wᵀ, row-major [in, out].
    graph.Message(onnx::kInitializer,
                  FloatTensor(w, {layer.inputs, layer.outputs}, layer.weights,
                              static_cast<std::size_t>(layer.inputs) * layer.outputs));
    graph.Message(onnx::kInitializer, FloatTensor(b, {layer.outputs}, layer.bias, layer.outputs));
    const std::string affine = last && !tanh ? "action" : "affine" + index;
    graph.Message(onnx::kNode, Node("Gemm", {x, w, b}, affine));
    if (!last) {
      x = "hidden" + index;
      graph.Message(onnx::kNode, Node("Relu", {affine}, x));
    } else if (tanh) {
      graph.Message(onnx::kNode, Node("Tanh", {affine}, "action"));
    }
  }
  graph.Bytes(onnx::kGraphName, "serl_actor");
  graph.Message(onnx::kInput, BatchValueInfo("observation", policy.actor.inputs()));
  graph.Message(onnx::kOutput, BatchValueInfo("action", policy.actor.outputs()));

  ProtoWriter opset;
  opset.Bytes(1, "").Int(2, 13);
  ProtoWriter model;
  model.Int(onnx::kIrVersion, 8)
      .Bytes(onnx::kProducerName, "serl")
      .Bytes(onnx::kProducerVersion, "export")
      .Message(onnx::kGraph, graph)
      .Message(onnx::kOpset, opset);
  const std::vector<std::pair<std::string, std::string>> metadata = {
      {"serl.observation", CsvRow(policy.observation_names)},
      {"serl.action", CsvRow(policy.action_names)},
      {"serl.action_decoding", policy.action_decoding},
      {"serl.robot", policy.robot_text},
      {"serl.provenance", policy.provenance},
      {"serl.source", policy.source}};
  for (const auto& [key, value] : metadata) {
    ProtoWriter entry;
    model.Message(onnx::kMetadata, entry.Bytes(1, key).Bytes(2, value));
  }
  return model.bytes();
}

std::string CppHeaderText(const PolicyExport& policy) {
  const std::vector<Layer> layers = LayersOf(policy.actor);
  int widest = 0;
  for (const Layer& l : layers) widest = std::max({widest, l.inputs, l.outputs});
  std::ostringstream h;
  h << "// A serl policy as plain C++17, generated by `serl export --format cpp` from\n"
    << "// " << policy.source << ". No dependencies beyond <cmath>.\n//\n"
    << "// Observation (kObservationSize floats, in this order):\n//   "
    << CsvRow(policy.observation_names) << "\n"
    << "// Action (kActionSize floats, in this order):\n//   " << CsvRow(policy.action_names)
    << "\n// Decoding (DecodeAction): " << policy.action_decoding << ".\n//\n// Provenance:\n";
  std::istringstream provenance(policy.provenance);
  for (std::string line; std::getline(provenance, line);) h << "//   " << line << "\n";
  h << "#pragma once\n\n#include <cmath>\n\nnamespace serl_policy {\n\n"
    << "constexpr int kObservationSize = " << policy.actor.inputs() << ";\n"
    << "constexpr int kActionSize = " << policy.actor.outputs() << ";\n"
    << "constexpr int kNumWheels = 4;  // fl, fr, rl, rr\n\n"
    << "// The robot file the action decodes for.\n"
    << "constexpr float kMaxWheelSpeed_mps = "
    << FloatLiteral(static_cast<float>(policy.robot.limits.wheel_speed_mps)) << ";\n"
    << "constexpr float kWheelRadius_m[kNumWheels] = {";
  for (std::size_t i = 0; i < kNumWheels; ++i)
    h << (i ? ", " : "") << FloatLiteral(static_cast<float>(policy.robot.wheels[i].radius_m));
  h << "};\nconstexpr float kSteerOffset_rad[kNumWheels] = {";
  for (std::size_t i = 0; i < kNumWheels; ++i)
    h << (i ? ", " : "")
      << FloatLiteral(static_cast<float>(policy.robot.wheels[i].steer_offset_rad));
  h << "};\n\n// Layer l: y = W_l x + b_l, W_l row-major (outputs x inputs).\n";
  for (std::size_t l = 0; l < layers.size(); ++l) {
    const Layer& layer = layers[l];
    h << "constexpr float kW" << l << "[" << layer.outputs * layer.inputs << "] = {";
    for (int o = 0; o < layer.outputs; ++o) {
      h << "\n   ";
      for (int i = 0; i < layer.inputs; ++i)
        h << " " << FloatLiteral(layer.weights[i * layer.outputs + o]) << ",";
    }
    h << "};\nconstexpr float kB" << l << "[" << layer.outputs << "] = {";
    for (int o = 0; o < layer.outputs; ++o) h << (o ? ", " : "") << FloatLiteral(layer.bias[o]);
    h << "};\n";
  }
  h << "\nnamespace detail {\n"
    << "inline void Dense(const float* w, const float* b, int inputs, int outputs, const float* "
       "x,\n"
    << "                  float* y) {\n"
    << "  for (int o = 0; o < outputs; ++o) {\n"
    << "    float sum = b[o];\n"
    << "    for (int i = 0; i < inputs; ++i) sum += w[o * inputs + i] * x[i];\n"
    << "    y[o] = sum;\n  }\n}\n"
    << "inline void Relu(float* y, int n) {\n"
    << "  for (int k = 0; k < n; ++k) y[k] = y[k] > 0.0f ? y[k] : 0.0f;\n}\n"
    << "}  // namespace detail\n\n"
    << "// The action for one observation: ReLU hidden layers, "
    << (policy.actor.output_activation() == OutputActivation::kTanh ? "tanh" : "linear")
    << " output.\ninline void Act(const float* observation, float* action) {\n"
    << "  float a[" << widest << "], b[" << widest << "];\n";
  const char* buffers[2] = {"a", "b"};
  std::string x = "observation";
  for (std::size_t l = 0; l < layers.size(); ++l) {
    const bool last = l + 1 == layers.size();
    const std::string y = last ? "action" : buffers[l % 2];
    h << "  detail::Dense(kW" << l << ", kB" << l << ", " << layers[l].inputs << ", "
      << layers[l].outputs << ", " << x << ", " << y << ");\n";
    if (!last) h << "  detail::Relu(" << y << ", " << layers[l].outputs << ");\n";
    x = y;
  }
  if (policy.actor.output_activation() == OutputActivation::kTanh)
    h << "  for (int k = 0; k < kActionSize; ++k) action[k] = std::tanh(action[k]);\n";
  h << "}\n\n"
    << "struct WheelCommand {\n  float steer_rad;   // steering angle\n"
    << "  float spin_radps;  // wheel spin rate\n};\n\n"
    << "// The wheel commands of an action; `current_steer_rad` (per wheel) is kept where an\n"
    << "// action gives no direction.\n"
    << "inline void DecodeAction(const float* action, const float* current_steer_rad,\n"
    << "                         WheelCommand* commands) {\n"
    << "  const float pi = 3.14159265358979f;\n"
    << "  auto clip = [](float v) { return v < -1.0f ? -1.0f : (v > 1.0f ? 1.0f : v); };\n"
    << "  for (int i = 0; i < kNumWheels; ++i) {\n"
    << "    const float speed = clip(action[3 * i]) * kMaxWheelSpeed_mps;\n"
    << "    const float sin_b = clip(action[3 * i + 1]), cos_b = clip(action[3 * i + 2]);\n"
    << "    float steer = current_steer_rad[i];\n"
    << "    if (std::hypot(sin_b, cos_b) > 1e-6f) {\n"
    << "      steer = std::atan2(sin_b, cos_b) - kSteerOffset_rad[i];\n"
    << "      steer -= 2.0f * pi * std::floor((steer + pi) / (2.0f * pi));\n    }\n"
    << "    commands[i] = {steer, speed / kWheelRadius_m[i]};\n  }\n}\n\n"
    << "}  // namespace serl_policy\n";
  return h.str();
}

}  // namespace serl
