#pragma once

#include <string>
#include <string_view>

namespace serl {

// Helpers for the Validate(std::string* error) methods of config structs: each returns true when
// the value is acceptable, else writes "<key>: expected <what>, got <value>" to *error.
bool ValidationFailure(std::string* error, std::string_view key, std::string_view expected,
                       double value);
bool CheckPositive(std::string* error, std::string_view key, double value);
bool CheckNonNegative(std::string* error, std::string_view key, double value);
bool CheckInRange(std::string* error, std::string_view key, double value, double lo, double hi);

}  // namespace serl
