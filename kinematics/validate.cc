#include "serl/kinematics/validate.h"

#include <cmath>
#include <sstream>

namespace serl {

bool ValidationFailure(std::string* error, std::string_view key, std::string_view expected,
                       double value) {
  if (error != nullptr) {
    std::ostringstream out;
    out << key << ": expected " << expected << ", got " << value;
    *error = out.str();
  }
  return false;
}

bool CheckPositive(std::string* error, std::string_view key, double value) {
  if (std::isfinite(value) && value > 0.0) return true;
  return ValidationFailure(error, key, "a positive finite number", value);
}

bool CheckNonNegative(std::string* error, std::string_view key, double value) {
  if (std::isfinite(value) && value >= 0.0) return true;
  return ValidationFailure(error, key, "a finite number >= 0", value);
}

bool CheckInRange(std::string* error, std::string_view key, double value, double lo, double hi) {
  if (std::isfinite(value) && value >= lo && value <= hi) return true;
  std::ostringstream expected;
  expected << "a number in [" << lo << ", " << hi << "]";
  return ValidationFailure(error, key, expected.str(), value);
}

}  // namespace serl
