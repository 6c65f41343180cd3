#include "serl/curriculum/episode_classifier.h"

#include <algorithm>

#include "serl/base/enum_names.h"
#include "serl/base/validate.h"
#include "serl/kinematics/normalized_distance.h"

namespace serl {

namespace {

constexpr EnumNames<EpisodeLabel, 3> kLabelNames{{{EpisodeLabel::kSuccess, "S"},
                                                  {EpisodeLabel::kFailure, "F"},
                                                  {EpisodeLabel::kSeriousFailure, "SF"}}};

}  // namespace

std::string_view ToString(EpisodeLabel label) { return NameOf(kLabelNames, label); }

bool ClassifierConfig::Validate(std::string* error) const {
  return CheckPositive(error, "success_distance_m", success_distance_m) &&
         CheckPositive(error, "success_angle_rad", success_angle_rad) &&
         CheckInRange(error, "serious_failure_margin", serious_failure_margin, 0.0, 0.5);
}

NormalizedDistances NormalizedFinalDistances(const EpisodeDistances& d,
                                             const ClassifierConfig& config) {
  const auto normalized = [](double final, double initial, double tolerance) {
    return final < tolerance ? 0.0 : NormalizedDistance(final, initial, tolerance);
  };
  return {normalized(d.final_linear_m, d.initial_linear_m, config.success_distance_m),
          normalized(d.final_angular_rad, d.initial_angular_rad, config.success_angle_rad)};
}

double NormalizedFinalDistance(const EpisodeDistances& d, const ClassifierConfig& config) {
  const NormalizedDistances n = NormalizedFinalDistances(d, config);
  return std::max(n.linear, n.angular);
}

EpisodeLabel Classify(const EpisodeDistances& d, const ClassifierConfig& config) {
  // S is the goal set of §II-C (both distances under their tolerances), as the environment
  // terminates on it.
  if (d.final_linear_m < config.success_distance_m &&
      d.final_angular_rad < config.success_angle_rad)
    return EpisodeLabel::kSuccess;
  if (NormalizedFinalDistance(d, config) >= 1.0 - config.serious_failure_margin)
    return EpisodeLabel::kSeriousFailure;
  return EpisodeLabel::kFailure;
}

}  // namespace serl
