#pragma once

#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "serl/agents/analytic_controller.h"
#include "serl/agents/mlp.h"
#include "serl/evaluation/comparison.h"
#include "serl/evaluation/environment_factory.h"
#include "serl/io/train_config.h"

namespace serl {

// A controller serl compare runs: its name, the environment it runs in (config), and what
// drives it: analytic gains, or a learned actor (with the config's residual base, if any).
struct ComparedController {
  std::string name;
  TrainConfig config;
  std::optional<AnalyticGains> analytic;
  std::optional<Mlp<float>> actor;
};

struct ComparisonSetup {
  std::vector<ComparedController> controllers;
  std::vector<Scenario> scenarios;
  std::vector<Pose2> goals;
  RobotParams robot;             // what every controller believes
  std::string plant_robot_path;  // the simulated robot's file, which scenarios alter ("": robot)
  SimKind sim{SimKind::kOde};
  int threads{1};  // cells and minimum-time solves at once
  // Whether to solve eq. (K11) per goal (about 1 s a goal on one core).
  bool minimum_time{true};
};

struct ComparisonResult {
  // One row per (controller, scenario), controller-major in the setup's order, each paired
  // with the first controller's row of its scenario, with its times over the optimum.
  std::vector<ComparisonRow> rows;
  std::vector<double> bound_s;   // eq. (K10) per goal
  MinimumTimes optimum;          // eq. (K11) per goal (none without setup.minimum_time)
  int cells_beating_optimum{0};  // (controller, scenario, goal) cells faster than the optimum
  // Cells faster than the bound: the plant moved a contact point faster than its wheel rolls,
  // which K10 and K11 exclude (wheels pointing apart drag one another so, on either simulator;
  // docs/control.md "Minimum time").
  int cells_beating_bound{0};
};

// Runs every (controller, scenario) cell, each its own environment and episodes, `threads` at
// a time, then eq. (K10)'s bound and (with setup.minimum_time) eq. (K11)'s minimum time per
// goal. `progress` gets a line as each cell ends and one before the minimum times.
ComparisonResult RunComparison(const ComparisonSetup& setup, std::ostream& progress);

// The bound's and the minimum time's lines under the table: medians, p95, how many goals the
// optimizer converged on, its time per goal, and the cells that beat it (the bound's alone
// without minimum times).
std::string TimeReferencesText(const ComparisonResult& result);

}  // namespace serl
