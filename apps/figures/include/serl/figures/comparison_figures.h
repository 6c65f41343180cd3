#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "serl/evaluation/comparison.h"

namespace serl {

// The pages of serl compare, as a gnuplot script (its data files go into out/data): ccdf.png
// (final distances of the first scenario), trajectories.png (the first `plot_goals` goals,
// every controller, first scenario, on equal axes with `robot`'s outline) and success.png (success
// per scenario and controller). `rows` holds, controller by controller, one row per scenario.
std::string ComparisonFigures(const std::vector<ComparisonRow>& rows,
                              const std::vector<std::string>& names,
                              const std::vector<std::string>& scenarios,
                              const std::vector<Pose2>& goals, int plot_goals,
                              const RobotParams& robot, const std::filesystem::path& out);

}  // namespace serl
