#pragma once

#include <filesystem>
#include <string>

#include "serl/io/train_config.h"

namespace serl {

class TimeSplit;

// A run of the real training loop for a benchmark: preset `preset` on the ODE robot, seed 1,
// `episodes` episodes on `threads` threads, into a fresh temporary directory, without the test
// protocol: the run's config, directory (with its checkpoint) and environment steps.
struct BenchRun {
  TrainConfig config;
  std::filesystem::path dir;
  long long steps{0};
};
BenchRun TrainForBench(const std::string& preset, int episodes, int threads, TimeSplit* split);

}  // namespace serl
