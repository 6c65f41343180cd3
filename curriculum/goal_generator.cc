#include "serl/curriculum/goal_generator.h"

#include <algorithm>
#include <boost/math/distributions/skew_normal.hpp>
#include <cmath>

#include "serl/base/enum_names.h"
#include "serl/base/uniform_random.h"
#include "serl/base/validate.h"
#include "serl/kinematics/angle.h"

namespace serl {
namespace {

constexpr EnumNames<EvaluationGoals, 2> kEvaluationGoalNames{
    {{EvaluationGoals::kUniform, "uniform"}, {EvaluationGoals::kLevelsReached, "levels_reached"}}};

}  // namespace

std::string_view ToString(EvaluationGoals goals) { return NameOf(kEvaluationGoalNames, goals); }
bool Parse(std::string_view name, EvaluationGoals* goals) {
  return ValueOf(kEvaluationGoalNames, name, goals);
}

bool GoalGeneratorConfig::Validate(std::string* error) const {
  return CheckPositive(error, "initial_distance_m", initial_distance_m) &&
         CheckNonNegative(error, "distance_step_m", distance_step_m) &&
         CheckPositive(error, "initial_angle_rad", initial_angle_rad) &&
         CheckNonNegative(error, "angle_step_rad", angle_step_rad) &&
         CheckInRange(error, "max_goal_distance_m", max_goal_distance_m, initial_distance_m, 1e3) &&
         CheckInRange(error, "skew_shape", skew_shape, -50.0, 0.0) &&
         CheckInRange(error, "spread_fraction", spread_fraction, 1e-3, 2.0);
}

GoalGenerator::GoalGenerator(const GoalGeneratorConfig& config) : config_(config) {}

double GoalGenerator::MeanDistance(int level) const {
  return std::min(config_.initial_distance_m + level * config_.distance_step_m,
                  config_.max_goal_distance_m);
}

double GoalGenerator::MeanAngle(int level) const {
  return std::min(config_.initial_angle_rad + level * config_.angle_step_rad, kPi);
}

int GoalGenerator::TopLevel() const {
  int level = 0;
  while (level < 10000 &&
         (MeanDistance(level) < config_.max_goal_distance_m || MeanAngle(level) < kPi))
    ++level;
  return level;
}

double GoalGenerator::SkewedMagnitude(double mean, double cap, std::mt19937_64& rng) const {
  // Skew normal (ξ, ω, α): mean = ξ + ω δ √(2/π), δ = α / √(1 + α²); place ξ so the mean is
  // the level's. Drawn by inverting Boost's CDF at a uniform variate: one draw per goal.
  const double omega = config_.spread_fraction * mean;
  const double alpha = config_.skew_shape;
  const double delta = alpha / std::sqrt(1.0 + alpha * alpha);
  const double xi = mean - omega * delta * std::sqrt(2.0 / kPi);
  const boost::math::skew_normal_distribution<double> distribution(xi, omega, alpha);
  const double u = std::clamp(UniformIn(rng, 0.0, 1.0), 1e-12, 1.0 - 1e-12);
  return std::clamp(boost::math::quantile(distribution, u), 0.0, cap);
}

Pose2 GoalGenerator::TrainingGoal(int level, std::mt19937_64& rng) const {
  double distance, heading;
  if (config_.difficulty_manager) {
    distance = SkewedMagnitude(MeanDistance(level), config_.max_goal_distance_m, rng);
    heading = SkewedMagnitude(MeanAngle(level), kPi, rng);
    if (UniformIn(rng, 0.0, 1.0) < 0.5) heading = -heading;
  } else {
    distance = UniformIn(rng, 0.0, config_.max_goal_distance_m);
    heading = UniformIn(rng, -kPi, kPi);
  }
  const double direction = UniformIn(rng, -kPi, kPi);
  return {distance * std::cos(direction), distance * std::sin(direction), WrapAngle(heading)};
}

Pose2 GoalGenerator::EvaluationGoal(int level, std::mt19937_64& rng) const {
  if (config_.difficulty_manager && config_.evaluation == EvaluationGoals::kLevelsReached) {
    const int reached = std::min(level, static_cast<int>(UniformIn(rng, 0.0, level + 1.0)));
    return TrainingGoal(reached, rng);
  }
  const double max_distance =
      config_.difficulty_manager ? MeanDistance(level) : config_.max_goal_distance_m;
  const double max_angle = config_.difficulty_manager ? MeanAngle(level) : kPi;
  const double distance = UniformIn(rng, 0.0, max_distance);
  const double heading = UniformIn(rng, -max_angle, max_angle);
  const double direction = UniformIn(rng, -kPi, kPi);
  return {distance * std::cos(direction), distance * std::sin(direction), WrapAngle(heading)};
}

}  // namespace serl
