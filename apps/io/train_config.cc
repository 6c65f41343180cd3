#include "serl/io/train_config.h"

#include <algorithm>
#include <filesystem>
#include <limits>
#include <utility>

#include "serl/base/enum_names.h"
#include "serl/base/validate.h"
#include "serl/io/config_error.h"
#include "serl/io/data_paths.h"
#include "serl/io/gains_file.h"
#include "serl/io/plant_file.h"
#include "serl/io/policy_provenance.h"
#include "serl/io/yaml_config.h"

namespace serl {
namespace {

// Prefixes a sub-config's Validate error with its section.
bool ValidateSection(std::string* error, const std::string& section, bool ok,
                     const std::string& sub_error) {
  if (!ok && error != nullptr) *error = section + "." + sub_error;
  return ok;
}

// td3's and ppo's keys of CAPS, flat in their sections.
void VisitCaps(ConfigVisitor& v, CapsConfig* caps) {
  v.Field("caps_temporal_weight", &caps->temporal_weight);
  v.Field("caps_spatial_weight", &caps->spatial_weight);
  v.Field("caps_spatial_sigma", &caps->spatial_sigma);
}

template <typename C>
bool ValidateSub(std::string* error, const std::string& section, const C& config) {
  std::string sub;
  return ValidateSection(error, section, config.Validate(&sub), sub);
}

void Apply(YamlReader reader, TrainConfig* config) {
  ReadValidated(std::move(reader), YamlReader::Presence::kOptional, VisitTrainConfig, config);
}

constexpr EnumNames<Algorithm, 3> kAlgorithmNames{
    {{Algorithm::kTd3, "td3"}, {Algorithm::kPpo, "ppo"}, {Algorithm::kSsrl, "ssrl"}}};

constexpr EnumNames<RelabelStrategy, 3> kRelabelNames{{{RelabelStrategy::kNone, "none"},
                                                       {RelabelStrategy::kFuture, "future"},
                                                       {RelabelStrategy::kFinal, "final"}}};

constexpr EnumNames<BestModelRule, 2> kBestModelNames{
    {{BestModelRule::kEarliest, "earliest"}, {BestModelRule::kFastest, "fastest"}}};

}  // namespace

std::string_view ToString(BestModelRule rule) { return NameOf(kBestModelNames, rule); }
bool Parse(std::string_view name, BestModelRule* rule) {
  return ValueOf(kBestModelNames, name, rule);
}

std::string_view ToString(RelabelStrategy strategy) { return NameOf(kRelabelNames, strategy); }
bool Parse(std::string_view name, RelabelStrategy* strategy) {
  return ValueOf(kRelabelNames, name, strategy);
}

bool RelabelConfig::Validate(std::string* error) const {
  return CheckInRange(error, "ratio", ratio, 1, 64);
}

std::string_view ToString(Algorithm algorithm) { return NameOf(kAlgorithmNames, algorithm); }
bool Parse(std::string_view name, Algorithm* algorithm) {
  return ValueOf(kAlgorithmNames, name, algorithm);
}

bool TrainingLoopConfig::Validate(std::string* error) const {
  // A run's steps are at most what the largest replay buffer holds (1e8); more than 64 updates
  // per environment step would spend hours on a handful of transitions.
  return CheckInRange(error, "random_steps", static_cast<double>(random_steps), 0, 1e8) &&
         CheckInRange(error, "learning_starts", static_cast<double>(learning_starts), 1, 1e8) &&
         CheckInRange(error, "train_every_steps", train_every_steps, 1, 1e6) &&
         CheckInRange(error, "gradient_steps", gradient_steps, 0, 64) &&
         CheckInRange(error, "checkpoint_every_episodes", checkpoint_every_episodes, 1, 1e9) &&
         CheckInRange(error, "save_every_episodes", save_every_episodes, 1, 1e9) &&
         CheckInRange(error, "progress_every_episodes", progress_every_episodes, 1, 1e9) &&
         CheckInRange(error, "threads", threads, 0, 1024);
}

bool TrainConfig::Validate(std::string* error) const {
  if (sim != "ode" && sim != "kinematic") {
    if (error != nullptr) *error = "sim: expected ode or kinematic, got '" + sim + "'";
    return false;
  }
  if (algorithm == Algorithm::kPpo && noise.kind == NoiseKind::kGaussian) {
    if (error != nullptr)
      *error =
          "noise.kind: PPO explores with its own Gaussian policy; expected none or episodic "
          "(the episodic noise shifts the policy's mean)";
    return false;
  }
  if (relabel.strategy != RelabelStrategy::kNone &&
      (algorithm != Algorithm::kTd3 || residual.enabled)) {
    if (error != nullptr)
      *error =
          "relabel.strategy: goal relabeling needs an off-policy learner that sees the whole "
          "action (algorithm td3, residual.enabled false): a residual's action depended on the "
          "goal through its base";
    return false;
  }
  // The YAML and the command line read a seed as a signed integer; a negative one would
  // wrap to 2^64 − n and be recorded so.
  if (seed > static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max())) {
    if (error != nullptr)
      *error = "seed: expected an integer in [0, 2^63), got " +
               std::to_string(static_cast<std::int64_t>(seed));
    return false;
  }
  return CheckInRange(error, "episodes", episodes, 1, 1e8) && ValidateSub(error, "env", env) &&
         ValidateSub(error, "plant", plant.options) &&
         ValidateSub(error, "plant.randomize", plant.randomize) && RandomizationFits(error) &&
         ValidateSub(error, "analytic", analytic) && ValidateSub(error, "residual", residual) &&
         ValidateSub(error, "ode", ode) && ValidateSub(error, "td3", td3) &&
         ValidateSub(error, "ppo", ppo) && ValidateSub(error, "ssrl", ssrl) &&
         ValidateSub(error, "replay", replay) && ValidateSub(error, "relabel", relabel) &&
         ValidateSub(error, "noise", noise) && ValidateSub(error, "curriculum", goals) &&
         ValidateSub(error, "curriculum", evaluator) &&
         ValidateSub(error, "curriculum", Classifier()) && ValidateSub(error, "training", training);
}

