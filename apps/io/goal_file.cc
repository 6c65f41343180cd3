#include "serl/io/goal_file.h"

#include <cmath>
#include <iomanip>
#include <random>
#include <sstream>

#include "serl/base/uniform_random.h"
#include "serl/io/atomic_file.h"
#include "serl/io/config_error.h"
#include "serl/kinematics/angle.h"

namespace serl {

std::string GoalProblem(const Pose2& goal) {
  std::ostringstream problem;
  if (!std::isfinite(goal.x_m) || !std::isfinite(goal.y_m) || !std::isfinite(goal.theta_rad))
    problem << "expected finite numbers x, y, theta";
  else if (std::abs(goal.x_m) > kMaxGoalDistance_m || std::abs(goal.y_m) > kMaxGoalDistance_m)
    problem << "the goal (" << goal.x_m << ", " << goal.y_m << ") m is more than "
            << kMaxGoalDistance_m << " m from the start";
  else if (std::abs(goal.theta_rad) > kMaxGoalHeading_rad)
    problem << "the heading " << goal.theta_rad << " rad is outside +-" << kMaxGoalHeading_rad
            << " rad (radians, not degrees)";
  return problem.str();
}

std::vector<Pose2> ParseGoalFile(const std::string& text, const std::string& name) {
  std::istringstream in(text);
  std::string line;
  if (!std::getline(in, line) || line.substr(0, line.find_last_not_of("\r") + 1) != "x,y,theta")
    throw ConfigError(name + ":1: expected the header 'x,y,theta'");
  std::vector<Pose2> goals;
  for (int number = 2; std::getline(in, line); ++number) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    std::istringstream fields(line);
    Pose2 g;
    char c1 = 0, c2 = 0;
    fields >> g.x_m >> c1 >> g.y_m >> c2 >> g.theta_rad;
    if (!fields || c1 != ',' || c2 != ',' || fields.peek() != std::char_traits<char>::eof() ||
        !std::isfinite(g.x_m) || !std::isfinite(g.y_m) || !std::isfinite(g.theta_rad)) {
      throw ConfigError(name + ":" + std::to_string(number) +
                        ": expected three finite numbers x,y,theta, got '" + line + "'");
    }
    if (const std::string problem = GoalProblem(g); !problem.empty())
      throw ConfigError(name + ":" + std::to_string(number) + ": " + problem);
    g.theta_rad = WrapAngle(g.theta_rad);
    goals.push_back(g);
  }
  if (goals.empty()) throw ConfigError(name + ": holds no goals");
  return goals;
}

std::vector<Pose2> LoadGoalFile(const std::string& path) {
  std::string text;
  try {
    text = ReadFile(path);
  } catch (const std::runtime_error& e) {
    throw ConfigError(e.what());
  }
  return ParseGoalFile(text, path);
}

std::string GoalFileText(const std::vector<Pose2>& goals) {
  std::ostringstream out;
  out << "x,y,theta\n" << std::setprecision(17);
  for (const Pose2& g : goals) out << g.x_m << "," << g.y_m << "," << g.theta_rad << "\n";
  return out.str();
}

std::vector<Pose2> MakeTestGoals(std::uint64_t seed, int count, double range_m) {
  std::mt19937_64 rng(seed);
  auto uniform = [&rng](double lo, double hi) { return UniformIn(rng, lo, hi); };
  std::vector<Pose2> goals;
  for (int k = 0; k < count; ++k) {
    const double x = uniform(-range_m / 2, range_m / 2);
    const double y = uniform(-range_m / 2, range_m / 2);
    goals.push_back({x, y, uniform(-kPi, kPi)});
  }
  return goals;
}

}  // namespace serl
