#include "serl/io/controller_file.h"

#include "serl/io/atomic_file.h"
#include "serl/io/config_error.h"
#include "serl/io/gains_file.h"
#include "serl/io/robot_file.h"
#include "serl/io/yaml_config.h"

namespace serl {
namespace {

Controller Configured(Controller controller, const std::string& name) {
  std::string why;
  if (!controller.Configure(&why)) throw ConfigError(name + ": " + why);
  return controller;
}

}  // namespace

PolicyControllerSpec ReadPolicyControllerSpec(const Policy& policy, const std::string& name) {
  YamlReader document = YamlReader::FromString(policy.provenance, name + " (provenance)");
  YamlReader config = document.Map("config");
  PolicyControllerSpec spec;
  config.Read("robot", &spec.robot, YamlReader::Presence::kOptional);
  // The other sections are training's; a robot reads these three.
  constexpr auto kOptional = YamlReader::Presence::kOptional;
  if (config.Has("env")) ReadValidated(config.Map("env"), kOptional, VisitEnvConfig, &spec.env);
  if (config.Has("residual"))
    ReadValidated(config.Map("residual"), kOptional, VisitResidualConfig, &spec.residual);
  if (config.Has("analytic"))
    ReadValidated(config.Map("analytic"), kOptional, VisitAnalyticGains, &spec.analytic);
  return spec;
}

Controller LoadPolicyController(const std::string& policy_path, const std::string& robot_path) {
  return PolicyController(ParsePolicyFile(ReadFile(policy_path), policy_path), policy_path,
                          LoadRobotFile(robot_path));
}

Controller PolicyController(Policy policy, const std::string& name, const RobotParams& robot) {
  const PolicyControllerSpec spec = ReadPolicyControllerSpec(policy, name);
  ControlPolicy control;
  control.actor = std::move(policy.actor);
  if (spec.residual.enabled) control.analytic = spec.analytic;
  control.residual = spec.residual.enabled;
  control.residual_scale = spec.residual.scale;
  return Configured(Controller(robot, spec.env, std::move(control)), name);
}

Controller LoadAnalyticController(const std::string& gains_path, const std::string& robot_path) {
  ControlPolicy control;
  control.analytic = LoadGainsFile(gains_path);
  return Configured(Controller(LoadRobotFile(robot_path), ControllerConfig{}, std::move(control)),
                    gains_path);
}

}  // namespace serl
