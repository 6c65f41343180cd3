#pragma once

#include <stdexcept>
#include <string>

namespace serl {

// A file the user handed us is malformed. The message names the file, the line when known, the
// key, and what was expected: "robot.yaml:7: wheels.fl.radius_m: expected a positive ...".
class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace serl
