#pragma once

#include <functional>
#include <vector>

#include "serl/agents/random.h"
#include "serl/evaluation/episode_runner.h"

namespace serl {

// One environment and the policy that drives it, for one thread.
struct EpisodeLane {
  PoseRegulationEnv* env;
  PolicyFn policy;
};

// Runs episodes one after the other until `record` returns false, as an evaluation phase does
// (§III-A: it stops at the first serious failure): each episode's goal is `draw_goal(rng)`,
// then its seed `rng()`. With several lanes the next lanes.size() episodes run at once, one
// per lane and thread, and are recorded in order; the draws of those after the one that ended
// the phase are given back to `rng`. An episode depends only on its goal, seed and policy (the
// environment is reset), so the results, the records and `rng` are the same bits as on one
// lane; only some episodes past the end run for nothing.
void RunEpisodesInOrder(const std::vector<EpisodeLane>& lanes, Rng& rng,
                        const std::function<Pose2(Rng&)>& draw_goal,
                        const ClassifierConfig& classifier,
                        const std::function<bool(const EpisodeResult&)>& record);

}  // namespace serl
