#include "serl/evaluation/comparison.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "serl/agents/lane_pool.h"
#include "serl/base/enum_names.h"
#include "serl/evaluation/control_smoothness.h"
#include "serl/evaluation/statistics.h"

namespace serl {
namespace {

constexpr EnumNames<Scenario, 4> kScenarioNames{{{Scenario::kNominal, "nominal"},
                                                 {Scenario::kMismatch, "mismatch"},
                                                 {Scenario::kWheelFault, "wheel-fault"},
                                                 {Scenario::kNoise, "noise"}}};

}  // namespace

std::string_view ToString(Scenario scenario) { return NameOf(kScenarioNames, scenario); }
bool Parse(std::string_view name, Scenario* scenario) {
  return ValueOf(kScenarioNames, name, scenario);
}

PlantOptions ScenarioPlant(Scenario scenario) {
  PlantOptions plant;
  switch (scenario) {
    case Scenario::kNominal:
      break;
    case Scenario::kMismatch:
      plant.radius_scale[0] = 0.95;
      plant.steer_offset_rad[1] = 3.0 * kPi / 180.0;
      break;
    case Scenario::kWheelFault:
      plant.drive_torque_scale[2] = 0.0;
      break;
    case Scenario::kNoise:
      plant.pose_noise_m = 0.005;
      plant.pose_noise_rad = 0.01;
      plant.steer_noise_rad = 0.01;
      plant.spin_noise_radps = 0.2;
      break;
  }
  return plant;
}

std::vector<double> TimeBoundsS(const RobotParams& robot, const std::vector<Pose2>& goals,
                                const ClassifierConfig& classifier) {
  const GoalTolerance tolerance{classifier.success_distance_m, classifier.success_angle_rad};
  std::vector<double> bounds;
  bounds.reserve(goals.size());
  for (const Pose2& goal : goals)
    bounds.push_back(MinimumTimeBoundS(robot, Pose2{}, goal, tolerance));
  return bounds;
}

MinimumTimes ComputeMinimumTimes(const RobotParams& robot, const std::vector<Pose2>& goals,
                                 const ClassifierConfig& classifier,
                                 const std::vector<ComparisonRow>& rows, int threads) {
  const GoalTolerance tolerance{classifier.success_distance_m, classifier.success_angle_rad};
  MinimumTimes out;
  out.time_s.assign(goals.size(), 0.0);
  std::vector<char> converged(goals.size(), 0);
  const auto start = std::chrono::steady_clock::now();
  ParallelFor(static_cast<int>(goals.size()), threads, [&](int g) {
    // The fastest two trajectories that reached the goal, whichever rows they are in: those are
    // the ones the answer must not be slower than.
    std::vector<const ComparisonRow*> reached;
    for (const ComparisonRow& row : rows)
      if (row.reached.size() == goals.size() && row.reached[g] && !row.trajectories.empty())
        reached.push_back(&row);
    std::sort(reached.begin(), reached.end(), [g](const ComparisonRow* a, const ComparisonRow* b) {
      return a->time_s[g] < b->time_s[g];
    });
    std::vector<PosePath> warm_starts;
    for (std::size_t r = 0; r < std::min<std::size_t>(reached.size(), 2); ++r)
      warm_starts.push_back({reached[r]->trajectories[g], reached[r]->control_dt_s});
    const MinimumTimeResult result =
        SolveMinimumTime(robot, Pose2{}, goals[g], tolerance, {}, warm_starts);
    out.time_s[g] = result.trajectory.time_s;
    converged[g] = result.found;
  });
  out.converged = static_cast<int>(std::count(converged.begin(), converged.end(), 1));
  out.solve_s_mean =
      goals.empty()
          ? 0.0
          : std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() *
                std::max(threads, 1) / goals.size();
  return out;
}

void AddMinimumTimes(const std::vector<double>& optimum_s, std::vector<ComparisonRow>* rows) {
  for (ComparisonRow& row : *rows) {
    std::vector<double> ratios;
    for (std::size_t g = 0; g < row.reached.size() && g < optimum_s.size(); ++g)
      if (row.reached[g] && optimum_s[g] > 0.0) ratios.push_back(row.time_s[g] / optimum_s[g]);
    row.has_optimum = true;
    row.time_over_optimum_median = Quantile(ratios, 0.5);
    row.time_over_optimum_p95 = Quantile(ratios, 0.95);
  }
}

namespace {

// "a,b" of the two times over the optimum, or "," without it (printf `format` for each).
std::string OptimumCells(const ComparisonRow& r, const char* format, const char* separator,
                         const char* missing) {
  if (!r.has_optimum) return missing;
  char text[64];
  std::snprintf(text, sizeof text, format, r.time_over_optimum_median);
  std::string cells = text;
  std::snprintf(text, sizeof text, format, r.time_over_optimum_p95);
  return cells + separator + text;
}

}  // namespace

std::string GoalsCsv(const std::vector<ComparisonRow>& rows, const std::vector<Pose2>& goals,
                     const std::vector<double>& bound_s, const std::vector<double>& optimum_s) {
  std::string text = "controller,scenario,goal,x,y,theta,success,time_s,bound_s,optimum_s\n";
  char numbers[240];  // the names, of any length, are added whole
  for (const ComparisonRow& row : rows) {
    for (std::size_t g = 0; g < goals.size() && g < row.reached.size(); ++g) {
      std::snprintf(numbers, sizeof numbers, "%zu,%.17g,%.17g,%.17g,%d,%.3f,%.4f,", g, goals[g].x_m,
                    goals[g].y_m, goals[g].theta_rad, row.reached[g] ? 1 : 0, row.time_s[g],
                    bound_s[g]);
      text += row.controller + "," + row.scenario + "," + numbers;
      if (g < optimum_s.size()) {  // left empty without the minimum times
        std::snprintf(numbers, sizeof numbers, "%.4f", optimum_s[g]);
        text += numbers;
      }
      text += "\n";
    }
  }
  return text;
}

ComparisonRow MeasureController(PoseRegulationEnv& env, const std::vector<Pose2>& goals,
                                const PolicyFn& policy, const ClassifierConfig& classifier) {
  ComparisonRow row;
  row.goals = static_cast<int>(goals.size());
  row.control_dt_s = env.config().control_dt_s;
  SmoothnessMeter smoothness(env.kinematics().robot());
  const std::vector<double> bounds = TimeBoundsS(env.kinematics().robot(), goals, classifier);
  std::vector<double> times, times_over_bound;
  double path_sum = 0.0;
  int successes = 0;
  for (std::size_t g = 0; g < goals.size(); ++g) {
    std::vector<Pose2> trajectory;
    smoothness.StartEpisode();
    auto measure_step = [&](const PoseRegulationEnv& e) {
      const Pose2& before = trajectory[trajectory.size() - 2];
      path_sum +=
          std::hypot(trajectory.back().x_m - before.x_m, trajectory.back().y_m - before.y_m);
      smoothness.Step(e.applied_commands());
    };
    const EpisodeResult result =
        RunEpisode(env, goals[g], g, policy, classifier, &trajectory, measure_step);
    row.final_lin_m.push_back(result.distances.final_linear_m);
    row.final_ang_rad.push_back(result.distances.final_angular_rad);
    row.reached.push_back(result.label == EpisodeLabel::kSuccess);
    row.time_s.push_back(result.steps * env.config().control_dt_s);
    if (result.label == EpisodeLabel::kSuccess) {
      ++successes;
      times.push_back(result.steps * env.config().control_dt_s);
      if (bounds[g] > 0.0) times_over_bound.push_back(times.back() / bounds[g]);
    }
    row.trajectories.push_back(std::move(trajectory));
  }
  const double n = static_cast<double>(goals.size());
  row.success_rate = successes / n;
  row.success_interval = WilsonInterval(successes, row.goals);
  row.time_median_s = Quantile(times, 0.5);
  row.time_p95_s = Quantile(times, 0.95);
  row.time_over_bound_median = Quantile(times_over_bound, 0.5);
  row.path_mean_m = path_sum / n;
  row.lin_median_m = Quantile(row.final_lin_m, 0.5);
  row.lin_p95_m = Quantile(row.final_lin_m, 0.95);
  row.ang_median_rad = Quantile(row.final_ang_rad, 0.5);
  row.ang_p95_rad = Quantile(row.final_ang_rad, 0.95);
  row.effort = smoothness.mean_effort();
  row.reversals = smoothness.reversals_per_episode();
  return row;
}

void CompareWithFirst(std::vector<ComparisonRow>* rows) {
  constexpr int kResamples = 2000;
  constexpr std::uint64_t kBootstrapSeed = 1;  // the same interval every run
  for (ComparisonRow& row : *rows) {
    const auto first = std::find_if(rows->begin(), rows->end(), [&](const ComparisonRow& r) {
      return r.scenario == row.scenario;
    });
    if (&*first == &row || first->reached.size() != row.reached.size()) continue;
    int only_first = 0, only_this = 0;
    std::vector<double> differences;
    for (std::size_t g = 0; g < row.reached.size(); ++g) {
      only_first += first->reached[g] && !row.reached[g];
      only_this += !first->reached[g] && row.reached[g];
      if (first->reached[g] && row.reached[g])
        differences.push_back(row.time_s[g] - first->time_s[g]);
    }
    row.mcnemar_p = McNemarExactP(only_first, only_this);
    row.paired_goals = static_cast<int>(differences.size());
    if (differences.empty()) continue;
    row.time_difference_median_s = Quantile(differences, 0.5);
    row.time_difference_interval = BootstrapMedianInterval(differences, kResamples, kBootstrapSeed);
  }
}

std::string ComparisonTableCsv(const std::vector<ComparisonRow>& rows) {
  std::string text =
      "controller,scenario,goals,success_rate,time_median_s,time_p95_s,time_over_bound_median,"
      "path_mean_m,final_lin_median_m,final_lin_p95_m,final_ang_median_rad,final_ang_p95_rad,"
      "effort,steering_reversals,success_low,success_high,mcnemar_p,paired_goals,"
      "time_difference_median_s,time_difference_low_s,time_difference_high_s,"
      "time_over_optimum_median,time_over_optimum_p95\n";
  char line[640];
  for (const ComparisonRow& r : rows) {
    std::snprintf(line, sizeof line,
                  "%s,%s,%d,%.4f,%.3f,%.3f,%.3f,%.3f,%.4f,%.4f,%.4f,%.4f,%.4f,%.2f,%.4f,%.4f,%.4g,"
                  "%d,%.3f,%.3f,%.3f,%s\n",
                  r.controller.c_str(), r.scenario.c_str(), r.goals, r.success_rate,
                  r.time_median_s, r.time_p95_s, r.time_over_bound_median, r.path_mean_m,
                  r.lin_median_m, r.lin_p95_m, r.ang_median_rad, r.ang_p95_rad, r.effort,
                  r.reversals, r.success_interval.low, r.success_interval.high, r.mcnemar_p,
                  r.paired_goals, r.time_difference_median_s, r.time_difference_interval.low,
                  r.time_difference_interval.high, OptimumCells(r, "%.3f", ",", ",").c_str());
    text += line;
  }
  return text;
}

std::string ComparisonTableText(const std::vector<ComparisonRow>& rows) {
  std::string text;
  char line[512];
  std::snprintf(
      line, sizeof line, "%-14s %-12s %8s %13s %8s %8s %7s %11s %7s %16s %16s %7s %6s %8s %22s\n",
      "controller", "scenario", "success", "(95%)", "t med", "t p95", "t/bound", "t/opt m/p95",
      "path", "lin med/p95 (m)", "ang med/p95", "effort", "rev", "McNemar", "dt vs first (95%)");
  text += line;
  for (const ComparisonRow& r : rows) {
    std::snprintf(line, sizeof line,
                  "%-14s %-12s %7.1f%% [%5.1f, %5.1f] %7.3fs %7.3fs %7.2f %11s %6.2fm "
                  "%7.3f / %6.3f "
                  "%7.3f / %6.3f %7.3f %6.1f %8.3g %+7.3fs [%+6.3f, %+6.3f]\n",
                  r.controller.c_str(), r.scenario.c_str(), 100.0 * r.success_rate,
                  100.0 * r.success_interval.low, 100.0 * r.success_interval.high, r.time_median_s,
                  r.time_p95_s, r.time_over_bound_median,
                  OptimumCells(r, "%5.2f", "/", "-").c_str(), r.path_mean_m, r.lin_median_m,
                  r.lin_p95_m, r.ang_median_rad, r.ang_p95_rad, r.effort, r.reversals, r.mcnemar_p,
                  r.time_difference_median_s, r.time_difference_interval.low,
                  r.time_difference_interval.high);
    text += line;
  }
  text +=
      "McNemar: exact p of the paired successes against the scenario's first controller; "
      "dt: median per-goal time difference against it over goals both reached, bootstrap "
      "95% interval\n";
  return text;
}

}  // namespace serl
