#pragma once

#include <map>
#include <string>

#include "serl/agents/action_noise.h"
#include "serl/agents/binary_format.h"
#include "serl/agents/mlp.h"
#include "serl/agents/ppo.h"
#include "serl/agents/replay_buffer.h"
#include "serl/agents/ssrl.h"
#include "serl/agents/td3.h"

namespace serl {

// Sections of a checkpoint (binary_format.h), one per component. A checkpoint is the map of
// these sections packed with PackSections("CKPT", ...); the training loop adds its own.
// Every Restore checks the section fully (shapes against the receiving object, sizes, values)
// before it changes anything, and throws CheckpointError naming `name` and the problem.
using Sections = std::map<std::string, std::string>;

template <typename S>
void SaveTd3(Td3<S>& agent, Sections* sections);
template <typename S>
void RestoreTd3(const Sections& sections, const std::string& name, Td3<S>* agent);

// PPO: networks, log σ, optimizers, observation statistics and the rollout so far.
template <typename S>
void SavePpo(Ppo<S>& agent, Sections* sections);
template <typename S>
void RestorePpo(const Sections& sections, const std::string& name, Ppo<S>* agent);

// SSRL: policy, optimizer, the return-sorted buffer.
template <typename S>
void SaveSsrl(Ssrl<S>& agent, Sections* sections);
template <typename S>
void RestoreSsrl(const Sections& sections, const std::string& name, Ssrl<S>* agent);

template <typename S>
void SaveReplay(const ReplayBuffer<S>& replay, Sections* sections);
template <typename S>
void RestoreReplay(const Sections& sections, const std::string& name, ReplayBuffer<S>* replay);

void SaveNoise(const ActionNoise& noise, Sections* sections);
void RestoreNoise(const Sections& sections, const std::string& name, ActionNoise* noise);

void SaveRng(const std::string& tag, const Rng& rng, Sections* sections);
void RestoreRng(const Sections& sections, const std::string& name, const std::string& tag,
                Rng* rng);

// The payload of a section, or CheckpointError if the file lacks it.
const std::string& SectionOf(const Sections& sections, const std::string& name,
                             const std::string& tag);

// A policy file for deployment and evaluation: the actor alone (its layer sizes and
// parameters, in float) and a free-text provenance (config, seed, revision, test results).
struct Policy {
  Mlp<float> actor;
  std::string provenance;
};
template <typename S>
std::string PolicyFileBytes(const Mlp<S>& actor, const std::string& provenance);
Policy ParsePolicyFile(std::string_view bytes, const std::string& name);

}  // namespace serl
