#pragma once

#include <random>
#include <string>
#include <string_view>

#include "serl/kinematics/pose2.h"

namespace serl {

// How the evaluation draws its goals, "uniformly in the range of distances reached so far"
// (paper §III-A; docs/paper.md "Readings").
enum class EvaluationGoals {
  kUniform,        // distance uniform in [0, D_l], heading offset uniform in [−A_l, A_l]
  kLevelsReached,  // a level k uniform in {0, …, l}, then a training goal of level k
};
std::string_view ToString(EvaluationGoals goals);
// False if `name` is not one of the ToString values.
bool Parse(std::string_view name, EvaluationGoals* goals);

// The Goal Generator of paper §III-A with Table I's numbers.
struct GoalGeneratorConfig {
  bool difficulty_manager{true};    // false: goals uniform over the whole training range
  double initial_distance_m{0.6};   // Table I: Init. Dist.
  double distance_step_m{0.4};      // Table I: Step Dist.
  double initial_angle_rad{0.75};   // Table I: Init. Ang. Dist.
  double angle_step_rad{0.6};       // Table I: Step Ang. Dist.
  double max_goal_distance_m{4.0};  // Table I: Max Goal Dist.
  // Shape α < 0 of the skew-normal distributions (negative skew: most goals near the level's
  // top, a left tail of easier ones), and their scale ω as a fraction of the level's mean.
  double skew_shape{-5.0};
  double spread_fraction{0.5};
  EvaluationGoals evaluation{EvaluationGoals::kUniform};

  bool Validate(std::string* error) const;
};

// Level l (from 0) has mean goal distance D_l = min(d0 + l·Δd, d_max) and mean heading offset
// A_l = min(a0 + l·Δa, π); each is drawn from a skew-normal distribution with that mean and
// capped to [0, d_max] resp. [0, π]; the direction of the goal and the sign of the heading
// offset are uniform. Without the Difficulty Manager: distance uniform in [0, d_max], heading
// uniform in [−π, π).
class GoalGenerator {
 public:
  explicit GoalGenerator(const GoalGeneratorConfig& config);

  Pose2 TrainingGoal(int level, std::mt19937_64& rng) const;
  // An evaluation goal at level l as config.evaluation says; without the Difficulty Manager
  // uniform over the whole training range.
  Pose2 EvaluationGoal(int level, std::mt19937_64& rng) const;

  double MeanDistance(int level) const;
  double MeanAngle(int level) const;
  // L: the first level whose two means both reach their caps.
  int TopLevel() const;
  const GoalGeneratorConfig& config() const { return config_; }

 private:
  // A skew-normal draw with mean `mean`, capped to [0, cap].
  double SkewedMagnitude(double mean, double cap, std::mt19937_64& rng) const;

  GoalGeneratorConfig config_;
};

}  // namespace serl
