#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "serl/io/train_config.h"

namespace serl {

// A run directory of a sweep (named <group>_s<seed>) and what its config.yaml says it ran.
struct SweepMember {
  std::filesystem::path dir;
  std::string group;
  int seed{0};
  TrainConfig config;
  // Both of the paper's tools (Difficulty Manager and Episodic Noise), or neither.
  bool with_tools() const;
  bool without_tools() const;
};

// A sweep directory holds sweep.csv (written by serl sweep).
bool IsSweepDirectory(const std::filesystem::path& dir);

// Every run directory (one holding episodes.csv) of the sweep directories, ordered by group
// (in the order first seen) and seed; throws ConfigError when there is none.
std::vector<SweepMember> FindSweepMembers(const std::vector<std::filesystem::path>& sweeps);

// The paper's figures over seeds, as PNG in `out` (docs/commands.md "plot", docs/sweeps.md):
// fig3_algorithms.png (training success and return vs episode, mean and min–max band over seeds,
// without and with the tools, every algorithm), fig4a_evaluations.png (every evaluation of every
// TD3 run), fig4b_test_success.png (test success of the best model saved so far, mean and band per
// TD3 group), fig5_ccdf.png (CCDFs of the final distances of the best models, seeds pooled, per TD3
// group). Returns the file names written.
std::vector<std::string> RenderSweepFigures(const std::vector<SweepMember>& members,
                                            const std::filesystem::path& out, int window);

}  // namespace serl
