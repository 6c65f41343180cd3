#pragma once

#include <string>
#include <string_view>

namespace serl {

// Paper eq. (2): how an episode ended.
enum class EpisodeLabel {
  kSuccess,         // S: inside the goal set S_g
  kFailure,         // F: distances reduced, but not into the goal set
  kSeriousFailure,  // SF: no closer (normalized) than where it started, up to ε
};

std::string_view ToString(EpisodeLabel label);  // "S", "F", "SF"

// Readings of eq. (2)'s SF, "the final distances are greater than the initial ones"
// (docs/paper.md "Readings": both_components, the words' reading, is the default; measured
// there against the others), with f(d) of NormalizedFinalDistances:
enum class SeriousFailureRule {
  kWorstComponent,  // ‖f(d)‖∞ ≥ 1 − ε: either distance ended no closer than it started
  kBothComponents,  // both components of f(d) ≥ 1 − ε: both ended no closer
  kFartherThanStart,  // ‖d_T / tol‖∞ ≥ (1 − ε) · max(‖d_0 / tol‖∞, 1): the pose as a whole
                      // (each distance over its tolerance) ended no closer to the goal set
};
std::string_view ToString(SeriousFailureRule rule);
// False if `name` is not one of the ToString values.
bool Parse(std::string_view name, SeriousFailureRule* rule);

struct ClassifierConfig {
  double success_distance_m{0.05};  // ε_lin, as the environment's
  double success_angle_rad{0.05};   // ε_ang
  // ε of eq. (2): the margin under "no closer than it started".
  double serious_failure_margin{0.05};
  SeriousFailureRule serious_failure_rule{SeriousFailureRule::kBothComponents};

  bool Validate(std::string* error) const;
};

// Distances at the start and at the end of an episode.
struct EpisodeDistances {
  double initial_linear_m{0.0};
  double initial_angular_rad{0.0};
  double final_linear_m{0.0};
  double final_angular_rad{0.0};
};

// f(d) of eq. (2), per component: the final distance normalized by max(initial distance,
// tolerance) (NormalizedDistance), where a distance that ended inside its tolerance counts 0.
// Ignoring satisfied distances keeps a heading that started at 0.01 rad and ended at 0.048 rad
// (inside its 0.05 rad tolerance) from making a serious failure of an episode that only has
// the position left to do.
struct NormalizedDistances {
  double linear{0.0};
  double angular{0.0};
};
NormalizedDistances NormalizedFinalDistances(const EpisodeDistances& d,
                                             const ClassifierConfig& config);
// Its ‖·‖∞, the larger of the two.
double NormalizedFinalDistance(const EpisodeDistances& d, const ClassifierConfig& config);

EpisodeLabel Classify(const EpisodeDistances& d, const ClassifierConfig& config);

}  // namespace serl
