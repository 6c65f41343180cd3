#include "serl/io/sim_kind.h"

#include "serl/io/config_error.h"

namespace serl {

SimKind ParseSimKind(const std::string& name) {
  if (name == "ode") return SimKind::kOde;
  if (name == "kinematic") return SimKind::kKinematic;
  throw ConfigError("--sim: expected 'ode' or 'kinematic', got '" + name + "'");
}

}  // namespace serl
