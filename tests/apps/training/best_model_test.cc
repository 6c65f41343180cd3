// Which saved model the test protocol keeps (TrainingLoopConfig::best_model).
#include <catch2/catch.hpp>

#include "serl/training/model_tests.h"

namespace serl {
namespace {

TestReport Report(double success, double median_steps, double reversals) {
  TestReport report;
  report.success_rate = success;
  report.median_steps_success = median_steps;
  report.steering_reversals_per_episode = reversals;
  return report;
}

}  // namespace

TEST_CASE("the earliest rule keeps the first of the most successful models", "[training]") {
  const std::vector<TestReport> reports = {Report(0.9, 50, 1), Report(1.0, 62, 9),
                                           Report(1.0, 58, 2), Report(0.99, 40, 0)};
  CHECK(BestReport(reports, BestModelRule::kEarliest) == 1);
}

TEST_CASE("the fastest rule keeps the fastest of the most successful, then the steadiest",
          "[training]") {
  // A faster model that misses a goal loses to a slower one that misses none.
  CHECK(BestReport({Report(1.0, 62, 9), Report(0.995, 55, 1), Report(1.0, 60, 12)},
                   BestModelRule::kFastest) == 2);
  // Equal times: the fewer steering reversals; equal in both: the earliest.
  CHECK(BestReport({Report(1.0, 60, 12), Report(1.0, 60, 7), Report(1.0, 60, 7)},
                   BestModelRule::kFastest) == 1);
  CHECK(BestReport({Report(1.0, 61, 3)}, BestModelRule::kFastest) == 0);
}

TEST_CASE("the console's test table marks the model the rule keeps, with its time and reversals",
          "[training]") {
  const std::vector<SavedModel> models = {{"10", "0", "level0", "models/a.policy"},
                                          {"20", "1", "level1", "models/b.policy"}};
  const std::vector<TestReport> reports = {Report(1.0, 62, 2.25), Report(1.0, 60, 14.5)};
  const std::string earliest =
      TestsTableText(models, reports, BestReport(reports, BestModelRule::kEarliest), 0.05);
  const std::string fastest =
      TestsTableText(models, reports, BestReport(reports, BestModelRule::kFastest), 0.05);
  CHECK_THAT(earliest, Catch::Contains("models/a.policy") && Catch::Contains("3.100 s") &&
                           Catch::Contains("2.2 rev  <- best.model"));
  CHECK_THAT(fastest, Catch::Contains("3.000 s   14.5 rev  <- best.model"));
  CHECK_THAT(fastest, !Catch::Contains("2.2 rev  <- best.model"));
}

}  // namespace serl
