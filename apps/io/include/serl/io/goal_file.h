#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "serl/kinematics/pose2.h"

namespace serl {

// Goal files: CSV with the header "x,y,theta" (m, m, rad) and one goal per line.
std::vector<Pose2> LoadGoalFile(const std::string& path);
std::vector<Pose2> ParseGoalFile(const std::string& text, const std::string& name);
std::string GoalFileText(const std::vector<Pose2>& goals);

// The test protocol's goal set (paper §IV): x and y uniform in [−range/2, range/2], heading
// uniform in [−π, π), from `seed`.
std::vector<Pose2> MakeTestGoals(std::uint64_t seed, int count, double range_m = 6.0);

}  // namespace serl
