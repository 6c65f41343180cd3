#include "serl/curriculum/goal_generator.h"

#include <catch2/catch.hpp>

namespace serl {
namespace {

struct Moments {
  double mean, skewness, min, max;
};

Moments Of(const std::vector<double>& x) {
  double mean = 0, m2 = 0, m3 = 0;
  for (double v : x) mean += v;
  mean /= x.size();
  for (double v : x) {
    m2 += (v - mean) * (v - mean);
    m3 += (v - mean) * (v - mean) * (v - mean);
  }
  m2 /= x.size();
  m3 /= x.size();
  return {mean, m3 / std::pow(m2, 1.5), *std::min_element(x.begin(), x.end()),
          *std::max_element(x.begin(), x.end())};
}

TEST_CASE("Goal distances per level: mean as Table I, negative skew, easy tail, capped",
          "[curriculum]") {
  const GoalGenerator generator{GoalGeneratorConfig{}};
  CHECK(generator.TopLevel() == 9);
  std::mt19937_64 rng(1);
  for (int level = 0; level <= 9; ++level) {
    std::vector<double> distances, headings;
    for (int k = 0; k < 20000; ++k) {
      const Pose2 g = generator.TrainingGoal(level, rng);
      distances.push_back(std::hypot(g.x_m, g.y_m));
      headings.push_back(std::abs(g.theta_rad));
    }
    const Moments d = Of(distances), a = Of(headings);
    INFO("level " << level << ": distance mean " << d.mean << " skew " << d.skewness
                  << ", heading mean " << a.mean << " skew " << a.skewness);
    CHECK(d.max <= 4.0);
    CHECK(a.max <= kPi);
    CHECK(d.min >= 0.0);
    // Levels where the cap does not bite keep the scheduled mean and a negative skew.
    if (generator.MeanDistance(level) <= 2.2) {
      CHECK(d.mean == Approx(0.6 + 0.4 * level).epsilon(0.02));
      CHECK(d.skewness < -0.5);
    }
    if (generator.MeanAngle(level) <= 1.4) {
      CHECK(a.mean == Approx(0.75 + 0.6 * level).epsilon(0.02));
      CHECK(a.skewness < -0.5);
    }
    if (level == 5) {
      // The left tail keeps goals of the first level's mean distance.
      const double easy =
          std::count_if(distances.begin(), distances.end(), [](double x) { return x < 0.6; }) /
          20000.0;
      CHECK(easy > 0.005);
    }
  }
}

TEST_CASE("Evaluation goals are uniform up to the level's means", "[curriculum]") {
  const GoalGenerator generator{GoalGeneratorConfig{}};
  std::mt19937_64 rng(2);
  double max_d = 0, sum_d = 0, max_a = 0;
  for (int k = 0; k < 10000; ++k) {
    const Pose2 g = generator.EvaluationGoal(2, rng);
    const double d = std::hypot(g.x_m, g.y_m);
    max_d = std::max(max_d, d);
    sum_d += d;
    max_a = std::max(max_a, std::abs(g.theta_rad));
  }
  CHECK(max_d <= 1.4);
  CHECK(max_d > 1.39);
  CHECK(sum_d / 10000 == Approx(0.7).epsilon(0.02));
  CHECK(max_a <= 1.95);
}

TEST_CASE("Without the Difficulty Manager goals cover the whole training range", "[curriculum]") {
  GoalGeneratorConfig config;
  config.difficulty_manager = false;
  const GoalGenerator generator{config};
  std::mt19937_64 rng(3);
  double sum_d = 0, max_d = 0;
  for (int k = 0; k < 10000; ++k) {
    const Pose2 g = generator.TrainingGoal(0, rng);  // the level is ignored
    sum_d += std::hypot(g.x_m, g.y_m);
    max_d = std::max(max_d, std::hypot(g.x_m, g.y_m));
  }
  CHECK(sum_d / 10000 == Approx(2.0).epsilon(0.02));
  CHECK(max_d <= 4.0);
}

TEST_CASE("Evaluation goals from the levels reached mix every level's training goals",
          "[curriculum]") {
  GoalGeneratorConfig config;
  config.evaluation = EvaluationGoals::kLevelsReached;
  const GoalGenerator generator(config);
  std::mt19937_64 rng(5);
  // At level 0 they are level 0's training goals, after the one draw that picks the level.
  std::mt19937_64 same(9), other(9);
  for (int k = 0; k < 50; ++k) {
    const Pose2 a = generator.EvaluationGoal(0, same);
    (void)other();
    const Pose2 b = generator.TrainingGoal(0, other);
    REQUIRE(a.x_m == b.x_m);
    REQUIRE(a.theta_rad == b.theta_rad);
  }
  // At level 4 the mean distance is the mean of levels 0-4's means (0.6 ... 2.2 m: 1.4 m),
  // not level 4's, and the far tail reaches past level 0's goals.
  std::vector<double> distance;
  for (int k = 0; k < 20000; ++k) {
    const Pose2 g = generator.EvaluationGoal(4, rng);
    distance.push_back(std::hypot(g.x_m, g.y_m));
  }
  const Moments m = Of(distance);
  CHECK(m.mean == Approx(1.4).margin(0.05));
  CHECK(m.max > 2.0);
  CHECK(m.max <= config.max_goal_distance_m);
  CHECK(ToString(EvaluationGoals::kLevelsReached) == "levels_reached");
  EvaluationGoals parsed = EvaluationGoals::kLevelsReached;
  CHECK(Parse("uniform", &parsed));
  CHECK(parsed == EvaluationGoals::kUniform);
  CHECK_FALSE(Parse("gaussian", &parsed));
}

}  // namespace
}  // namespace serl
