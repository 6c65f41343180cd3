#pragma once

#include <string>

#include "serl/dynamics/simulator_factory.h"

namespace serl {

// "ode" or "kinematic"; throws ConfigError otherwise.
SimKind ParseSimKind(const std::string& name);

}  // namespace serl
