#pragma once

#include <cstdint>

namespace serl {

// The independent random streams of a training run.
enum Stream : std::uint64_t {
  kAgentStream,
  kReplayStream,
  kExploreStream,
  kGoalStream,
  kEvalStream,
  kRelabelStream,
  kPlantStream  // domain randomization's per-episode plants
};

// The seed of one stream, from the run's seed (SplitMix64 of seed and stream number), so that
// adding a stream never shifts another.
std::uint64_t StreamSeed(std::uint64_t run_seed, std::uint64_t stream);

}  // namespace serl
