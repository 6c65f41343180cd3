// The deploy targets of serl commission as the calibrated model sees them: when a first run is
// followed by a second, and which of two candidates ships.
#include "serl/cli/commission_targets.h"

#include <catch2/catch.hpp>

namespace serl {

TEST_CASE("a candidate misses the targets in the model below 99%, above 16 reversals or 1.12x",
          "[apps][commission]") {
  const InModelFigures at_them{kModelSuccessTarget, kModelReversalTarget, kModelTimeRatioTarget};
  CHECK(ShortfallInModel(at_them) == Approx(1.0));
  CHECK_FALSE(MissesTargetsInModel(at_them));
  CHECK_FALSE(MissesTargetsInModel({1.0, 12.0, 1.05}));
  // Any one target missed, however near, asks for a second run.
  CHECK(MissesTargetsInModel({0.985, 12.0, 1.05}));
  CHECK(MissesTargetsInModel({1.0, 16.5, 1.05}));
  CHECK(MissesTargetsInModel({1.0, 12.0, 1.125}));
  // The shortfall is the larger of the two ratios.
  CHECK(ShortfallInModel({1.0, 24.0, 1.12}) == Approx(1.5));
  CHECK(ShortfallInModel({1.0, 8.0, 1.68}) == Approx(1.5));
}

TEST_CASE("of two candidates the more successful in the model ships, then the nearer the targets",
          "[apps][commission]") {
  const InModelFigures smooth{0.995, 10.0, 1.05}, rough{1.0, 30.0, 1.30};
  CHECK(BetterInModel(rough, smooth));
  CHECK_FALSE(BetterInModel(smooth, rough));
  // As successful: the nearer the targets, by the larger ratio (14/16 against 1.20/1.12).
  const InModelFigures fast{1.0, 14.0, 1.05}, slow{1.0, 12.0, 1.20};
  CHECK(BetterInModel(fast, slow));
  CHECK_FALSE(BetterInModel(slow, fast));
  CHECK_FALSE(BetterInModel(fast, fast));  // a tie keeps the first run's
}

}  // namespace serl
