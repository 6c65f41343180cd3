#pragma once

#include <string>
#include <utility>
#include <vector>

#include "serl/io/train_config.h"

namespace serl {

// What a policy file's provenance says of how it was made: its `serl_policy` block, "key:
// value" lines in order (preset, algorithm, episode, seed, git_revision, ...), values as written.
using ProvenanceFacts = std::vector<std::pair<std::string, std::string>>;

// The provenance text of a policy file: the `serl_policy` block, then the `config` section
// that determines the policy. The thread count is left out: it never changes a result (the TD3
// update gives the same bits on one thread or two), so the same run gives the same bytes on any
// machine and after a resume on other threads.
std::string PolicyProvenanceText(const ProvenanceFacts& facts, const TrainConfig& config);

// The `serl_policy` block of a provenance text (none: empty).
ProvenanceFacts PolicyProvenanceFacts(const std::string& provenance);

// The env: section of the YAML file `file` on top of `config`: what surrounds a trained policy
// on the robot (a steering deadband, a stop tolerance, the pose estimate), changed without
// retraining. The file may hold nothing else, since the rest of a config is training, and may
// not change the success tolerances, which define success for every controller alike
// (env.stop_tolerance_scale stops sooner). Throws ConfigError naming the file and key.
void ApplyEnvAfterTraining(const std::string& file, TrainConfig* config);

// The provenance of a policy whose config went from `trained` to `deployed` after training: its
// serl_policy block extended by the keys that changed (env_after_training), the config section
// the deployed one.
std::string ProvenanceAfterTraining(const std::string& provenance, const TrainConfig& trained,
                                    const TrainConfig& deployed);

// The keys whose values differ between two configs, "env.steer_deadband_rad: 0.2" (the new
// value), joined by "; " in the order of TrainConfigText.
std::string ChangedKeys(const TrainConfig& before, const TrainConfig& after);

}  // namespace serl
