#include "serl/training/episodes_in_order.h"

#include <stdexcept>

#include "serl/agents/lane_pool.h"

namespace serl {

void RunEpisodesInOrder(const std::vector<EpisodeLane>& lanes, Rng& rng,
                        const std::function<Pose2(Rng&)>& draw_goal,
                        const ClassifierConfig& classifier,
                        const std::function<bool(const EpisodeResult&)>& record) {
  if (lanes.empty()) throw std::invalid_argument("RunEpisodesInOrder: no lanes");
  const std::size_t n = lanes.size();
  std::vector<Pose2> goals(n);
  std::vector<std::uint64_t> seeds(n);
  std::vector<Rng> after(n);  // rng after episode k's draws
  std::vector<EpisodeResult> results(n);
  for (;;) {
    for (std::size_t k = 0; k < n; ++k) {
      goals[k] = draw_goal(rng);
      seeds[k] = rng();
      after[k] = rng;
    }
    ParallelFor(static_cast<int>(n), static_cast<int>(n), [&](int k) {
      const EpisodeLane& lane = lanes[static_cast<std::size_t>(k)];
      results[k] = RunEpisode(*lane.env, goals[k], seeds[k], lane.policy, classifier);
    });
    for (std::size_t k = 0; k < n; ++k) {
      if (!record(results[k])) {
        rng = after[k];
        return;
      }
    }
  }
}

}  // namespace serl
