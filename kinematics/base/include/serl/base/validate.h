#pragma once

#include <cmath>
#include <sstream>
#include <string>
#include <string_view>

namespace serl {

// Helpers for the Validate(std::string* error) methods of config structs: each returns true when
// the value is acceptable, else writes "<key>: expected <what>, got <value>" to *error.
inline bool ValidationFailure(std::string* error, std::string_view key, std::string_view expected,
                              double value) {
  if (error != nullptr) {
    std::ostringstream out;
    out << key << ": expected " << expected << ", got " << value;
    *error = out.str();
  }
  return false;
}

inline bool CheckPositive(std::string* error, std::string_view key, double value) {
  if (std::isfinite(value) && value > 0.0) return true;
  return ValidationFailure(error, key, "a positive finite number", value);
}

inline bool CheckNonNegative(std::string* error, std::string_view key, double value) {
  if (std::isfinite(value) && value >= 0.0) return true;
  return ValidationFailure(error, key, "a finite number >= 0", value);
}

inline bool CheckInRange(std::string* error, std::string_view key, double value, double lo,
                         double hi) {
  if (std::isfinite(value) && value >= lo && value <= hi) return true;
  std::ostringstream expected;
  expected << "a number in [" << lo << ", " << hi << "]";
  return ValidationFailure(error, key, expected.str(), value);
}

}  // namespace serl
