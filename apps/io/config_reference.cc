#include "serl/io/config_reference.h"

#include <cstdio>
#include <map>
#include <sstream>

#include "serl/io/config_error.h"
#include "serl/io/train_config.h"

namespace serl {
namespace {

// One line of meaning per key of a training config, as docs/config-keys.md prints it. The keys,
// defaults and ranges come from VisitTrainConfig and Validate; ConfigKeyMeaningsProblem checks
// that this table names exactly those keys.
const std::map<std::string, std::string>& Meanings() {
  static const std::map<std::string, std::string> meanings = {
      {"preset", "the shipped preset this config is (data/configs/NAME.yaml)"},
      {"description", "one line saying what the preset is"},
      {"sim", "the simulator: ode or kinematic"},
      {"seed", "seed of every random draw of the run"},
      {"episodes", "training episodes"},
      {"robot", "the robot file the controller believes (under data/ or a path)"},
      {"env.control_dt_s", "control period: one policy step"},
      {"env.max_steps", "steps before an episode is truncated"},
      {"env.success_distance_m", "ε_lin, the success tolerance of the distance"},
      {"env.success_angle_rad", "ε_ang, the success tolerance of the heading"},
      {"env.wheel_reference",
       "what each wheel's velocity is compared with in the observation and eq. (1): the ideal "
       "CoM velocity (com, the paper) or the wheel's own velocity of the ideal twist (ik)"},
      {"env.observation", "paper (14 values) or paper_steer (+ sin, cos of the 4 steer angles)"},
      {"env.observation_clip", "every observation value is clipped to ± this"},
      {"env.previous_action", "the previous step's action appended to the observation"},
      {"env.pose_estimate", "the pose the controller uses: measured, or filtered (eq. K8)"},
      {"env.pose_filter_gain", "g of the pose filter (K8): the share of the sensor per step"},
      {"env.stop_tolerance_scale",
       "the controller stops at this fraction of the success tolerances"},
      {"env.stop_checks_measurement",
       "the stop also needs the measured pose inside the success tolerances (a filtered "
       "estimate lags slipping wheels)"},
      {"env.ideal.slow_down_distance_m", "the ideal reference slows down within this distance"},
      {"env.ideal.slow_down_angle_rad", "the ideal yaw rate slows down within this angle"},
      {"env.steer_average_steps", "stage steer_average: binomial mean of the last N steerings"},
      {"env.steer_filter_gain", "stage steer_filter: α of a first-order steering filter"},
      {"env.action_speed_gain", "stage decode: g, a wheel is told clip(g a, −1, 1) v_max"},
      {"env.wheel_commands",
       "stage rigid_twist: independent wheels, rigid (their least-squares twist) or "
       "rigid_paced (that twist at the fastest commanded speed)"},
      {"env.drive_while_steering",
       "stage steer_then_drive: wheels drive while they steer (A2, no contact point dragged past "
       "the limit), not times the cosine (A1)"},
      {"env.steer_deadband_rad", "stage steer_deadband: steer held within this angle"},
      {"env.steer_deadband_cross_speed",
       "stage steer_deadband: steer held while the cross-track speed is within this × v_max"},
      {"env.reward.linear", "weight of d_lin in eq. (1)"},
      {"env.reward.angular", "weight of d_ang in eq. (1)"},
      {"env.reward.wheel_velocity", "weight of the wheel velocity error in eq. (1)"},
      {"env.reward.yaw_rate", "weight of the yaw rate error in eq. (1)"},
      {"env.reward.steer_change", "price per radian of commanded steering change (ours)"},
      {"env.reward.step_cost", "cost per step until the goal set (ours)"},
      {"env.reward.time_lost", "weight of each step's fraction lost against eq. (K10) (ours)"},
      {"plant.robot", "the simulated robot's file, when it is not the believed one"},
      {"plant.radius_scale.fl", "simulated fl wheel radius over the file's"},
      {"plant.radius_scale.fr", "simulated fr wheel radius over the file's"},
      {"plant.radius_scale.rl", "simulated rl wheel radius over the file's"},
      {"plant.radius_scale.rr", "simulated rr wheel radius over the file's"},
      {"plant.steer_offset_rad.fl", "simulated fl encoder offset beyond the file's"},
      {"plant.steer_offset_rad.fr", "simulated fr encoder offset beyond the file's"},
      {"plant.steer_offset_rad.rl", "simulated rl encoder offset beyond the file's"},
      {"plant.steer_offset_rad.rr", "simulated rr encoder offset beyond the file's"},
      {"plant.drive_torque_scale.fl", "fl drive torque over the file's (0: a dead motor)"},
      {"plant.drive_torque_scale.fr", "fr drive torque over the file's (0: a dead motor)"},
      {"plant.drive_torque_scale.rl", "rl drive torque over the file's (0: a dead motor)"},
      {"plant.drive_torque_scale.rr", "rr drive torque over the file's (0: a dead motor)"},
      {"plant.friction_scale", "ground friction over the nominal"},
      {"plant.torque_limited_acceleration",
       "kinematic simulator: the body's velocity changes no faster than the drive torque moves "
       "the robot's mass"},
      {"plant.pose_noise_m", "pose sensor noise, 1σ, of x and y"},
      {"plant.pose_noise_rad", "pose sensor noise, 1σ, of the heading"},
      {"plant.steer_noise_rad", "steering encoder noise, 1σ"},
      {"plant.spin_noise_radps", "spin encoder noise, 1σ"},
      {"plant.randomize.radius_scale", "per training episode: radius scales drawn within ± this"},
      {"plant.randomize.steer_offset_rad", "per training episode: offsets drawn within ± this"},
      {"plant.randomize.friction_scale", "per training episode: friction drawn within ± this"},
      {"plant.randomize.pose_noise_m", "per training episode: extra pose noise up to this"},
      {"plant.randomize.pose_noise_rad", "per training episode: extra heading noise up to this"},
      {"plant.randomize.steer_noise_rad", "per training episode: extra steer noise up to this"},
      {"plant.randomize.spin_noise_radps", "per training episode: extra spin noise up to this"},
      {"plant.randomize.dead_motor_probability",
       "per training episode: the chance of one dead drive motor"},
      {"analytic.position_gain_per_s", "k_p of the analytic law (A1, A2)"},
      {"analytic.heading_gain_per_s", "k_θ of the analytic law (A1, A2)"},
      {"analytic.law", "proportional (A1) or screw (A2)"},
      {"residual.enabled", "the policy's action is a residual on the analytic law's"},
      {"residual.scale", "the residual's scale"},
      {"ode.physics_dt_s", "ODE's step"},
      {"ode.friction", "ODE's contact friction coefficient μ"},
      {"ode.contact_stiffness_npm", "contact spring"},
      {"ode.contact_damping_nspm", "contact damper"},
      {"ode.steer_gain_per_s", "proportional gain of the simulated steering servo"},
      {"algorithm", "td3, ppo or ssrl"},
      {"td3.actor_hidden", "the actor's hidden layer widths"},
      {"td3.critic_hidden", "each critic's hidden layer widths"},
      {"td3.actor_lr", "Adam's learning rate of the actor"},
      {"td3.critic_lr", "Adam's learning rate of the critics"},
      {"td3.gamma", "discount"},
      {"td3.tau", "Polyak factor of the target networks"},
      {"td3.batch_size", "transitions per update"},
      {"td3.policy_delay", "critic updates per actor update"},
      {"td3.target_noise", "σ of the target policy smoothing"},
      {"td3.target_noise_clip", "clip of the target policy smoothing noise"},
      {"td3.n_step", "n of n-step returns"},
      {"td3.critic_layer_norm", "layer normalization in the critics' hidden layers"},
      {"td3.caps_temporal_weight", "CAPS: weight of the temporal smoothness term"},
      {"td3.caps_spatial_weight", "CAPS: weight of the spatial smoothness term"},
      {"td3.caps_spatial_sigma", "CAPS: σ of the spatial term's neighbouring observations"},
      {"td3.actor_zero_last_layer", "the actor's last layer starts at zero (residual: the base)"},
      {"ppo.actor_hidden", "the policy's hidden layer widths"},
      {"ppo.value_hidden", "the value network's hidden layer widths"},
      {"ppo.lr", "Adam's learning rate"},
      {"ppo.gamma", "discount"},
      {"ppo.gae_lambda", "λ of GAE"},
      {"ppo.clip_range", "ε of the clipped objective"},
      {"ppo.rollout_steps", "steps per rollout"},
      {"ppo.minibatch_size", "samples per minibatch"},
      {"ppo.epochs", "passes over each rollout"},
      {"ppo.value_coef", "weight of the value loss"},
      {"ppo.entropy_coef", "weight of the entropy bonus"},
      {"ppo.max_grad_norm", "gradient norm clip"},
      {"ppo.log_std_init", "initial log σ of the Gaussian policy"},
      {"ppo.normalize_observations", "running observation normalization"},
      {"ppo.caps_temporal_weight", "CAPS: weight of the temporal smoothness term"},
      {"ppo.caps_spatial_weight", "CAPS: weight of the spatial smoothness term"},
      {"ppo.caps_spatial_sigma", "CAPS: σ of the spatial term's neighbouring observations"},
      {"ssrl.hidden", "the imitation policy's hidden layer widths"},
      {"ssrl.lr", "Adam's learning rate"},
      {"ssrl.buffer_transitions", "transitions of the best episodes kept"},
      {"ssrl.updates_per_episode", "imitation updates per episode"},
      {"ssrl.batch_size", "transitions per update"},
      {"replay.capacity", "transitions the replay buffer holds"},
      {"replay.prioritized", "prioritized experience replay"},
      {"replay.alpha", "α of the priorities"},
      {"replay.beta", "initial β of the importance weights"},
      {"replay.beta_anneal_samples", "samples over which β anneals to 1"},
      {"replay.priority_epsilon", "added to every priority"},
      {"relabel.strategy", "goal relabeling: none, future or final"},
      {"relabel.ratio", "relabeled goals per transition"},
      {"noise.kind", "exploration: gaussian, episodic (the paper's) or none"},
      {"noise.sigma", "σ of the exploration noise"},
      {"noise.decay", "the episodic noise's scale decays by this per episode"},
      {"noise.min_scale", "the episodic noise's scale stays above this"},
      {"curriculum.difficulty_manager", "the Difficulty Manager (off: uniform goals)"},
      {"curriculum.initial_distance_m", "level 1's goal distance"},
      {"curriculum.distance_step_m", "goal distance added per level"},
      {"curriculum.initial_angle_rad", "level 1's goal angle"},
      {"curriculum.angle_step_rad", "goal angle added per level"},
      {"curriculum.max_goal_distance_m", "the farthest goal"},
      {"curriculum.skew_shape", "shape of the skewed distribution of goals within a level"},
      {"curriculum.spread_fraction", "share of the level's range the goals spread over"},
      {"curriculum.window", "episodes in the evaluator's window"},
      {"curriculum.eta", "η: the failure rate below which a level is evaluated"},
      {"curriculum.evaluation_goals", "goals of a level's evaluation"},
      {"curriculum.pass_fraction", "share of them that passes the level"},
      {"curriculum.clear_window_after_failure", "the window restarts after a failed evaluation"},
      {"curriculum.serious_failure_margin", "eq. (2)'s margin of a serious failure"},
      {"curriculum.serious_failure_rule",
       "how eq. (2)'s SF reads: worst_component, both_components or farther_than_start"},
      {"curriculum.evaluation_goal_distribution", "evaluation goals: uniform or levels_reached"},
      {"training.random_steps", "steps of uniform random actions first"},
      {"training.learning_starts", "steps before the first update"},
      {"training.train_every_steps", "steps between update rounds"},
      {"training.gradient_steps", "updates per round"},
      {"training.checkpoint_every_episodes", "episodes between checkpoints"},
      {"training.save_every_episodes", "episodes between saved models"},
      {"training.test_goals", "the goal file of the test protocol"},
      {"training.best_model",
       "best.model: earliest (highest success) or fastest (then fewest median steps)"},
      {"training.progress_every_episodes", "episodes between progress lines"},
      {"training.threads", "threads of the update (0: all cores); never changes a result"},
  };
  return meanings;
}

// Each key's type and default, in the order VisitTrainConfig names them.
class Defaults final : public ConfigVisitor {
 public:
  struct Key {
    std::string name, type, value;
  };
  std::vector<Key> keys;

