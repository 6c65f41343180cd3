#pragma once

#include <string>

#include "serl/kinematics/robot_params.h"

namespace serl {

// Robot files (data/robots/*.yaml; format in docs/file-formats.md "Robot files"). Every key is
// required, none may be unknown, and the values must pass RobotParams::Validate. Errors are
// ConfigErrors naming file, line and key.
RobotParams LoadRobotFile(const std::string& path);
RobotParams ParseRobotFile(const std::string& text, const std::string& name);

// The YAML text of a robot file, round-trip exact (values printed with 17 significant digits).
std::string RobotFileText(const RobotParams& robot);

}  // namespace serl
