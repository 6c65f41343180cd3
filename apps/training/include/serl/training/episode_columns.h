#pragma once

#include <cstdint>
#include <string>

#include "serl/dynamics/plant_options.h"
#include "serl/evaluation/episode_runner.h"
#include "serl/training/learner.h"

namespace serl {

// What episodes.csv records of one training episode (docs/commands.md "Run directory").
struct EpisodeRecord {
  int episode{0};
  std::int64_t env_steps{0};  // after the episode, over the whole run
  int level{0};               // the Difficulty Manager's level it was drawn at
  EpisodeResult result;
  double noise_scale{0.0};
  LearnerDiagnostics learned;
  // With plant.randomize, the plant the episode drew and its dead motor (-1: none); without,
  // null, and the row has no plant columns.
  const PlantOptions* plant{nullptr};
  int dead_wheel{-1};
};

// episodes.csv's header and rows come from one list of columns, so they cannot drift apart.
std::string EpisodesCsvHeader(bool randomized);
std::string EpisodesCsvRow(const EpisodeRecord& record);

}  // namespace serl
