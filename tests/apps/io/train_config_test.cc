#include "serl/io/train_config.h"

#include <algorithm>
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>

#include "serl/io/config_error.h"
#include "serl/io/goal_file.h"
#include "support/temp_paths.h"

namespace serl {
namespace {

std::string ErrorOf(const std::string& text) {
  TrainConfig config;
  try {
    ApplyTrainConfigText(text, "my.yaml", &config);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "no error";
}

TEST_CASE("Every preset loads, and ours is the built-in default", "[apps][config]") {
  const std::vector<std::string> shipped = ShippedPresets();
  for (const char* name : {"ours", "bl", "bl_dm", "bl_epn", "paper", "residual", "ppo", "ppo_tools",
                           "ssrl", "ssrl_tools", "ours_plus", "ours_fast"})
    CHECK(std::find(shipped.begin(), shipped.end(), name) != shipped.end());
  for (const std::string& name : shipped) {
    INFO(name);
    const TrainConfig c = LoadPreset(name);
    CHECK(c.preset == name);
    std::string error;
    CHECK(c.Validate(&error));
  }
  TrainConfig defaults;
  TrainConfig ours = LoadPreset("ours");
  ours.description = defaults.description;
  CHECK(TrainConfigText(ours) == TrainConfigText(defaults));
  CHECK_FALSE(LoadPreset("bl").goals.difficulty_manager);
  CHECK(LoadPreset("bl").noise.kind == NoiseKind::kGaussian);
  CHECK(LoadPreset("bl_dm").goals.difficulty_manager);
  CHECK(LoadPreset("bl_epn").noise.kind == NoiseKind::kEpisodic);
  CHECK(LoadPreset("paper").td3.policy_delay == 125);
  CHECK(LoadPreset("ours_fast").env.ideal.slow_down_distance_m == 0.25);
  CHECK(LoadPreset("ours_plus").env.ideal.slow_down_distance_m == 0.25);
  CHECK(LoadPreset("ours_plus").relabel.strategy == RelabelStrategy::kFuture);
  CHECK(LoadPreset("ours_plus").training.gradient_steps == 4);
  CHECK(LoadPreset("ours_plus").td3.critic_optimizer.learning_rate == 1e-3);
  CHECK(LoadPreset("ours_plus").td3.actor_optimizer.learning_rate == 1e-3);
  CHECK(LoadPreset("ours_deploy").td3.actor_optimizer.learning_rate == 3e-4);
  // Rigid wheels and the paper's observation in ours_plus, paced ones with a speed gain in the
  // deploy preset built on it (with its previous action); the paper's action everywhere else.
  for (const std::string& name : shipped) {
    INFO(name);
    const TrainConfig c = LoadPreset(name);
    const WheelCommandMode expected = name == "ours_plus"     ? WheelCommandMode::kRigid
                                      : name == "ours_deploy" ? WheelCommandMode::kRigidPaced
                                                              : WheelCommandMode::kIndependent;
    CHECK(c.env.wheel_commands == expected);
    if (expected != WheelCommandMode::kIndependent)
      CHECK(c.env.observation == ObservationLayout::kPaper);
    CHECK(c.env.action_speed_gain == (name == "ours_deploy" ? 1.25 : 1.0));
  }
  CHECK(LoadPreset("ours_deploy").env.previous_action);
  CHECK(LoadPreset("ours_deploy").relabel.ratio == LoadPreset("ours_plus").relabel.ratio);
  CHECK(LoadPreset("ours_fast").env.ideal.slow_down_angle_rad ==
        defaults.env.ideal.slow_down_angle_rad);
  CHECK(LoadPreset("ours").algorithm == Algorithm::kTd3);
  for (const char* name : {"ppo", "ppo_tools"})
    CHECK(LoadPreset(name).algorithm == Algorithm::kPpo);
  for (const char* name : {"ssrl", "ssrl_tools"})
    CHECK(LoadPreset(name).algorithm == Algorithm::kSsrl);
  CHECK(LoadPreset("ppo").noise.kind == NoiseKind::kNone);
  CHECK_FALSE(LoadPreset("ssrl").goals.difficulty_manager);
  CHECK(LoadPreset("ppo_tools").goals.difficulty_manager);
  CHECK(LoadPreset("ssrl_tools").noise.kind == NoiseKind::kEpisodic);
  CHECK_THROWS_WITH(LoadPreset("nonesuch"),
                    Catch::Contains("nonesuch.yaml") && Catch::Contains("cannot open"));
}

TEST_CASE("A config file overrides key by key and round-trips", "[apps][config]") {
  TrainConfig c;
  ApplyTrainConfigText("td3:\n  gamma: 0.9\nnoise:\n  kind: gaussian\n", "o.yaml", &c);
  CHECK(c.td3.gamma == 0.9);
  CHECK(c.td3.tau == 0.1);  // untouched
  CHECK(c.noise.kind == NoiseKind::kGaussian);
  c.description = "quotes \" and\nnewlines";
  c.td3.actor_hidden = {64, 32, 16};
  TrainConfig again;
  ApplyTrainConfigText(TrainConfigText(c), "resolved.yaml", &again);
  CHECK(TrainConfigText(again) == TrainConfigText(c));
  CHECK(again.description == c.description);
}

TEST_CASE("A config file naming a shipped preset builds on it", "[apps][config]") {
  const std::filesystem::path dir = testing::FreshTempDir("preset_base");
  const auto write = [&](const std::string& name, const std::string& text) {
    std::ofstream((dir / name).string()) << text;
    return (dir / name).string();
  };
  const std::string on_residual = write("r.yaml", "preset: residual\nepisodes: 7\n");
  const TrainConfig r = LoadPresetWithConfig("ours", false, on_residual);
  CHECK(r.residual.enabled);  // the residual preset's key, not ours'
  CHECK(r.episodes == 7);
  // --preset residual said as well: the same.
  CHECK(TrainConfigText(LoadPresetWithConfig("residual", true, on_residual)) == TrainConfigText(r));
  // --preset ours said explicitly against the file's residual: refused, both named.
  try {
    LoadPresetWithConfig("ours", true, on_residual);
    FAIL("no error");
  } catch (const ConfigError& e) {
    const std::string what = e.what();
    CHECK(what.find("r.yaml") != std::string::npos);
    CHECK(what.find("'residual'") != std::string::npos);
    CHECK(what.find("'ours'") != std::string::npos);
  }
  // A name that is not a shipped preset only names the run.
  const std::string named = write("n.yaml", "preset: my_experiment\nepisodes: 9\n");
  const TrainConfig n = LoadPresetWithConfig("bl", true, named);
  CHECK(n.preset == "my_experiment");
  CHECK(n.noise.kind == NoiseKind::kGaussian);  // bl's
  CHECK_FALSE(LoadPresetWithConfig("ours", false, named).residual.enabled);
  std::filesystem::remove_all(dir);
}

TEST_CASE("Bad config keys and values name the file, the line and the key", "[apps][config]") {
  CHECK_THAT(ErrorOf("td3:\n  gamma: 0.9\n  gama: 0.9\n"),
             Catch::Contains("my.yaml:3: td3.gama: unknown key"));
  CHECK_THAT(ErrorOf("replay:\n  alpha: 2\n"),
             Catch::Contains("my.yaml:2: replay.alpha: expected a number in [0, 1], got 2"));
  CHECK_THAT(ErrorOf("noise:\n  kind: pink\n"),
             Catch::Contains("my.yaml:2: noise.kind") && Catch::Contains("gaussian, episodic"));
  CHECK_THAT(ErrorOf("env:\n  max_steps: many\n"),
             Catch::Contains("my.yaml:2: env.max_steps: expected an integer"));
  CHECK_THAT(ErrorOf("td3:\n  actor_hidden: 512\n"),
             Catch::Contains("td3.actor_hidden") && Catch::Contains("list of integers"));
  CHECK_THAT(ErrorOf("sim: mujoco\n"), Catch::Contains("sim: expected ode or kinematic"));
  CHECK_THAT(ErrorOf("curriculum:\n  window: 0\n"), Catch::Contains("curriculum.window"));
  CHECK_THAT(ErrorOf("td3: 3\n"), Catch::Contains("td3: expected a mapping"));
  CHECK_THAT(ErrorOf("plant:\n  randomize:\n    radius_scale: 0.6\n"),
             Catch::Contains("plant.randomize.radius_scale"));
  CHECK_THAT(ErrorOf("plant:\n  randomize:\n    dead_motor_probabilty: 0.1\n"),
             Catch::Contains("my.yaml:3") && Catch::Contains("dead_motor_probabilty"));
  CHECK_THAT(ErrorOf("plant:\n  radius_scale: {fl: 1.95}\n  randomize:\n    radius_scale: 0.1\n"),
             Catch::Contains("plant.randomize: the spreads take the plant out of bounds") &&
                 Catch::Contains("radius_scale.fl"));
  CHECK(
      ErrorOf("plant:\n  randomize:\n    radius_scale: 0.05\n    dead_motor_probability: 0.1\n") ==
      "no error");
  CHECK_THAT(ErrorOf("algorithm: sac\n"),
             Catch::Contains("my.yaml:1: algorithm") && Catch::Contains("td3, ppo, ssrl"));
  CHECK_THAT(ErrorOf("algorithm: ppo\nnoise:\n  kind: gaussian\n"),
             Catch::Contains("my.yaml") && Catch::Contains("noise.kind: PPO explores"));
  CHECK_THAT(ErrorOf("ppo:\n  minibatch_size: 4096\n"),
             Catch::Contains("my.yaml:2: ppo.minibatch_size"));
  CHECK_THAT(ErrorOf("ssrl:\n  buffer_transitions: 0\n"),
             Catch::Contains("my.yaml:2: ssrl.buffer_transitions"));
  CHECK_THAT(ErrorOf("training:\n  threads: -1\n"), Catch::Contains("my.yaml:2: training.threads"));
  CHECK_THAT(ErrorOf("seed: -1\n"),
             Catch::Contains("my.yaml:1: seed: expected an integer in [0, 2^63), got -1"));
  CHECK_THAT(ErrorOf("td3:\n  tau: 0\n"), Catch::Contains("my.yaml:2: td3.tau"));
  CHECK_THAT(ErrorOf("td3:\n  caps_spatial_sigma: 0\n"),
             Catch::Contains("my.yaml:2: td3.caps_spatial_sigma"));
  CHECK_THAT(ErrorOf("ppo:\n  epochs: 2\n  caps_temporal_weight: -1\n"),
             Catch::Contains("my.yaml:3: ppo.caps_temporal_weight"));
  CHECK_THAT(ErrorOf("plant:\n  pose_noise_m: 1e308\n"),
             Catch::Contains("my.yaml:2: plant.pose_noise_m"));
  CHECK_THAT(ErrorOf("noise:\n  sigma: 1e308\n"), Catch::Contains("my.yaml:2: noise.sigma"));
  CHECK_THAT(ErrorOf("env:\n  wheel_commands: stiff\n"),
             Catch::Contains("my.yaml:2: env.wheel_commands") &&
                 Catch::Contains("independent, rigid, rigid_paced"));
  CHECK(ErrorOf("env:\n  wheel_commands: rigid\n") == "no error");
  CHECK(ErrorOf("env:\n  wheel_commands: rigid_paced\n") == "no error");
}

TEST_CASE("Goal files: the test set is reproducible and bad files name the line",
          "[apps][config]") {
  const std::vector<Pose2> test200 =
      LoadGoalFile(std::string(SERL_TEST_DATA_DIR) + "/goals/test200.csv");
  REQUIRE(test200.size() == 200);
  const std::vector<Pose2> again = MakeTestGoals(200, 200);
  for (std::size_t k = 0; k < 200; ++k) {
    REQUIRE(test200[k].x_m == again[k].x_m);
    REQUIRE(test200[k].theta_rad == again[k].theta_rad);
    REQUIRE(std::abs(test200[k].x_m) <= 3.0);
  }
  CHECK(ParseGoalFile(GoalFileText(test200), "x").size() == 200);
  CHECK_THROWS_WITH(ParseGoalFile("x,y\n1,2\n", "g.csv"),
                    "g.csv:1: expected the header 'x,y,theta'");
  CHECK_THROWS_WITH(ParseGoalFile("x,y,theta\n1,2,3\n1,nan,3\n", "g.csv"),
                    Catch::StartsWith("g.csv:3: expected three finite numbers"));
  CHECK_THROWS_WITH(ParseGoalFile("x,y,theta\n1,2\n", "g.csv"), Catch::StartsWith("g.csv:2:"));
  CHECK_THROWS_WITH(ParseGoalFile("x,y,theta\n", "g.csv"), "g.csv: holds no goals");
  // Implausible goals: a million metres away, a heading of 1e300 rad or in degrees.
  CHECK_THROWS_WITH(ParseGoalFile("x,y,theta\n1e6,0,0\n", "g.csv"),
                    Catch::StartsWith("g.csv:2: the goal (1e+06, 0) m is more than 1000 m"));
  CHECK_THROWS_WITH(ParseGoalFile("x,y,theta\n1,2,0\n1,2,1e300\n", "g.csv"),
                    Catch::StartsWith("g.csv:3: the heading 1e+300 rad is outside +-100 rad"));
  CHECK_THROWS_WITH(ParseGoalFile("x,y,theta\n1,2,180\n", "g.csv"),
                    Catch::Contains("(radians, not degrees)"));
  CHECK(ParseGoalFile("x,y,theta\n999,-999,-99\n", "g.csv").size() == 1);
}

TEST_CASE("errors in the plant section name the key", "[apps][config]") {
  CHECK_THAT(ErrorOf("plant:\n  radius_scale: {fl: 9}\n"),
             Catch::Contains("plant.radius_scale.fl"));
  CHECK_THAT(
      ErrorOf("plant:\n  torque_limited_acceleration: 3\n"),
      Catch::Contains("plant.torque_limited_acceleration") && Catch::Contains("true or false"));
  TrainConfig c;
  ApplyTrainConfigText("plant:\n  torque_limited_acceleration: true\n", "p.yaml", &c);
  CHECK(c.plant.options.torque_limited_acceleration);
}

TEST_CASE("the SF reading and the evaluation goals are config keys", "[apps][config]") {
  TrainConfig config;
  ApplyTrainConfigText(
      "curriculum:\n  serious_failure_rule: farther_than_start\n"
      "  evaluation_goal_distribution: levels_reached\n",
      "my.yaml", &config);
  CHECK(config.Classifier().serious_failure_rule == SeriousFailureRule::kFartherThanStart);
  CHECK(config.goals.evaluation == EvaluationGoals::kLevelsReached);
  CHECK_THAT(ErrorOf("curriculum:\n  serious_failure_rule: any\n"),
             Catch::Contains("my.yaml:2") && Catch::Contains("serious_failure_rule") &&
                 Catch::Contains("worst_component, both_components, farther_than_start"));
  CHECK_THAT(ErrorOf("curriculum:\n  evaluation_goal_distribution: 3\n"),
             Catch::Contains("evaluation_goal_distribution"));
}

}  // namespace
TEST_CASE("Goal relabeling and n-step keys are validated", "[apps][config]") {
  CHECK(ErrorOf("relabel:\n  strategy: future\n  ratio: 8\ntd3:\n  n_step: 3\n") == "no error");
  CHECK_THAT(ErrorOf("relabel:\n  strategy: sometimes\n"),
             Catch::Contains("my.yaml:2") && Catch::Contains("relabel.strategy") &&
                 Catch::Contains("none, future, final"));
  CHECK_THAT(ErrorOf("relabel:\n  ratio: 0\n"), Catch::Contains("relabel.ratio"));
  CHECK_THAT(ErrorOf("td3:\n  n_step: 0\n"), Catch::Contains("td3.n_step"));
  CHECK_THAT(ErrorOf("td3:\n  n_step: 101\n"), Catch::Contains("td3.n_step"));
  CHECK_THAT(ErrorOf("relabel:\n  strategy: final\nresidual:\n  enabled: true\n"),
             Catch::Contains("relabel.strategy") && Catch::Contains("residual"));
  CHECK_THAT(ErrorOf("relabel:\n  strategy: future\nalgorithm: ppo\nnoise:\n  kind: none\n"),
             Catch::Contains("relabel.strategy") && Catch::Contains("td3"));
}

TEST_CASE("absurd but representable values are refused with the range a user could mean", "[io]") {
  const auto error_of = [](const std::string& text) {
    TrainConfig config;
    try {
      ApplyTrainConfigText(text, "absurd.yaml", &config);
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  CHECK_THAT(error_of("training:\n  gradient_steps: 1000000\n"),
             Catch::Contains("training.gradient_steps: expected a number in [0, 64]"));
  CHECK_THAT(error_of("replay:\n  capacity: 9223372036854775807\n"),
             Catch::Contains("replay.capacity: expected a whole number of magnitude at most 9e15"));
  CHECK_THAT(error_of("training:\n  random_steps: .nan\n"),
             Catch::Contains("training.random_steps: expected a whole number") &&
                 Catch::Contains("got nan"));
  CHECK_THAT(error_of("training:\n  learning_starts: 1e12\n"),
             Catch::Contains("training.learning_starts: expected a number in [1, 1e+08]"));
}

}  // namespace serl
