#include "serl/curriculum/episode_classifier.h"

#include <catch2/catch.hpp>

namespace serl {
namespace {

EpisodeDistances D(double lin0, double ang0, double lin, double ang) {
  return {lin0, ang0, lin, ang};
}

TEST_CASE("Classifier boundaries follow eq. (2)", "[curriculum]") {
  ClassifierConfig c;  // ε_lin = ε_ang = 0.05, ε = 0.05; the ∞-norm reading
  c.serious_failure_rule = SeriousFailureRule::kWorstComponent;
  // S: both distances under their tolerances, however far the goal was.
  CHECK(Classify(D(2.0, 1.0, 0.049, 0.049), c) == EpisodeLabel::kSuccess);
  CHECK(Classify(D(2.0, 1.0, 0.05, 0.01), c) == EpisodeLabel::kFailure);  // at ε_lin: not inside
  CHECK(Classify(D(2.0, 1.0, 0.01, 0.05), c) == EpisodeLabel::kFailure);
  // SF: the larger normalized distance at or above 1 − ε = 0.95.
  CHECK(Classify(D(2.0, 1.0, 1.9, 0.1), c) == EpisodeLabel::kSeriousFailure);   // 0.95
  CHECK(Classify(D(2.0, 1.0, 1.89, 0.1), c) == EpisodeLabel::kFailure);         // 0.945
  CHECK(Classify(D(2.0, 1.0, 0.1, 0.96), c) == EpisodeLabel::kSeriousFailure);  // angle decides
  CHECK(Classify(D(2.0, 1.0, 3.0, 0.0), c) == EpisodeLabel::kSeriousFailure);   // went away
  // A goal that starts on the robot is normalized by the tolerance, not by ~0.
  CHECK(NormalizedFinalDistance(D(0.0, 0.5, 0.06, 0.1), c) == Approx(1.2));
  CHECK(Classify(D(0.0, 0.5, 0.1, 0.1), c) == EpisodeLabel::kSeriousFailure);  // 0.1/0.05 = 2
  // A distance that ends inside its tolerance is done: it cannot make a serious failure.
  CHECK(NormalizedFinalDistance(D(1.0, 0.01, 0.5, 0.048), c) == Approx(0.5));
  CHECK(Classify(D(1.0, 0.01, 0.5, 0.048), c) == EpisodeLabel::kFailure);
  CHECK(Classify(D(0.01, 1.0, 0.049, 0.98), c) == EpisodeLabel::kSeriousFailure);
  CHECK(ToString(EpisodeLabel::kSeriousFailure) == "SF");
}

TEST_CASE("The default SF reading is both_components", "[curriculum]") {
  CHECK(ClassifierConfig{}.serious_failure_rule == SeriousFailureRule::kBothComponents);
}

TEST_CASE("Per-component normalized distances are those the label reads", "[curriculum]") {
  const ClassifierConfig c;
  const NormalizedDistances n = NormalizedFinalDistances(D(2.0, 0.01, 0.5, 0.048), c);
  CHECK(n.linear == Approx(0.25));
  CHECK(n.angular == 0.0);  // ended inside its tolerance
  const NormalizedDistances far = NormalizedFinalDistances(D(0.02, 0.4, 0.06, 0.2), c);
  CHECK(far.linear == Approx(0.06 / 0.05));  // floored at the tolerance
  CHECK(far.angular == Approx(0.5));
  CHECK(NormalizedFinalDistance(D(0.02, 0.4, 0.06, 0.2), c) == Approx(far.linear));
}

TEST_CASE("The three readings of eq. (2)'s SF differ where the paper's words allow",
          "[curriculum]") {
  ClassifierConfig worst, both, farther;
  worst.serious_failure_rule = SeriousFailureRule::kWorstComponent;
  both.serious_failure_rule = SeriousFailureRule::kBothComponents;
  farther.serious_failure_rule = SeriousFailureRule::kFartherThanStart;
  // The case of the evaluations: 2 m closed to 0.5 m, but a heading that started 0.02 rad off
  // ended 0.06 rad off. Only the worst-component reading calls it serious.
  const EpisodeDistances heading_drift = D(2.0, 0.02, 0.5, 0.06);
  CHECK(Classify(heading_drift, worst) == EpisodeLabel::kSeriousFailure);
  CHECK(Classify(heading_drift, both) == EpisodeLabel::kFailure);
  CHECK(Classify(heading_drift, farther) == EpisodeLabel::kFailure);
  // Both distances grew: serious in every reading.
  for (const ClassifierConfig& c : {worst, both, farther})
    CHECK(Classify(D(1.0, 0.5, 1.2, 0.6), c) == EpisodeLabel::kSeriousFailure);
  // The pose as a whole (over the tolerances) ended farther than it started: the heading error
  // grew from 0.3 to 1.0 rad (20 tolerances) while 0.5 m (10 tolerances) closed to 0.4 m.
  const EpisodeDistances turned_away = D(0.5, 0.3, 0.4, 1.0);
  CHECK(Classify(turned_away, farther) == EpisodeLabel::kSeriousFailure);
  CHECK(Classify(turned_away, both) == EpisodeLabel::kFailure);
  // ε applies to the whole: above 0.95 of the start's 40 tolerances is serious, under is not.
  CHECK(Classify(D(2.0, 0.0, 1.91, 0.0), farther) == EpisodeLabel::kSeriousFailure);
  CHECK(Classify(D(2.0, 0.0, 1.89, 0.0), farther) == EpisodeLabel::kFailure);
  // A goal that starts inside the goal set counts from its tolerance, as in the others.
  CHECK(Classify(D(0.01, 0.01, 0.06, 0.0), farther) == EpisodeLabel::kSeriousFailure);
  SeriousFailureRule parsed;
  CHECK(Parse("farther_than_start", &parsed));
  CHECK(parsed == SeriousFailureRule::kFartherThanStart);
  CHECK(ToString(SeriousFailureRule::kBothComponents) == "both_components");
  CHECK_FALSE(Parse("any", &parsed));
}

}  // namespace
}  // namespace serl
