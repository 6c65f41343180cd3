#pragma once

#include <algorithm>

namespace serl {

// A distance to the goal over its episode's scale, max(initial distance, tolerance): the
// observation's first two values and eq. (2)'s f(d) both read distances this way. The floor
// at the tolerance keeps goals that start (almost) on the robot finite.
inline double NormalizedDistance(double distance, double initial, double tolerance) {
  return distance / std::max(initial, tolerance);
}

}  // namespace serl
