#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "serl/agents/action_noise.h"
#include "serl/agents/analytic_controller.h"
#include "serl/agents/checkpoint.h"
#include "serl/agents/ppo.h"
#include "serl/agents/replay_buffer.h"
#include "serl/agents/ssrl.h"
#include "serl/agents/td3.h"
#include "serl/base/config_visitor.h"
#include "serl/control/env_config.h"
#include "serl/curriculum/difficulty_evaluator.h"
#include "serl/curriculum/episode_classifier.h"
#include "serl/curriculum/goal_generator.h"
#include "serl/dynamics/plant_randomization.h"
#include "serl/io/sim_kind.h"

namespace serl {

// Which of a run's saved models the test protocol keeps as best.model: the paper's, the highest
// success on the test goals (the earliest of equals); or, for presets priced by time, the
// fastest of those (fewest median steps to the goal, then fewest steering reversals, then the
// earliest).
enum class BestModelRule { kEarliest, kFastest };
std::string_view ToString(BestModelRule rule);
bool Parse(std::string_view name, BestModelRule* rule);

// How the loop joins environment, agent, noise and curriculum.
struct TrainingLoopConfig {
  // Uniform random actions for the first steps (TD3's start_timesteps); 0: the actor plus its
  // exploration noise from the start, as the paper's episodic noise intends.
  std::int64_t random_steps{0};
  // No gradient update before the buffer holds this many transitions.
  std::int64_t learning_starts{1000};
  // Every train_every_steps environment steps, gradient_steps TD3 updates. (1, 1) is TD3's
  // usual schedule; the other reading of Table I's "actor update rate 125" is (125, 125).
  int train_every_steps{1};
  int gradient_steps{1};
  int checkpoint_every_episodes{25};  // K: a checkpoint to resume from
  // A model every this many episodes, beside those of passed evaluations: the paper does it
  // for the agents without DM; we do it for all, since TD3 can collapse after its last pass.
  int save_every_episodes{500};
  std::string test_goals{"goals/test200.csv"};  // under data/, or a path
  BestModelRule best_model{BestModelRule::kEarliest};
  int progress_every_episodes{10};  // progress lines when stdout is not a terminal
  // Threads of the TD3 update and the test protocol; 0: all cores, up to 2 (the update has two
  // lanes). The results are the same bits for every value.
  int threads{0};

  bool Validate(std::string* error) const;
};

// The environment of training runs: EnvConfig's defaults, but the policy sees the steering
// angles (see below).
inline EnvConfig TrainingEnvDefaults() {
  EnvConfig env;
  env.observation = ObservationLayout::kPaperSteer;
  return env;
}

// The simulated robot: its robot file (empty: the run's own, the one the controller believes)
// and how it differs from that file (mismatch, faults, sensor noise). With a robot of its own,
// runs that believe different robot files (e.g. nominal and calibrated) drive the same robot.
struct PlantConfig {
  std::string robot;  // under data/, or a path
  PlantOptions options;
  PlantRandomization randomize;  // per training episode; evaluations keep `options`
};

// Goal relabeling (Andrychowicz et al. 2017, HER; docs/algorithms.md "Goal relabeling"): at an
// episode's end, each of its steps is stored again toward goals the robot reached in that
// episode: `ratio` goals, each the pose after a random later step (future), or the one pose it
// ended at (final, one copy). TD3 only, and not with residual control.
enum class RelabelStrategy { kNone, kFuture, kFinal };
std::string_view ToString(RelabelStrategy strategy);
bool Parse(std::string_view name, RelabelStrategy* strategy);

struct RelabelConfig {
  RelabelStrategy strategy{RelabelStrategy::kNone};
  int ratio{4};  // HER's k, for future

  bool Validate(std::string* error) const;
};

// The learning algorithm of a run (docs/algorithms.md): the paper's TD3, or the baselines of
// its Fig. 3. The Difficulty Manager and the noise apply to all three.
enum class Algorithm { kTd3, kPpo, kSsrl };
std::string_view ToString(Algorithm algorithm);
bool Parse(std::string_view name, Algorithm* algorithm);

// Everything a training run is made of; a preset (data/configs/<name>.yaml) and a config file
// override the defaults here key by key. The resolved config is written into the run.
struct TrainConfig {
  std::string preset{"ours"};
  std::string description;
  std::string sim{"ode"};
  std::uint64_t seed{1};
  int episodes{1000};
  std::string robot{"robots/default.yaml"};  // under data/, or a path
  // The policy sees the steering angles (paper_steer, 22 values), unlike the paper's 14: on
  // ODE this took ours from 29.5–59.5% to 92.5–97.5% on test200 in 1000 episodes (3 seeds).
  EnvConfig env{TrainingEnvDefaults()};
  PlantConfig plant;
  AnalyticGains analytic;  // the analytic controller: residual RL's base
  ResidualConfig residual;
  OdeConfig ode;
  Algorithm algorithm{Algorithm::kTd3};
  Td3Config td3;
  PpoConfig ppo;
  SsrlConfig ssrl;
  ReplayConfig replay;
  RelabelConfig relabel;
  NoiseConfig noise;
  GoalGeneratorConfig goals;
  EvaluatorConfig evaluator;
  double serious_failure_margin{0.05};  // ε of eq. (2)
  SeriousFailureRule serious_failure_rule{SeriousFailureRule::kBothComponents};
  TrainingLoopConfig training;

  bool Validate(std::string* error) const;
  // Whether every plant plant.randomize can draw is a valid one.
  bool RandomizationFits(std::string* error) const;
  // The classifier uses the environment's tolerances (one goal set for both).
  ClassifierConfig Classifier() const;
};

// The one list of TrainConfig's YAML keys.
void VisitTrainConfig(ConfigVisitor& v, TrainConfig* config);

// Applies a YAML config file (or text) onto `config`, key by key; throws ConfigError naming the
// file, line and key of a malformed, unknown or invalid value.
void ApplyTrainConfigFile(const std::string& path, TrainConfig* config);
void ApplyTrainConfigText(const std::string& text, const std::string& name, TrainConfig* config);
// Applies the mapping under `key` of a YAML document (e.g. a policy's provenance).
void ApplyTrainConfigSection(const std::string& text, const std::string& name,
                             const std::string& key, TrainConfig* config);

// The training config a policy file records in its provenance ("config" section), on top of
// the defaults; errors name `policy_path` (provenance).
TrainConfig PolicyTrainConfig(const Policy& policy, const std::string& policy_path);

// The preset data/configs/<name>.yaml on top of the defaults.
TrainConfig LoadPreset(const std::string& name);
// The names of the presets under data/configs/, sorted.
std::vector<std::string> ShippedPresets();
// `preset` overridden by the config file at `config_path` (if not empty). A file whose own
// `preset` key names another shipped preset builds on that one, unless --preset was given
// (`preset_given`), which is then a ConfigError; any other name only names the run.
TrainConfig LoadPresetWithConfig(const std::string& preset, bool preset_given,
                                 const std::string& config_path);

std::string TrainConfigText(const TrainConfig& config);

}  // namespace serl
