#include "serl/training/learner.h"

#include <unistd.h>

#include <cstdio>
#include <new>
#include <string>
#include <vector>

#include "serl/agents/mlp.h"
#include "serl/evaluation/episode_runner.h"
#include "serl/io/config_error.h"

namespace serl {

Learner::Learner(const NoiseConfig& noise, std::uint64_t explore_seed)
    : noise_(MakeActionNoise(kActionSize, noise)), explore_(explore_seed), eps_(kActionSize) {}

LearnerDiagnostics Learner::TakeDiagnostics() {
  LearnerDiagnostics d;
  if (diagnostics_ > 0) d = {loss_sum_ / diagnostics_, statistic_sum_ / diagnostics_};
  loss_sum_ = statistic_sum_ = 0.0;
  diagnostics_ = 0;
  return d;
}

void Learner::Save(Sections* sections) {
  SaveAgent(sections);
  SaveSection(*noise_, sections);
  SaveRng("explore", explore_, sections);
}

void Learner::Restore(const Sections& sections, const std::string& name) {
  RestoreAgent(sections, name);
  RestoreSection(sections, name, noise_.get());
  RestoreRng(sections, name, "explore", &explore_);
}

void Learner::ContinueNoiseFrom(const Sections& checkpoint, const std::string& source) {
  const auto section = checkpoint.find(ActionNoise::kSection);
  if (section == checkpoint.end()) return;
  ByteReader kind(section->second, source + ": section 'noise'");
  if (kind.GetString("noise kind") != ToString(noise_->config().kind)) return;
  RestoreSection(checkpoint, source, noise_.get());
}

void Learner::StartFrom(const InitialAgent& initial) {
  throw ConfigError("--init-from " + initial.source +
                    ": only TD3 runs can start from a trained agent");
}

namespace {

double ParameterCount(int inputs, const std::vector<int>& hidden, int outputs) {
  const std::vector<int> sizes = LayerSizes(inputs, hidden, outputs);
  double count = 0;
  for (std::size_t l = 0; l + 1 < sizes.size(); ++l) count += (sizes[l] + 1.0) * sizes[l + 1];
  return count;
}

struct LearnerSize {
  double bytes;
  std::string keys;  // the config keys that set it
};

// What a learner will hold, before any of it is allocated: every network five times (online,
// target or old copy, gradient, Adam's two moments) and its buffer (per transition two
// observations, an action and a few scalars; floats for TD3's replay, doubles elsewhere).
LearnerSize SizeOf(const TrainConfig& c, int obs_dim) {
  constexpr double kCopies = 5;
  switch (c.algorithm) {
    case Algorithm::kTd3:
      return {
          kCopies * 4 *
                  (ParameterCount(obs_dim, c.td3.actor_hidden, kActionSize) +
                   2 * ParameterCount(obs_dim + kActionSize, c.td3.critic_hidden, 1)) +
              static_cast<double>(c.replay.capacity) * ((2.0 * obs_dim + kActionSize + 4) * 4 + 16),
          "replay.capacity, td3.actor_hidden, td3.critic_hidden"};
    case Algorithm::kPpo:
      return {kCopies * 8 *
                      (ParameterCount(obs_dim, c.ppo.actor_hidden, kActionSize) +
                       ParameterCount(obs_dim, c.ppo.value_hidden, 1)) +
                  c.ppo.rollout_steps * (2.0 * obs_dim + 2 * kActionSize + 8) * 8,
              "ppo.rollout_steps, ppo.actor_hidden, ppo.value_hidden"};
    case Algorithm::kSsrl:
      break;
  }
  return {kCopies * 8 * ParameterCount(obs_dim, c.ssrl.hidden, kActionSize) +
              c.ssrl.buffer_transitions * (2.0 * obs_dim + kActionSize + 4) * 8,
          "ssrl.buffer_transitions, ssrl.hidden"};
}

double PhysicalMemoryBytes() {
  return static_cast<double>(::sysconf(_SC_PHYS_PAGES)) *
         static_cast<double>(::sysconf(_SC_PAGE_SIZE));
}

std::unique_ptr<Learner> MakeLearnerOfItsKind(const TrainConfig& config,
                                              const PoseRegulationEnv& env) {
  const int obs_dim = env.ObservationSize();
  switch (config.algorithm) {
    case Algorithm::kTd3:
      return MakeTd3Learner(config, env);
    case Algorithm::kPpo:
      return MakePpoLearner(config, obs_dim);
    case Algorithm::kSsrl:
      break;
  }
  return MakeSsrlLearner(config, obs_dim);
}

}  // namespace

std::unique_ptr<Learner> MakeLearner(const TrainConfig& config, const PoseRegulationEnv& env) {
  // Refused before allocating: with Linux's overcommit a too large buffer may well be
  // allocated, and the run killed hours later when filling it reaches the machine's memory.
  const LearnerSize size = SizeOf(config, env.ObservationSize());
  const double memory = PhysicalMemoryBytes();
  if (memory > 0 && size.bytes > memory) {
    char need[96];
    std::snprintf(need, sizeof need, "%.3g GB, more than this machine's %.3g GB", size.bytes / 1e9,
                  memory / 1e9);
    throw ConfigError("config: " + size.keys + ": the learner would need " + need);
  }
  try {
    return MakeLearnerOfItsKind(config, env);
  } catch (const std::bad_alloc&) {
    throw ConfigError("config: " + size.keys + ": out of memory allocating the learner (" +
                      std::to_string(static_cast<long long>(size.bytes / 1e6)) + " MB)");
  }
}

}  // namespace serl