bool TrainConfig::RandomizationFits(std::string* error) const {
  std::string why;
  if (plant.randomize.ValidateAround(plant.options, &why)) return true;
  if (error != nullptr) *error = "plant.randomize: " + why;
  return false;
}

ClassifierConfig TrainConfig::Classifier() const {
  return {env.success_distance_m, env.success_angle_rad, serious_failure_margin,
          serious_failure_rule};
}

void VisitTrainConfig(ConfigVisitor& v, TrainConfig* c) {
  v.Field("preset", &c->preset);
  v.Field("description", &c->description);
  v.Field("sim", &c->sim);
  std::int64_t seed = static_cast<std::int64_t>(c->seed);
  v.Field("seed", &seed);
  c->seed = static_cast<std::uint64_t>(seed);
  v.Field("episodes", &c->episodes);
  v.Field("robot", &c->robot);
  v.Section("env", [&] { VisitEnvConfig(v, &c->env); });
  v.Section("plant", [&] {
    v.Field("robot", &c->plant.robot);
    VisitPlantOptions(v, &c->plant.options);
    v.Section("randomize", [&] {
      PlantRandomization& r = c->plant.randomize;
      v.Field("radius_scale", &r.radius_scale);
      v.Field("steer_offset_rad", &r.steer_offset_rad);
      v.Field("friction_scale", &r.friction_scale);
      v.Field("pose_noise_m", &r.pose_noise_m);
      v.Field("pose_noise_rad", &r.pose_noise_rad);
      v.Field("steer_noise_rad", &r.steer_noise_rad);
      v.Field("spin_noise_radps", &r.spin_noise_radps);
      v.Field("dead_motor_probability", &r.dead_motor_probability);
    });
  });
  v.Section("analytic", [&] { VisitAnalyticGains(v, &c->analytic); });
  v.Section("residual", [&] { VisitResidualConfig(v, &c->residual); });
  v.Section("ode", [&] {
    OdeConfig& o = c->ode;
    v.Field("physics_dt_s", &o.physics_dt_s);
    v.Field("friction", &o.friction);
    v.Field("contact_stiffness_npm", &o.contact_stiffness_npm);
    v.Field("contact_damping_nspm", &o.contact_damping_nspm);
    v.Field("steer_gain_per_s", &o.steer_gain_per_s);
  });
  EnumField(v, "algorithm", &c->algorithm, "td3, ppo, ssrl");
  v.Section("td3", [&] {
    Td3Config& t = c->td3;
    v.Field("actor_hidden", &t.actor_hidden);
    v.Field("critic_hidden", &t.critic_hidden);
    v.Field("actor_lr", &t.actor_optimizer.learning_rate);
    v.Field("critic_lr", &t.critic_optimizer.learning_rate);
    v.Field("gamma", &t.gamma);
    v.Field("tau", &t.tau);
    v.Field("batch_size", &t.batch_size);
    v.Field("policy_delay", &t.policy_delay);
    v.Field("target_noise", &t.target_noise);
    v.Field("target_noise_clip", &t.target_noise_clip);
    v.Field("n_step", &t.n_step);
    v.Field("critic_layer_norm", &t.critic_layer_norm);
    VisitCaps(v, &t.caps);
    v.Field("actor_zero_last_layer", &t.actor_zero_last_layer);
  });
  v.Section("ppo", [&] {
    PpoConfig& p = c->ppo;
    v.Field("actor_hidden", &p.actor_hidden);
    v.Field("value_hidden", &p.value_hidden);
    v.Field("lr", &p.optimizer.learning_rate);
    v.Field("gamma", &p.gamma);
    v.Field("gae_lambda", &p.gae_lambda);
    v.Field("clip_range", &p.clip_range);
    v.Field("rollout_steps", &p.rollout_steps);
    v.Field("minibatch_size", &p.minibatch_size);
    v.Field("epochs", &p.epochs);
    v.Field("value_coef", &p.value_coef);
    v.Field("entropy_coef", &p.entropy_coef);
    v.Field("max_grad_norm", &p.max_grad_norm);
    v.Field("log_std_init", &p.log_std_init);
    v.Field("normalize_observations", &p.normalize_observations);
    VisitCaps(v, &p.caps);
  });
  v.Section("ssrl", [&] {
    SsrlConfig& s = c->ssrl;
    v.Field("hidden", &s.hidden);
    v.Field("lr", &s.optimizer.learning_rate);
    v.Field("buffer_transitions", &s.buffer_transitions);
    v.Field("updates_per_episode", &s.updates_per_episode);
    v.Field("batch_size", &s.batch_size);
  });
  v.Section("replay", [&] {
    ReplayConfig& r = c->replay;
    v.Field("capacity", &r.capacity);
    v.Field("prioritized", &r.prioritized);
    v.Field("alpha", &r.alpha);
    v.Field("beta", &r.beta);
    v.Field("beta_anneal_samples", &r.beta_anneal_samples);
    v.Field("priority_epsilon", &r.priority_epsilon);
  });
  v.Section("relabel", [&] {
    EnumField(v, "strategy", &c->relabel.strategy, "none, future, final");
    v.Field("ratio", &c->relabel.ratio);
  });
  v.Section("noise", [&] {
    NoiseConfig& n = c->noise;
    EnumField(v, "kind", &n.kind, "gaussian, episodic, none");
    v.Field("sigma", &n.sigma);
    v.Field("decay", &n.decay);
    v.Field("min_scale", &n.min_scale);
  });
  v.Section("curriculum", [&] {
    GoalGeneratorConfig& g = c->goals;
    EvaluatorConfig& e = c->evaluator;
    v.Field("difficulty_manager", &g.difficulty_manager);
    v.Field("initial_distance_m", &g.initial_distance_m);
    v.Field("distance_step_m", &g.distance_step_m);
    v.Field("initial_angle_rad", &g.initial_angle_rad);
    v.Field("angle_step_rad", &g.angle_step_rad);
    v.Field("max_goal_distance_m", &g.max_goal_distance_m);
    v.Field("skew_shape", &g.skew_shape);
    v.Field("spread_fraction", &g.spread_fraction);
    v.Field("window", &e.window);
    v.Field("eta", &e.eta);
    v.Field("evaluation_goals", &e.evaluation_goals);
    v.Field("pass_fraction", &e.pass_fraction);
    v.Field("clear_window_after_failure", &e.clear_window_after_failure);
    v.Field("serious_failure_margin", &c->serious_failure_margin);
    EnumField(v, "serious_failure_rule", &c->serious_failure_rule,
              "worst_component, both_components, farther_than_start");
    EnumField(v, "evaluation_goal_distribution", &g.evaluation, "uniform, levels_reached");
  });
  v.Section("training", [&] {
    TrainingLoopConfig& l = c->training;
    v.Field("random_steps", &l.random_steps);
    v.Field("learning_starts", &l.learning_starts);
    v.Field("train_every_steps", &l.train_every_steps);
    v.Field("gradient_steps", &l.gradient_steps);
    v.Field("checkpoint_every_episodes", &l.checkpoint_every_episodes);
    v.Field("save_every_episodes", &l.save_every_episodes);
    v.Field("test_goals", &l.test_goals);
    EnumField(v, "best_model", &l.best_model, "earliest, fastest");
    v.Field("progress_every_episodes", &l.progress_every_episodes);
    v.Field("threads", &l.threads);
  });
}

