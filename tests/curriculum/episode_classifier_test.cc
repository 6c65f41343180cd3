#include "serl/curriculum/episode_classifier.h"

#include <catch2/catch.hpp>

namespace serl {
namespace {

EpisodeDistances D(double lin0, double ang0, double lin, double ang) {
  return {lin0, ang0, lin, ang};
}

TEST_CASE("Classifier boundaries follow eq. (2)", "[curriculum]") {
  const ClassifierConfig c;  // ε_lin = ε_ang = 0.05, ε = 0.05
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

}  // namespace
}  // namespace serl
