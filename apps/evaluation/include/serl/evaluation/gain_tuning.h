#pragma once

#include <span>
#include <string>
#include <vector>

#include "serl/agents/analytic_controller.h"
#include "serl/evaluation/test_protocol.h"

namespace serl {

// The cost serl tune minimizes over a goal set (docs/control.md): the mean
// over goals of  t_end + 20·[not reached] + 10·(d_lin + d_ang)_final,  t_end the episode's
// length in seconds (20 s when it times out). Seconds, so a miss costs like 20 s more.
double TuningCost(const TestReport& report, double control_dt_s);

struct TuningResult {
  AnalyticGains gains;
  double start_cost{0.0};
  double best_cost{0.0};
  int evaluations{0};
};

// The coarse grid TuneAnalyticGains starts from: kTuningGridSteps log-spaced values of each
// gain over [0.1, 10] /s.
inline constexpr int kTuningGridSteps = 5;
// The fewest evaluations TuneAnalyticGains takes: the start, the grid, one of BOBYQA's.
inline constexpr int kMinTuningEvaluations = 2 + kTuningGridSteps * kTuningGridSteps;
// Gain i (0 … kTuningGridSteps − 1) of the grid, /s.
double TuningGridGain(int i);

// NLopt's BOBYQA (local, derivative-free, bounded) over both gains of `start`'s law, each in
// [0.1, 10] /s, from the best of `start` and the grid, at most `evaluations`
// (≥ kMinTuningEvaluations, else std::invalid_argument) runs of the goal set in all, each spread
// over `envs` (alike environments of the robot file they believe, one per thread: the result is
// the same for any number of them; none is a std::invalid_argument).
TuningResult TuneAnalyticGains(std::span<PoseRegulationEnv> envs, const std::vector<Pose2>& goals,
                               const ClassifierConfig& classifier, const AnalyticGains& start,
                               int evaluations);

}  // namespace serl
