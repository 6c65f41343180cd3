#include "serl/training/time_split.h"

#include <cstdio>
#include <numeric>

namespace serl {

void TimeSplit::Lap(Phase phase) {
  switch (phase) {
    case UpdatePhases::kCritic:
      return Lap(Part::kCritic);
    case UpdatePhases::kActor:
      return Lap(Part::kActor);
    case UpdatePhases::kOptimizer:
      return Lap(Part::kOptimizer);
  }
}

double TimeSplit::total_seconds() const {
  return std::accumulate(seconds_.begin(), seconds_.end(), 0.0);
}

std::string TimeSplit::Percentages() const {
  const double total = total_seconds();
  std::string line;
  for (int p = 0; p < kPartCount; ++p) {
    char part[64];
    std::snprintf(part, sizeof part, "%s%s=%.1f%%", p == 0 ? "" : " ", Name(Part(p)),
                  total > 0 ? 100.0 * seconds_[p] / total : 0.0);
    line += part;
  }
  return line;
}

const char* TimeSplit::Name(Part part) {
  constexpr const char* kNames[kPartCount] = {"environment", "acting",      "replay",
                                              "critic",      "actor",       "optimizer",
                                              "logging",     "evaluations", "test_protocol"};
  return kNames[part];
}

}  // namespace serl
