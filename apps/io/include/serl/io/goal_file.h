#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "serl/kinematics/pose2.h"

namespace serl {

// A goal is plausible when it lies within this of the start (the robot covers ~20 m in an
// episode) and its heading within ±this (a larger one is degrees or garbage, and wraps to
// noise once it reaches ~1e16).
inline constexpr double kMaxGoalDistance_m = 1000.0;
inline constexpr double kMaxGoalHeading_rad = 100.0;
// Empty when `goal` is plausible, else what is wrong with it ("x = 1e+06 m is more than ...").
std::string GoalProblem(const Pose2& goal);

// Goal files: CSV with the header "x,y,theta" (m, m, rad) and one goal per line, each
// plausible (GoalProblem); errors name the file and line.
std::vector<Pose2> LoadGoalFile(const std::string& path);
std::vector<Pose2> ParseGoalFile(const std::string& text, const std::string& name);
std::string GoalFileText(const std::vector<Pose2>& goals);

// The test protocol's goal set (paper §IV): x and y uniform in [−range/2, range/2], heading
// uniform in [−π, π), from `seed`.
std::vector<Pose2> MakeTestGoals(std::uint64_t seed, int count, double range_m = 6.0);

}  // namespace serl
