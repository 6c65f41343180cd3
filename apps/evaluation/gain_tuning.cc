#include "serl/evaluation/gain_tuning.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <nlopt.hpp>
#include <stdexcept>
#include <string>

#include "serl/evaluation/analytic_policy.h"

namespace serl {
namespace {

constexpr double kMissPenalty_s = 20.0;
constexpr double kErrorWeight_s = 10.0;  // per metre or radian left at the end
constexpr double kMinGain = 0.1, kMaxGain = 10.0;

struct Search {
  std::span<PoseRegulationEnv> envs;
  const std::vector<Pose2>* goals;
  const ClassifierConfig* classifier;
  TuningResult result;

  double Cost(const AnalyticGains& gains) {
    const PoseRegulationEnv& env = envs.front();
    const AnalyticController controller(env.kinematics().robot(), gains);
    ++result.evaluations;
    TestReport report;
    report.episodes = RunEpisodesAcross(envs, *goals, AnalyticPolicy(controller), *classifier);
    return TuningCost(report, env.config().control_dt_s);
  }
};

double Objective(const std::vector<double>& x, std::vector<double>& /*gradient*/, void* data) {
  Search& search = *static_cast<Search*>(data);
  const AnalyticGains gains{x[0], x[1], search.result.gains.law};  // the start's law
  const double cost = search.Cost(gains);
  if (cost < search.result.best_cost) {
    search.result.best_cost = cost;
    search.result.gains = gains;
  }
  return cost;
}

}  // namespace

double TuningGridGain(int i) {
  return kMinGain * std::pow(kMaxGain / kMinGain, i / static_cast<double>(kTuningGridSteps - 1));
}

double TuningCost(const TestReport& report, double control_dt_s) {
  double total = 0.0;
  for (const EpisodeResult& e : report.episodes) {
    total += e.steps * control_dt_s + (e.label == EpisodeLabel::kSuccess ? 0.0 : kMissPenalty_s) +
             kErrorWeight_s * (e.distances.final_linear_m + e.distances.final_angular_rad);
  }
  return report.episodes.empty() ? 0.0 : total / static_cast<double>(report.episodes.size());
}

TuningResult TuneAnalyticGains(std::span<PoseRegulationEnv> envs, const std::vector<Pose2>& goals,
                               const ClassifierConfig& classifier, const AnalyticGains& start,
                               int evaluations) {
  if (evaluations < kMinTuningEvaluations)
    throw std::invalid_argument("TuneAnalyticGains: needs at least " +
                                std::to_string(kMinTuningEvaluations) + " evaluations");
  if (envs.empty()) throw std::invalid_argument("TuneAnalyticGains: needs an environment");
  Search search{envs, &goals, &classifier, {}};
  search.result.gains = start;
  search.result.start_cost = search.result.best_cost = search.Cost(start);
  // BOBYQA is local, and the cost is a staircase in the gains (an episode lasts whole control
  // steps): from (1, 1) alone it stopped at k_p = 4.69 /s on tune20 (cost 3.777 s) where
  // k_p = 8 /s costs 3.569 s. So it starts from the best of the start and a coarse grid,
  // log-spaced over the bounds.
  std::vector<double> no_gradient;
  for (int i = 0; i < kTuningGridSteps; ++i) {
    for (int j = 0; j < kTuningGridSteps; ++j)
      Objective({TuningGridGain(i), TuningGridGain(j)}, no_gradient, &search);
  }
  nlopt::opt opt(nlopt::LN_BOBYQA, 2);
  opt.set_lower_bounds({kMinGain, kMinGain});
  opt.set_upper_bounds({kMaxGain, kMaxGain});
  opt.set_maxeval(evaluations - search.result.evaluations);
  opt.set_xtol_rel(1e-3);
  opt.set_initial_step(0.5);
  opt.set_min_objective(Objective, &search);
  std::vector<double> x{std::clamp(search.result.gains.position_gain_per_s, kMinGain, kMaxGain),
                        std::clamp(search.result.gains.heading_gain_per_s, kMinGain, kMaxGain)};
  double cost = 0.0;
  try {
    opt.optimize(x, cost);
  } catch (const std::exception&) {
    // NLopt stops by throwing on round-off; the best point is in search.result either way.
  }
  return search.result;
}

}  // namespace serl
