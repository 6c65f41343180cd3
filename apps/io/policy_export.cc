#include "serl/io/policy_export.h"

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <sstream>

#include "serl/control/observation.h"
#include "serl/dynamics/pose_regulation_env.h"
#include "serl/io/config_error.h"
#include "serl/io/csv_table.h"
#include "serl/io/train_config.h"
#include "serl/kinematics/ideal_reference.h"

namespace serl {
namespace {

// The policy's layers as the parameter vector holds them: W_l (outputs × inputs, column-major)
// and b_l, each where the Mlp keeps it (blocks are padded to 16 values).
struct Layer {
  int inputs, outputs;
  const float* weights;  // column-major: W(o, i) = weights[i * outputs + o]
  const float* bias;
};

std::vector<Layer> LayersOf(const Mlp<float>& actor) {
  std::vector<Layer> layers;
  for (int l = 0; l < actor.layers(); ++l) {
    const auto W = actor.Weight(l);
    layers.push_back(
        {static_cast<int>(W.cols()), static_cast<int>(W.rows()), W.data(), actor.Bias(l).data()});
  }
  return layers;
}

// The helpers of the exported header (the kinematic model and the analytic law in double).
constexpr char kHeaderPrelude[] =
#include "controller_header_prelude.inc"
    ;

// Provenance text as header comments: a backslash would continue a comment onto the next line,
// and "??" begins a trigraph where a compiler still reads them (C++14 and before).
std::string CommentSafe(const std::string& line) {
  std::string out;
  for (const char c : line) {
    if (c == '\\') {
      out += "(backslash)";
    } else if (c == '?' && !out.empty() && out.back() == '?') {
      out += " ?";
    } else {
      out += c;
    }
  }
  return out;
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

// The stages of the policy's chain, as its controller builds them.
std::vector<std::unique_ptr<ActionStage>> StagesOf(const PolicyExport& policy) {
  const std::optional<AnalyticController> base =
      policy.residual ? std::optional(AnalyticController(policy.robot, *policy.residual))
                      : std::nullopt;
  return MakeStages(
      {policy.controller, policy.robot, base ? &*base : nullptr, policy.residual_scale});
}

// The rest of the header after the network: the measurement, the helpers and the controller.
void ControllerHeaderText(const PolicyExport& policy, std::ostringstream* out) {
  const ControllerConfig& c = policy.controller;
  const RobotParams& robot = policy.robot;
  std::string members, reset, apply;
  bool recorded = false;
  for (const auto& stage : StagesOf(policy)) {
    const std::optional<StageCpp> cpp = stage->Cpp();
    if (!cpp)
      throw ConfigError(policy.source + ": the controller's stage '" +
                        std::string(stage->declaration().name) +
                        "' has no C++ form for the exported header; export it as onnx or run "
                        "the policy file in serl::Controller");
    if (!recorded && !stage->shapes_policy_action()) {  // as Controller::Command records it
      apply +=
          "    for (int j = 0; j < 12; ++j) previous_action_[j] = detail::Clamp(action[j], -1.0, "
          "1.0);\n";
      recorded = true;
    }
    members += cpp->members;
    reset += cpp->reset;
    apply += cpp->apply;
  }
  const auto list = [](auto value) {
    std::string text;
    for (std::size_t i = 0; i < kNumWheels; ++i) text += (i ? ", " : "") + CppDouble(value(i));
    return text;
  };
  std::ostringstream& h = *out;
  h << "// One reading of the robot (wheels fl, fr, rl, rr): the time, the pose as the pose "
       "sensor\n"
    << "// reads it, each wheel's steering angle and spin rate as its encoders read them.\n"
    << "struct Measurement {\n  double time_s;\n  double x_m, y_m, theta_rad;\n"
    << "  double steer_rad[4];\n  double spin_radps[4];\n};\n\n"
    << "struct WheelCommand {\n  double steer_rad;   // steering angle\n"
    << "  double spin_radps;  // wheel spin rate\n};\n\n"
    << "namespace detail {\n"
    << "constexpr double kPi = 3.14159265358979323846;\n"
    << "constexpr double kWheelX[4] = {"
    << list([&](std::size_t i) { return robot.wheels[i].position_m.x(); }) << "};\n"
    << "constexpr double kWheelY[4] = {"
    << list([&](std::size_t i) { return robot.wheels[i].position_m.y(); }) << "};\n"
    << "constexpr double kRadius[4] = {"
    << list([&](std::size_t i) { return robot.wheels[i].radius_m; }) << "};\n"
    << "constexpr double kSteerOffset[4] = {"
    << list([&](std::size_t i) { return robot.wheels[i].steer_offset_rad; }) << "};\n"
    << "constexpr double kMaxWheelSpeed = " << CppDouble(robot.limits.wheel_speed_mps) << ";\n"
    << "constexpr double kMaxYawRate = " << CppDouble(MaxYawRate(robot)) << ";\n"
    << "constexpr double kSlowDownDistance = " << CppDouble(c.ideal.slow_down_distance_m) << ";\n"
    << "constexpr double kSlowDownAngle = " << CppDouble(c.ideal.slow_down_angle_rad) << ";\n"
    << kHeaderPrelude << "}  // namespace detail\n\n";
  const bool filtered = c.pose_estimate == PoseEstimate::kFiltered;
  const bool steer_layout = c.observation == ObservationLayout::kPaperSteer;
  const bool ik = c.wheel_reference == WheelReference::kIk;
  h << "// The controller serl evaluated, whole: pose estimate, observation, policy, action "
       "stages,\n"
    << "// stop. Reset(goal), then Update once a period; false: it commanded a stop (spin 0,\n"
    << "// steering held) because the goal is reached or the measurement is not usable.\n"
    << "class Controller {\n public:\n"
    << "  void Reset(double goal_x_m, double goal_y_m, double goal_theta_rad) {\n"
    << "    goal_ = {goal_x_m, goal_y_m, goal_theta_rad};\n    started_ = false;\n  }\n\n"
    << "  bool Update(const Measurement& m, WheelCommand commands[4]) {\n"
    << "    double sum = m.time_s + m.x_m + m.y_m + m.theta_rad;\n"
    << "    for (int i = 0; i < 4; ++i) sum += m.steer_rad[i] + m.spin_radps[i];\n"
    << "    if (!std::isfinite(sum)) return Stop(commands);\n"
    << "    if (started_ && !(m.time_s > last_time_s_)) return Stop(commands);\n"
    << "    if (started_ && m.time_s - last_time_s_ > "
    << CppDouble(kTimeoutPeriods * c.control_dt_s) << ") {\n"
    << "      const detail::Pose start = start_;\n      started_ = false;\n      Sense(m);\n"
    << "      start_ = start;\n      return Stop(commands);\n    }\n"
    << "    Sense(m);\n"
    << "    if (std::hypot(goal_.x - estimate_.x, goal_.y - estimate_.y) < "
    << CppDouble(c.stop_tolerance_scale * c.success_distance_m) << " &&\n"
    << "        std::fabs(detail::Wrap(goal_.theta - estimate_.theta)) < "
    << CppDouble(c.stop_tolerance_scale * c.success_angle_rad);
  if (c.stop_checks_measurement)
    h << " &&\n        std::hypot(goal_.x - m.x_m, goal_.y - m.y_m) < "
      << CppDouble(c.success_distance_m) << " &&\n"
      << "        std::fabs(detail::Wrap(goal_.theta - m.theta_rad)) < "
      << CppDouble(c.success_angle_rad);
  h << ")\n"
    << "      return Stop(commands);\n"
    << "    double action[kActionSize];\n"
    << "    Act(observation_, action);\n"
    << "    bool finite = true;\n"
    << "    for (int k = 0; k < kObservationSize; ++k) finite = finite && "
       "std::isfinite(observation_[k]);\n"
    << "    for (int j = 0; j < kActionSize; ++j) finite = finite && std::isfinite(action[j]);\n"
    << "    if (!finite) return Stop(commands);\n";
  h << apply << "    for (int i = 0; i < 4; ++i) held_steer_[i] = commands[i].steer_rad;\n"
    << "    return true;\n  }\n\n private:\n"
    << "  bool Stop(WheelCommand commands[4]) const {\n"
    << "    for (int i = 0; i < 4; ++i) commands[i] = {held_steer_[i], 0.0};\n    return false;\n  "
       "}\n\n"
    << "  void Sense(const Measurement& m) {\n"
    << "    const detail::Twist twist = detail::BodyTwist(m.steer_rad, m.spin_radps);\n"
    << "    const detail::Pose measured{m.x_m, m.y_m, m.theta_rad};\n"
    << "    if (!started_) {\n      estimate_ = measured;\n      last_twist_ = twist;\n"
    << "      start_ = estimate_;\n"
    << "      for (int i = 0; i < 4; ++i) held_steer_[i] = m.steer_rad[i];\n"
    << "      for (double& a : previous_action_) a = 0.0;\n"
    << reset << "      started_ = true;\n    } else {\n";
  if (filtered) {
    h << "      // K8: odometry (the step's mean encoder twist, K3 and K5) pulled toward the "
         "sensor.\n"
      << "      const detail::Twist mean{0.5 * (last_twist_.vx + twist.vx), 0.5 * (last_twist_.vy "
         "+ twist.vy),\n"
      << "                               0.5 * (last_twist_.omega + twist.omega)};\n"
      << "      last_twist_ = twist;\n"
      << "      const detail::Pose p = detail::Integrate(estimate_, mean, "
      << CppDouble(c.control_dt_s) << ");\n"
      << "      const double g = " << CppDouble(c.pose_filter_gain) << ";\n"
      << "      estimate_ = {p.x + g * (measured.x - p.x), p.y + g * (measured.y - p.y),\n"
      << "                   p.theta + g * detail::Wrap(measured.theta - p.theta)};\n";
  } else {
    h << "      estimate_ = measured;\n";
  }
  h << "    }\n    last_time_s_ = m.time_s;\n"
    << "    // The observation (paper II-D), in serl::WriteObservation's order.\n"
    << "    const detail::Twist ideal = detail::IdealTwist(estimate_, goal_);\n"
    << "    const detail::Pose e = detail::Between(estimate_, goal_);\n"
    << "    const double d0 = std::hypot(goal_.x - start_.x, goal_.y - start_.y);\n"
    << "    const double a0 = std::fabs(detail::Wrap(goal_.theta - start_.theta));\n"
    << "    double* o = observation_;\n"
    << "    o[0] = std::hypot(goal_.x - estimate_.x, goal_.y - estimate_.y) / detail::Max(d0, "
    << CppDouble(c.success_distance_m) << ");\n"
    << "    o[1] = e.theta / detail::Max(a0, " << CppDouble(c.success_angle_rad) << ");\n"
    << "    o[2] = ideal.vx / detail::kMaxWheelSpeed;\n    o[3] = ideal.vy / "
       "detail::kMaxWheelSpeed;\n"
    << "    for (int i = 0; i < 4; ++i) {\n      double ux, uy, rx = ideal.vx, ry = ideal.vy;\n"
    << "      detail::MeasuredContact(i, m.steer_rad[i], m.spin_radps[i], &ux, &uy);\n"
    << (ik ? "      detail::TwistContact(ideal, i, &rx, &ry);\n" : "")
    << "      o[4 + 2 * i] = (ux - rx) / detail::kMaxWheelSpeed;\n"
    << "      o[5 + 2 * i] = (uy - ry) / detail::kMaxWheelSpeed;\n    }\n"
    << "    o[12] = ideal.omega / detail::kMaxYawRate;\n"
    << "    o[13] = twist.omega / detail::kMaxYawRate;\n";
  if (steer_layout)
    h << "    for (int i = 0; i < 4; ++i) {\n      o[14 + 2 * i] = std::sin(m.steer_rad[i]);\n"
      << "      o[15 + 2 * i] = std::cos(m.steer_rad[i]);\n    }\n";
  if (c.previous_action)
    h << "    for (int j = 0; j < 12; ++j) o[kObservationSize - 12 + j] = previous_action_[j];\n";
  h << "    for (int k = 0; k < kObservationSize; ++k)\n"
    << "      o[k] = detail::Clamp(o[k], -" << CppDouble(c.observation_clip) << ", "
    << CppDouble(c.observation_clip) << ");\n  }\n\n"
    << members
    << "  detail::Pose goal_{0.0, 0.0, 0.0}, start_{0.0, 0.0, 0.0}, estimate_{0.0, 0.0, 0.0};\n"
    << "  detail::Twist last_twist_{0.0, 0.0, 0.0};\n"
    << "  double observation_[kObservationSize] = {};\n  double previous_action_[12] = {};\n"
    << "  double held_steer_[4] = {};\n  double last_time_s_ = 0.0;\n  bool started_ = false;\n"
    << "};\n\n}  // namespace serl_policy\n";
}

}  // namespace

std::string ControllerChainJson(const PolicyExport& policy) {
  const ControllerConfig& c = policy.controller;
  std::ostringstream j;
  j << "{\"control_dt_s\": " << CppDouble(c.control_dt_s) << ", \"pose_estimate\": \""
    << ToString(c.pose_estimate) << "\""
    << ", \"pose_filter_gain\": " << CppDouble(c.pose_filter_gain) << ", \"observation\": \""
    << ToString(c.observation) << "\""
    << ", \"wheel_reference\": \"" << ToString(c.wheel_reference) << "\""
    << ", \"previous_action\": " << (c.previous_action ? "true" : "false")
    << ", \"observation_clip\": " << CppDouble(c.observation_clip)
    << ", \"slow_down_distance_m\": " << CppDouble(c.ideal.slow_down_distance_m)
    << ", \"slow_down_angle_rad\": " << CppDouble(c.ideal.slow_down_angle_rad)
    << ", \"stop_distance_m\": " << CppDouble(c.stop_tolerance_scale * c.success_distance_m)
    << ", \"stop_angle_rad\": " << CppDouble(c.stop_tolerance_scale * c.success_angle_rad)
    << ", \"stop_checks_measurement\": " << (c.stop_checks_measurement ? "true" : "false")
    << ", \"success_distance_m\": " << CppDouble(c.success_distance_m)
    << ", \"success_angle_rad\": " << CppDouble(c.success_angle_rad) << ", \"stages\": [";
  bool first = true;
  for (const auto& stage : StagesOf(policy)) {
    j << (first ? "" : ", ") << "{\"name\": \"" << stage->declaration().name << "\"";
    for (const StageParameter& p : stage->Parameters())
      j << ", \"" << p.key << "\": " << CppDouble(p.value);
    j << "}";
    first = false;
  }
  j << "]}";
  return j.str();
}

PolicyExport DescribePolicy(const Policy& policy, const std::string& policy_path,
                            const TrainConfig& config, const RobotParams& robot,
                            const std::string& robot_text) {
  PolicyExport e{policy.actor,
                 config.env,
                 config.residual.enabled ? std::optional(config.analytic) : std::nullopt,
                 config.residual.scale,
                 ObservationNames(config.env.observation, config.env.previous_action),
                 ActionNames(),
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
      {"serl.controller", ControllerChainJson(policy)},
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
    << "// Observation (kObservationSize values, in this order):\n//   "
    << CsvRow(policy.observation_names) << "\n"
    << "// Action (kActionSize values, in this order):\n//   " << CsvRow(policy.action_names)
    << "\n// Controller (class Controller, as serl::Controller runs it): "
    << ControllerChainJson(policy) << "\n//\n// Provenance:\n";
  std::istringstream provenance(policy.provenance);
  for (std::string line; std::getline(provenance, line);) h << "//   " << CommentSafe(line) << "\n";
  h << "#pragma once\n\n#include <cmath>\n\n"
    << "// No floating-point contraction in this header, as serl is built: every product and sum\n"
    << "// is rounded as written, so the commands are serl's to the bit on any instruction set.\n"
    << "#if defined(__clang__)\n#pragma float_control(push)\n#pragma clang fp contract(off)\n"
    << "#elif defined(__GNUC__)\n#pragma GCC push_options\n#pragma GCC "
       "optimize(\"fp-contract=off\")\n"
    << "#endif\n\nnamespace serl_policy {\n\n"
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
    << "// In double, as serl's controller evaluates the float weights: sums as close to exact as\n"
    << "// they allow, so that the order of summation moves a result by rounding of 1e-16 only.\n"
    << "inline void Dense(const float* w, const float* b, int inputs, int outputs, const double* "
       "x,\n"
    << "                  double* y) {\n"
    << "  for (int o = 0; o < outputs; ++o) {\n"
    << "    double sum = b[o];\n"
    << "    for (int i = 0; i < inputs; ++i) sum += static_cast<double>(w[o * inputs + i]) * "
       "x[i];\n"
    << "    y[o] = sum;\n  }\n}\n"
    << "inline void Relu(double* y, int n) {\n"
    << "  for (int k = 0; k < n; ++k) y[k] = y[k] > 0.0 ? y[k] : 0.0;\n}\n"
    << "}  // namespace detail\n\n"
    << "// The action for one observation: ReLU hidden layers, "
    << (policy.actor.output_activation() == OutputActivation::kTanh ? "tanh" : "linear")
    << " output.\ninline void Act(const double* observation, double* action) {\n"
    << "  double a[" << widest << "]"
    << (layers.size() > 2 ? ", b[" + std::to_string(widest) + "]" : "")
    << ";  // hidden activations, alternating\n";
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
  h << "}\n\n";
  ControllerHeaderText(policy, &h);
  h << "\n#if defined(__clang__)\n#pragma float_control(pop)\n#elif defined(__GNUC__)\n"
    << "#pragma GCC pop_options\n#endif\n";
  return h.str();
}

}  // namespace serl
