#pragma once

#include <string>

#include "serl/agents/analytic_controller.h"
#include "serl/agents/checkpoint.h"
#include "serl/control/controller.h"
#include "serl/control/env_config.h"

namespace serl {

// What a policy file's provenance says its controller is: the config's env:, residual: and
// analytic: sections and the robot file it was trained with (`robot:`, under data/ or a path).
struct PolicyControllerSpec {
  EnvConfig env;
  ResidualConfig residual;
  AnalyticGains analytic;
  std::string robot;
};
// ConfigError naming `name` (the policy file) and the key when a section does not read.
PolicyControllerSpec ReadPolicyControllerSpec(const Policy& policy, const std::string& name);

// A configured controller from files, as code on a robot loads it (docs/export.md): a policy
// file serl wrote (residual ones included) and the robot file the controller believes; or a gains
// file for the analytic law (the env: keys' defaults). ConfigError naming the file when one does
// not read or the actor does not fit its config.
Controller LoadPolicyController(const std::string& policy_path, const std::string& robot_path);
// The same from a policy file already read (`name`: its path, for messages).
Controller PolicyController(Policy policy, const std::string& name, const RobotParams& robot);
Controller LoadAnalyticController(const std::string& gains_path, const std::string& robot_path);

}  // namespace serl
