// Wall time of eq. (K11)'s minimum time (kinematics/README.md), as serl compare solves it but
// without warm starts: every goal of a goal file on the default robot, one line of statistics
//   minimum_time goals=200 intervals=8 mean_s=N p95_s=N worst_s=N median_time_s=N over_bound=N
// Run: build/bench/minimum_time_bench [goal count] [intervals]
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include "bench_args.h"
#include "serl/evaluation/statistics.h"
#include "serl/io/data_paths.h"
#include "serl/io/goal_file.h"
#include "serl/kinematics/minimum_time.h"

int main(int argc, char** argv) {
  using namespace serl;
  const BenchArgs args(argc, argv,
                       "usage: minimum_time_bench [goal count, 1-200] [intervals, 4-32]");
  const int count = static_cast<int>(args.Number(1, "goal count", 200, 1, 200));
  const int intervals = static_cast<int>(args.Number(2, "intervals", 8, 4, 32));
  std::vector<Pose2> goals = LoadGoalFile(DataPath("goals/test200.csv"));
  goals.resize(static_cast<std::size_t>(count));
  const RobotParams robot;
  const GoalTolerance tolerance{0.05, 0.05};
  MinimumTimeOptions options;
  options.intervals = intervals;
  std::vector<double> seconds, times, ratios;
  int found = 0;
  for (const Pose2& goal : goals) {
    const auto start = std::chrono::steady_clock::now();
    const MinimumTimeResult result = SolveMinimumTime(robot, Pose2{}, goal, tolerance, options);
    seconds.push_back(
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    if (!result.found) continue;
    ++found;
    times.push_back(result.trajectory.time_s);
    const double bound = MinimumTimeBoundS(robot, Pose2{}, goal, tolerance);
    if (bound > 0.0) ratios.push_back(result.trajectory.time_s / bound);
  }
  double total = 0.0;
  for (double s : seconds) total += s;
  std::printf(
      "minimum_time goals=%d intervals=%d found=%d mean_s=%.3f p95_s=%.3f worst_s=%.3f "
      "median_time_s=%.3f over_bound_median=%.3f over_bound_max=%.3f\n",
      count, intervals, found, total / count, Quantile(seconds, 0.95), Quantile(seconds, 1.0),
      Quantile(times, 0.5), Quantile(ratios, 0.5), Quantile(ratios, 1.0));
  return 0;
}
