#pragma once

#include <string>
#include <vector>

#include "serl/dynamics/plant_options.h"
#include "serl/evaluation/episode_runner.h"
#include "serl/evaluation/statistics.h"
#include "serl/kinematics/minimum_time.h"
#include "serl/kinematics/minimum_time_bound.h"

namespace serl {

// The robustness scenarios of serl compare (docs/control.md "Comparisons"), as the
// simulated robot's differences from its robot file.
enum class Scenario {
  kNominal,     // the robot is its file
  kMismatch,    // fl radius × 0.95, fr encoder 3° off (the calibration case)
  kWheelFault,  // rl drive motor dead: the wheel rolls freely
  kNoise,       // sensor noise: pose 5 mm / 0.01 rad, steer 0.01 rad, spin 0.2 rad/s (1σ)
};
std::string_view ToString(Scenario scenario);
bool Parse(std::string_view name, Scenario* scenario);
PlantOptions ScenarioPlant(Scenario scenario);

// One controller on one goal set: the table's columns.
struct ComparisonRow {
  std::string controller;
  std::string scenario;
  int goals{0};
  double success_rate{0.0};
  Interval success_interval;  // Wilson's 95% interval
  // Against the first controller in the same scenario, over the same goals (docs/control.md
  // "Comparisons"): McNemar's exact p of the successes, and the median of the per-goal time
  // differences (this one's less the first's, over goals both reached) with its bootstrap 95%
  // interval. The first controller itself: p 1, difference 0.
  double mcnemar_p{1.0};
  int paired_goals{0};  // goals both reached
  double time_difference_median_s{0.0};
  Interval time_difference_interval;
  double time_median_s{0.0}, time_p95_s{0.0};  // over the reached goals
  // Median over the reached goals of the time over its lower bound (eq. K10): how far from
  // what the wheel speed limit allows at all.
  double time_over_bound_median{0.0};
  // Median and p95 over the reached goals of the time over the goal's minimum time (eq. K11):
  // how far from the fastest motion the kinematic model allows. Filled by AddMinimumTimes;
  // without it the table shows "-" and table.csv empty cells.
  bool has_optimum{false};
  double time_over_optimum_median{0.0}, time_over_optimum_p95{0.0};
  double path_mean_m{0.0};                   // CoM path length, mean over episodes
  double lin_median_m{0.0}, lin_p95_m{0.0};  // final distances
  double ang_median_rad{0.0}, ang_p95_rad{0.0};
  double effort{0.0};     // mean over steps of Σ_i (commanded wheel speed / v_max)²
  double reversals{0.0};  // steering reversals per episode, summed over the wheels
  std::vector<double> final_lin_m, final_ang_rad;  // per goal, for the CCDFs
  std::vector<bool> reached;                       // per goal: success
  std::vector<double> time_s;                      // per goal: the episode's length
  std::vector<std::vector<Pose2>> trajectories;    // per goal (true poses)
  double control_dt_s{0.0};                        // between a trajectory's poses
};

// Eq. (K10)'s lower bound on the time to each goal from (0, 0, 0) at rest, for the robot file
// and the scoring tolerance.
std::vector<double> TimeBoundsS(const RobotParams& robot, const std::vector<Pose2>& goals,
                                const ClassifierConfig& classifier);

// Eq. (K11)'s minimum time to each goal from (0, 0, 0) at rest, for the robot file and the
// scoring tolerance, solved `threads` goals at a time; each goal's optimizer also starts from
// the two fastest trajectories of `rows` that reached it, so that no controller it saw is faster
// than the answer unless the optimizer finds nothing near it.
struct MinimumTimes {
  std::vector<double> time_s;
  int converged{0};          // goals whose optimizer found a feasible trajectory
  double solve_s_mean{0.0};  // per goal, wall
};
MinimumTimes ComputeMinimumTimes(const RobotParams& robot, const std::vector<Pose2>& goals,
                                 const ClassifierConfig& classifier,
                                 const std::vector<ComparisonRow>& rows, int threads);

// Fills each row's time over the minimum time.
void AddMinimumTimes(const std::vector<double>& optimum_s, std::vector<ComparisonRow>* rows);

// One row per controller, scenario and goal: controller,scenario,goal,x,y,theta,success,
// time_s,bound_s,optimum_s (docs/file-formats.md "goals.csv").
std::string GoalsCsv(const std::vector<ComparisonRow>& rows, const std::vector<Pose2>& goals,
                     const std::vector<double>& bound_s, const std::vector<double>& optimum_s);

// Runs `policy` from (0, 0, 0) to every goal (episode seed k for goal k) and measures it.
ComparisonRow MeasureController(PoseRegulationEnv& env, const std::vector<Pose2>& goals,
                                const PolicyFn& policy, const ClassifierConfig& classifier);

// Fills each row's paired comparison against the first row of its scenario.
void CompareWithFirst(std::vector<ComparisonRow>* rows);

std::string ComparisonTableCsv(const std::vector<ComparisonRow>& rows);
std::string ComparisonTableText(const std::vector<ComparisonRow>& rows);

}  // namespace serl
