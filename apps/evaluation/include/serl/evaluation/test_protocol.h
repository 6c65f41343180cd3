#pragma once

#include <span>
#include <string>
#include <vector>

#include "serl/evaluation/episode_runner.h"

namespace serl {

// Results of one controller on a goal set (paper §IV test protocol).
struct TestReport {
  std::vector<EpisodeResult> episodes;
  std::vector<std::vector<Pose2>> trajectories;  // one per goal, when recorded
  double success_rate{0.0};
  // Success at looser tolerances (m and rad alike), since most failures are near misses.
  double success_at_0_1{0.0};
  double success_at_0_2{0.0};
  double median_final_lin{0.0}, median_final_ang{0.0};
  double p95_final_lin{0.0}, p95_final_ang{0.0};
  double median_steps_success{0.0};
  // What the controller asked of its motors, as serl compare measures it (SmoothnessMeter).
  double mean_effort{0.0};
  double steering_reversals_per_episode{0.0};
};

// Runs `policy` from (0, 0, 0) to every goal; the episode seed of goal k is k.
TestReport RunTestProtocol(PoseRegulationEnv& env, const std::vector<Pose2>& goals,
                           const PolicyFn& policy, const ClassifierConfig& classifier,
                           bool record_trajectories);

// RunTestProtocol's episodes (goal k's seed k) spread over `envs`, one per thread, all alike: an
// episode depends only on its environment's config, its goal and its seed, so any number of them
// gives the same episodes. `policy` is called from every thread at once: an analytic
// controller's is safe, a network's workspace is not. No environment is a std::invalid_argument.
std::vector<EpisodeResult> RunEpisodesAcross(std::span<PoseRegulationEnv> envs,
                                             const std::vector<Pose2>& goals,
                                             const PolicyFn& policy,
                                             const ClassifierConfig& classifier);

// Per-goal CSV: goal, initial and final distances, the normalized final distances of eq. (2)
// as the label reads them (NormalizedFinalDistances), label, success, steps, return,
// truncation.
std::string TestEpisodesCsv(const TestReport& report, const ClassifierConfig& classifier);
// x,y,theta per step, with the goal index, for trajectory pages.
std::string TrajectoriesCsv(const TestReport& report);
// The complementary CDFs of the final distances over their tolerances (Fig. 5; 1 is the
// tolerance): value, P(X > value).
std::string CcdfCsv(const TestReport& report, const ClassifierConfig& classifier);
std::string SummaryJson(const TestReport& report, const std::string& extra_fields);

}  // namespace serl