void ApplyTrainConfigFile(const std::string& path, TrainConfig* config) {
  Apply(YamlReader::FromFile(path), config);
}

void ApplyTrainConfigText(const std::string& text, const std::string& name, TrainConfig* config) {
  Apply(YamlReader::FromString(text, name), config);
}

void ApplyTrainConfigSection(const std::string& text, const std::string& name,
                             const std::string& key, TrainConfig* config) {
  YamlReader document = YamlReader::FromString(text, name);
  Apply(document.Map(key), config);
}

TrainConfig PolicyTrainConfig(const Policy& policy, const std::string& policy_path) {
  // The counts of how it was made are whole numbers, as serl writes them.
  for (const auto& [key, value] : PolicyProvenanceFacts(policy.provenance)) {
    const bool count = key == "episode" || key == "env_steps" || key == "level" || key == "seed";
    if (count && (value.empty() || value.size() > 19 ||
                  value.find_first_not_of("0123456789") != std::string::npos))
      throw ConfigError(policy_path + " (provenance): serl_policy." + key +
                        ": expected a whole number below 10^19, got '" + value + "'");
  }
  TrainConfig config;
  ApplyTrainConfigSection(policy.provenance, policy_path + " (provenance)", "config", &config);
  return config;
}

std::vector<std::string> ShippedPresets() {
  std::vector<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(DataPath("configs"))) {
    if (entry.path().extension() == ".yaml") names.push_back(entry.path().stem().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

TrainConfig LoadPresetWithConfig(const std::string& preset, bool preset_given,
                                 const std::string& config_path) {
  if (config_path.empty()) return LoadPreset(preset);
  // A file that says `preset: residual` means to change the residual preset; building it on
  // `ours` instead would train something else under that name without a word.
  YamlReader file = YamlReader::FromFile(config_path);
  std::string named;
  file.Read("preset", &named, YamlReader::Presence::kOptional);
  std::string base = preset;
  const std::vector<std::string> shipped = ShippedPresets();
  if (named != preset && std::find(shipped.begin(), shipped.end(), named) != shipped.end()) {
    if (preset_given)
      throw ConfigError(config_path + ": preset: the file builds on the shipped preset '" + named +
                        "' but --preset says '" + preset + "'; give one of the two");
    base = named;
  }
  TrainConfig config = LoadPreset(base);
  Apply(std::move(file), &config);  // parsed once
  return config;
}

TrainConfig LoadPreset(const std::string& name) {
  TrainConfig config;
  const std::string path = DataPath("configs/" + name + ".yaml");
  ApplyTrainConfigFile(path, &config);
  if (config.preset != name)
    throw ConfigError(path + ": preset: the file names itself '" + config.preset + "'");
  return config;
}

std::string TrainConfigText(const TrainConfig& config) {
  return ConfigText(VisitTrainConfig, config);
}

}  // namespace serl
