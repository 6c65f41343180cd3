#pragma once

// The TD3 learner whose checkpoints fuzz_checkpoint restores, and write_seeds writes a valid one
// of: one definition, so that the seed always fits the harness.
#include "serl/agents/action_noise.h"
#include "serl/agents/checkpoint.h"
#include "serl/agents/replay_buffer.h"
#include "serl/agents/td3.h"

namespace serl::fuzz {

struct CheckpointLearner {
  static Td3Config Config() {
    Td3Config config;
    config.actor_hidden = config.critic_hidden = {16, 8};
    return config;
  }
  static ReplayConfig Replay() {
    ReplayConfig replay;
    replay.capacity = 256;  // small: the harness builds one learner per input
    return replay;
  }
  Td3<float> td3{4, 3, Config(), 1};
  ReplayBuffer<float> replay{4, 3, Replay(), 2};
  EpisodicNoise noise{3, NoiseConfig{}};
  Rng explore{3};

  void Restore(const Sections& sections, const std::string& name) {
    RestoreSection(sections, name, &td3);
    RestoreSection(sections, name, &replay);
    RestoreSection(sections, name, &noise);
    RestoreRng(sections, name, "explore", &explore);
  }
  Sections Save() {
    Sections sections;
    SaveSection(td3, &sections);
    SaveSection(replay, &sections);
    SaveSection(noise, &sections);
    SaveRng("explore", explore, &sections);
    return sections;
  }
};

}  // namespace serl::fuzz
