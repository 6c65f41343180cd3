#include "serl/evaluation/comparison_run.h"

#include <chrono>
#include <cstdio>
#include <mutex>

#include "serl/agents/lane_pool.h"
#include "serl/evaluation/analytic_policy.h"

namespace serl {
namespace {

// The (controller, scenario, goal) cells reached sooner than `reference_s` of their goal.
int CellsFasterThan(const std::vector<ComparisonRow>& rows,
                    const std::vector<double>& reference_s) {
  int cells = 0;
  for (const ComparisonRow& row : rows)
    for (std::size_t g = 0; g < reference_s.size(); ++g)
      cells += row.reached[g] && row.time_s[g] < reference_s[g];
  return cells;
}

}  // namespace

ComparisonResult RunComparison(const ComparisonSetup& setup, std::ostream& progress) {
  const std::size_t scenarios = setup.scenarios.size();
  const std::size_t cells = setup.controllers.size() * scenarios;
  ComparisonResult result;
  result.rows.resize(cells);
  std::mutex progress_mutex;
  ParallelFor(static_cast<int>(cells), setup.threads, [&](int cell) {
    const auto start = std::chrono::steady_clock::now();
    const ComparedController& c = setup.controllers[static_cast<std::size_t>(cell) / scenarios];
    const Scenario s = setup.scenarios[static_cast<std::size_t>(cell) % scenarios];
    TrainConfig config = c.config;
    config.plant = {setup.plant_robot_path, ScenarioPlant(s), PlantRandomization{}};  // fixed
    ControlPolicy policy;
    if (c.actor) {
      policy = ConfigPolicy(config, c.actor);
    } else {
      policy.analytic = c.analytic;
    }
    PoseRegulationEnv env = MakeEnvironment(config, setup.robot, setup.sim, std::move(policy));
    ComparisonRow& row = result.rows[static_cast<std::size_t>(cell)];
    row = MeasureController(env, setup.goals, ControllerPolicy(), config.Classifier());
    row.controller = c.name;
    row.scenario = std::string(ToString(s));
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    char line[128];
    std::snprintf(line, sizeof line, "%-14s %-12s %5.1f%%  (%.1f s)\n", c.name.c_str(),
                  row.scenario.c_str(), 100.0 * row.success_rate, seconds);
    const std::lock_guard<std::mutex> lock(progress_mutex);
    progress << line << std::flush;
  });
  CompareWithFirst(&result.rows);
  const ClassifierConfig classifier = setup.controllers.front().config.Classifier();
  result.bound_s = TimeBoundsS(setup.robot, setup.goals, classifier);
  result.cells_beating_bound = CellsFasterThan(result.rows, result.bound_s);
  if (!setup.minimum_time) return result;
  progress << "minimum time to each goal (eq. K11) ...\n" << std::flush;
  result.optimum =
      ComputeMinimumTimes(setup.robot, setup.goals, classifier, result.rows, setup.threads);
  AddMinimumTimes(result.optimum.time_s, &result.rows);
  result.cells_beating_optimum = CellsFasterThan(result.rows, result.optimum.time_s);
  return result;
}

std::string TimeReferencesText(const ComparisonResult& result) {
  const std::vector<double>& bounds = result.bound_s;
  const MinimumTimes& optimum = result.optimum;
  char text[768];
  std::snprintf(text, sizeof text,
                "lower bound on the time to goal (eq. K10: every wheel's contact point at most "
                "at the wheel speed limit): median %.2f s, p95 %.2f s\n",
                Quantile(bounds, 0.5), Quantile(bounds, 0.95));
  std::string lines = text;
  if (result.cells_beating_bound > 0) {
    std::snprintf(text, sizeof text,
                  "WARNING: %d (controller, scenario, goal) cells reached the goal sooner than "
                  "eq. K10 allows: their plant moved a contact point faster than its wheel rolls "
                  "(wheels pointing apart drag one another so, on either simulator), which K10 "
                  "and K11 exclude; see docs/control.md \"Minimum time\"\n",
                  result.cells_beating_bound);
    lines += text;
  }
  if (optimum.time_s.empty()) return lines;
  std::snprintf(text, sizeof text,
                "minimum time of the kinematic model (eq. K11: speed and steering-rate limits, "
                "from rest with the wheels straight): median %.2f s, p95 %.2f s; the optimizer "
                "converged on %d of %zu goals, %.2f s per goal; %d (controller, scenario, "
                "goal) cells reached the goal sooner\n",
                Quantile(optimum.time_s, 0.5), Quantile(optimum.time_s, 0.95), optimum.converged,
                bounds.size(), optimum.solve_s_mean, result.cells_beating_optimum);
  return lines + text;
}

}  // namespace serl