  void Field(std::string_view key, double* v) override { Add(key, "number", Number(*v)); }
  void Field(std::string_view key, int* v) override { Add(key, "integer", std::to_string(*v)); }
  void Field(std::string_view key, std::int64_t* v) override {
    Add(key, "integer", std::to_string(*v));
  }
  void Field(std::string_view key, bool* v) override {
    Add(key, "true or false", *v ? "true" : "false");
  }
  void Field(std::string_view key, std::string* v) override {
    Add(key, "text", v->empty() ? "(empty)" : *v);
  }
  void Field(std::string_view key, std::vector<int>* v) override {
    std::string text = "[";
    for (std::size_t i = 0; i < v->size(); ++i) text += (i ? ", " : "") + std::to_string((*v)[i]);
    Add(key, "list of integers", text + "]");
  }
  void Section(std::string_view key, const std::function<void()>& body) override {
    prefix_.push_back(std::string(key) + ".");
    body();
    prefix_.pop_back();
  }
  [[noreturn]] void Fail(std::string_view, const std::string& message) override {
    throw std::logic_error(message);
  }

 private:
  static std::string Number(double v) {
    char text[32];
    std::snprintf(text, sizeof text, "%g", v);
    return text;
  }
  void Add(std::string_view key, std::string type, std::string value) {
    std::string name;
    for (const std::string& p : prefix_) name += p;
    keys.push_back({name + std::string(key), std::move(type), std::move(value)});
  }
  std::vector<std::string> prefix_;
};

// YAML text that sets the dotted key to `value`.
std::string YamlSetting(const std::string& dotted, const std::string& value) {
  std::string text, indent;
  std::size_t start = 0;
  for (std::size_t dot; (dot = dotted.find('.', start)) != std::string::npos; start = dot + 1) {
    text += indent + dotted.substr(start, dot - start) + ":\n";
    indent += "  ";
  }
  return text + indent + dotted.substr(start) + ": " + value + "\n";
}

// What Validate (or the enum's parser) says the key accepts, from its message on a value it must
// refuse: "a number in [0.001, 1]", "one of com, ik"; "any" when it takes both probes.
std::string AcceptedRange(const Defaults::Key& key) {
  std::vector<std::string> probes;
  if (key.type == "number") probes = {"-1e300", "1e300"};
  if (key.type == "integer") probes = {"-2000000000", "2000000000"};
  if (key.type == "text") probes = {"'?'"};
  std::string range = key.type == "text"     ? "any text"
                      : key.type == "number" ? "any number"
                                             : key.type;
  for (const std::string& probe : probes) {
    TrainConfig config;
    try {
      ApplyTrainConfigText(YamlSetting(key.name, probe), "probe", &config);
    } catch (const ConfigError& e) {
      const std::string message = e.what();
      const std::string marker = key.name + ": expected ";
      const std::size_t at = message.find(marker);
      if (at == std::string::npos) continue;  // refused for another key's sake
      const std::size_t from = at + marker.size();
      return message.substr(from, message.find(", got", from) - from);
    }
  }
  return range;
}

}  // namespace

std::string ConfigKeyMeaningsProblem() {
  Defaults defaults;
  TrainConfig config;
  VisitTrainConfig(defaults, &config);
  std::map<std::string, std::string> unnamed = Meanings();
  std::string problem;
  for (const Defaults::Key& key : defaults.keys)
    if (unnamed.erase(key.name) == 0) problem += "no meaning for key " + key.name + "; ";
  for (const auto& [key, meaning] : unnamed) problem += "a meaning for no key: " + key + "; ";
  return problem;
}

std::string ConfigKeysMarkdown() {
  Defaults defaults;
  TrainConfig config;
  VisitTrainConfig(defaults, &config);
  std::ostringstream md;
  md << "# Config keys\n\n"
     << "Every key of a training config (`serl train --config`, data/configs/*.yaml), with the\n"
     << "default a key takes when no preset or file sets it and what it accepts. Generated from\n"
     << "the config's visitor and its checks (apps/io/config_reference.cc); the test\n"
     << "`docs/config-keys.md is what the config visitors say` fails when it is stale and\n"
     << "rewrites it with SERL_REGENERATE_DOCS=1. The env: keys are the controller's\n"
     << "(docs/control.md \"The controller\"), but for max_steps and reward.\n\n"
     << "| key | default | accepts | meaning |\n|---|---|---|---|\n";
  for (const Defaults::Key& key : defaults.keys) {
    const auto meaning = Meanings().find(key.name);
    md << "| `" << key.name << "` | " << key.value << " | " << AcceptedRange(key) << " | "
       << (meaning == Meanings().end() ? "" : meaning->second) << " |\n";
  }
  return md.str();
}

}  // namespace serl
