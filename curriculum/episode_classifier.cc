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

constexpr EnumNames<SeriousFailureRule, 3> kRuleNames{
    {{SeriousFailureRule::kWorstComponent, "worst_component"},
     {SeriousFailureRule::kBothComponents, "both_components"},
     {SeriousFailureRule::kFartherThanStart, "farther_than_start"}}};

bool IsSeriousFailure(const EpisodeDistances& d, const ClassifierConfig& config) {
  const double threshold = 1.0 - config.serious_failure_margin;
  switch (config.serious_failure_rule) {
    case SeriousFailureRule::kWorstComponent:
      return NormalizedFinalDistance(d, config) >= threshold;
    case SeriousFailureRule::kBothComponents: {
      const NormalizedDistances n = NormalizedFinalDistances(d, config);
      return std::min(n.linear, n.angular) >= threshold;
    }
    case SeriousFailureRule::kFartherThanStart: {
      const double final = std::max(d.final_linear_m / config.success_distance_m,
                                    d.final_angular_rad / config.success_angle_rad);
      const double initial = std::max({d.initial_linear_m / config.success_distance_m,
                                       d.initial_angular_rad / config.success_angle_rad, 1.0});
      return final >= threshold * initial;
    }
  }
  return false;
}

}  // namespace

std::string_view ToString(EpisodeLabel label) { return NameOf(kLabelNames, label); }
std::string_view ToString(SeriousFailureRule rule) { return NameOf(kRuleNames, rule); }
bool Parse(std::string_view name, SeriousFailureRule* rule) {
  return ValueOf(kRuleNames, name, rule);
}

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
  if (IsSeriousFailure(d, config)) return EpisodeLabel::kSeriousFailure;
  return EpisodeLabel::kFailure;
}

}  // namespace serl
