// serl train: train an agent (a preset, overridden by a config file and flags) into a run dir.
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "serl/cli/cli_options.h"
#include "serl/io/data_paths.h"
#include "serl/io/robot_file.h"
#include "serl/io/run_files.h"
#include "serl/training/trainer.h"

namespace serl {
namespace {

namespace po = boost::program_options;

constexpr char kUsage[] =
    "usage: serl train [--preset NAME] [--config FILE] [--robot FILE] [--sim ode|kinematic]\n"
    "                  [--seed N] [--episodes N] [--threads N] --out DIR [--resume]\n"
    "                  [--init-from RUN_DIR|POLICY]\n"
    "Trains the preset's algorithm (TD3, PPO or SSRL, with the Difficulty Manager and\n"
    "Episodic Noise as the preset says) on the pose-regulation task, writes the run into DIR\n"
    "(config, robot, episodes.csv, evaluations.csv, models/, checkpoint.ckpt), then runs the\n"
    "test protocol on every saved model and keeps the best as DIR/best.model. --resume\n"
    "continues DIR from its last checkpoint with DIR's own config (only --episodes may extend\n"
    "it; the options that started the run may be repeated), or starts it if it never reached\n"
    "one. --init-from starts from a trained TD3 agent instead of from scratch (its networks must\n"
    "fit the config's).";

std::string Joined(const CommandArgs& args) {
  std::string line = "serl train";
  for (const std::string& a : args) line += " " + a;
  return line;
}

}  // namespace

int RunTrain(const CommandArgs& args) {
  return RunGuarded("train", [&] {
    std::string preset, config_file, robot_path, sim, out;
    std::uint64_t seed = 0;
    int episodes = 0;
    int threads = 0;
    po::options_description options("options");
    std::string preset_names;
    for (const std::string& name : ShippedPresets())
      preset_names += (preset_names.empty() ? "" : ", ") + name;
    options.add_options()("preset", po::value(&preset)->default_value("ours"),
                          ("data/configs/<preset>.yaml: " + preset_names).c_str())(
        "config", po::value(&config_file),
        "YAML file overriding the preset key by key (a path, or under data/); its own preset "
        "key, if it names a shipped preset, is the one it overrides")(
        "robot", po::value(&robot_path), "robot file (default: the config's, robots/default.yaml)")(
        "sim", po::value(&sim), "simulator: ode or kinematic (default: the config's)")(
        "seed", po::value(&seed), "run seed (default: the config's)")(
        "episodes", po::value(&episodes), "training episodes (default: the config's)")(
        "threads", po::value(&threads),
        "threads of the TD3 update, the evaluations and the test protocol (default: the "
        "config's; 0 = all cores up to 2); the results do not depend on it")(
        "out", po::value(&out)->required(), "run directory")(
        "resume", po::bool_switch(), "continue DIR from its last checkpoint")(
        "init-from", po::value<std::string>(),
        "start from a trained agent: a run directory (its actor, critics and optimizer state) "
        "or a policy file (its actor), e.g. to fine-tune on another simulator or robot");
    po::variables_map values;
    if (!ParseCommandLine(args, options, kUsage, &values)) return 0;
    const bool resume = values["resume"].as<bool>();

    // The run the options ask for, as a new run resolves it.
    const auto asked = [&] {
      TrainConfig c = LoadPresetWithConfig(preset, !values["preset"].defaulted(),
                                           config_file.empty() ? "" : ResolveDataPath(config_file));
      if (values.count("sim")) c.sim = sim;
      if (values.count("seed")) c.seed = seed;
      if (values.count("robot")) c.robot = robot_path;
      return c;
    };
    TrainConfig config;
    RobotParams robot;
    if (resume && std::filesystem::exists(out + "/config.yaml")) {
      config = LoadRunConfig(out);
      robot = LoadRunRobot(out);
      // The command that started the run, with --resume added, resumes it; options that ask
      // for another run are refused.
      std::string given;
      for (const char* fixed : {"preset", "config", "robot", "sim", "seed"})
        if (!values[fixed].defaulted() && values.count(fixed))
          given += (given.empty() ? "--" : ", --") + std::string(fixed);
      if (!given.empty()) {
        TrainConfig wanted = asked();
        wanted.episodes = config.episodes;                  // --episodes may extend a run ...
        wanted.training.threads = config.training.threads;  // ... and --threads changes nothing
        if (TrainConfigText(wanted) != TrainConfigText(config) ||
            RobotFileText(LoadRobotFile(ResolveDataPath(wanted.robot))) != RobotFileText(robot))
          throw ConfigError(given + ": ask for another run than " + out +
                            "/config.yaml holds; a resumed run keeps its own (resume with the "
                            "options that started it, or with none)");
      }
    } else {
      config = asked();
      robot = LoadRobotFile(ResolveDataPath(config.robot));
    }
    if (values.count("episodes")) config.episodes = episodes;
    if (values.count("threads")) config.training.threads = threads;
    TrainOptions run{out, resume, Joined(args)};
    if (values.count("init-from")) run.init_from = values["init-from"].as<std::string>();
    const double best = Train(config, robot, run, std::cout);
    std::printf("best test success on %s: %.1f%% (%s/best.model)\n",
                config.training.test_goals.c_str(), 100 * best, out.c_str());
    return 0;
  });
}

}  // namespace serl
