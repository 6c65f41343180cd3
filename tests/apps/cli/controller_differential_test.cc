// The controller a robot runs is the controller serl compare evaluated: serl compare's episodes
// (the environment's chain), the installed serl::Controller loaded from the same files, and the
// exported header's serl_policy::Controller, fed the same measurements, step by step.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "serl/agents/checkpoint.h"
#include "serl/evaluation/analytic_policy.h"
#include "serl/evaluation/comparison.h"
#include "serl/evaluation/environment_factory.h"
#include "serl/io/atomic_file.h"
#include "serl/io/controller_file.h"
#include "serl/io/gains_file.h"
#include "serl/io/goal_file.h"
#include "serl/io/policy_export.h"
#include "serl/io/robot_file.h"
#include "support/temp_paths.h"

namespace serl {
namespace {

namespace fs = std::filesystem;

const std::string kData = SERL_TEST_DATA_DIR;
constexpr int kGoals = 20;

struct Step {
  Measurement measurement;
  WheelCommands commands;
};
struct Episode {
  Pose2 goal;
  std::vector<Step> steps;
  std::optional<Measurement> stopped_at;  // the measurement the episode ended in the goal set at
};

// serl compare's episodes of one cell: the first kGoals goals of test200, episode seed k.
std::vector<Episode> CompareEpisodes(const TrainConfig& trained, ControlPolicy policy,
                                     Scenario scenario) {
  TrainConfig config = trained;
  config.plant = {"", ScenarioPlant(scenario), PlantRandomization{}};
  const RobotParams robot = LoadRobotFile(kData + "/robots/default.yaml");
  PoseRegulationEnv env = MakeEnvironment(config, robot, SimKind::kOde, std::move(policy));
  const std::vector<Pose2> goals = LoadGoalFile(kData + "/goals/test200.csv");
  std::vector<Episode> episodes;
  for (int g = 0; g < kGoals; ++g) {
    Episode episode{goals[static_cast<std::size_t>(g)], {}, std::nullopt};
    const EpisodeResult result =
        RunEpisode(env, episode.goal, static_cast<std::uint64_t>(g), ControllerPolicy(),
                   config.Classifier(), nullptr, [&](const PoseRegulationEnv& e) {
                     episode.steps.push_back({e.commanded_from(), e.applied_commands()});
                   });
    if (result.truncation == Truncation::kNone) episode.stopped_at = env.measurement();
    episodes.push_back(std::move(episode));
  }
  return episodes;
}

void CheckReplaysBitForBit(Controller& controller, const std::vector<Episode>& episodes) {
  controller.Activate();
  REQUIRE(controller.active());
  for (const Episode& episode : episodes) {
    controller.Reset(episode.goal);
    for (const Step& step : episode.steps) {
      WheelCommands commands;
      REQUIRE(controller.Update(step.measurement, &commands));
      for (std::size_t i = 0; i < kNumWheels; ++i) {
        REQUIRE(commands[i].steer_rad == step.commands[i].steer_rad);
        REQUIRE(commands[i].spin_rate_radps == step.commands[i].spin_rate_radps);
      }
    }
    // And it stops where the episode ended.
    if (episode.stopped_at) {
      WheelCommands commands;
      CHECK_FALSE(controller.Update(*episode.stopped_at, &commands));
      CHECK(controller.stop_reason() == StopReason::kGoalReached);
    }
  }
}

// The driver of tests/apps/cli/policy_header_controller.cc compiled against the policy's
// exported header with `flags`; the driver's path.
std::string CompileHeaderDriver(const std::string& policy_path, const fs::path& dir,
                                const std::string& name, const std::string& flags) {
  const std::string header = (dir / "policy.h").string(), driver = (dir / name).string();
  const Policy policy = ParsePolicyFile(ReadFile(policy_path), policy_path);
  const TrainConfig config = PolicyTrainConfig(policy, policy_path);
  const std::string robot_path = kData + "/robots/default.yaml";
  WriteFileAtomically(
      header, CppHeaderText(DescribePolicy(policy, policy_path, config, LoadRobotFile(robot_path),
                                           ReadFile(robot_path))));
  const std::string compile =
      std::string(SERL_CXX_COMPILER) + " -std=c++17 " + flags + " -Wall -Wextra -Werror -include " +
      header + " " + SERL_TEST_SOURCE_DIR + "/apps/cli/policy_header_controller.cc -o " + driver;
  REQUIRE(std::system(compile.c_str()) == 0);
  return driver;
}

// The header's commands for the episodes' measurements, through a compiled driver, are the
// episodes' own to the bit.
void CheckHeaderReplaysBitForBit(const std::string& driver, const std::vector<Episode>& episodes,
                                 const fs::path& dir) {
  std::ostringstream stream;
  stream.precision(17);
  const auto write = [&](const Measurement& m) {
    stream << "M " << m.time_s << " " << m.pose.x_m << " " << m.pose.y_m << " " << m.pose.theta_rad;
    for (const WheelState& w : m.wheels) stream << " " << w.steer_rad;
    for (const WheelState& w : m.wheels) stream << " " << w.spin_rate_radps;
    stream << "\n";
  };
  for (const Episode& e : episodes) {
    stream << "R " << e.goal.x_m << " " << e.goal.y_m << " " << e.goal.theta_rad << "\n";
    for (const Step& s : e.steps) write(s.measurement);
    if (e.stopped_at) write(*e.stopped_at);
  }
  const std::string in = (dir / "measurements.txt").string(), out = (dir / "commands.csv").string();
  WriteFileAtomically(in, stream.str());
  REQUIRE(std::system((driver + " < " + in + " > " + out).c_str()) == 0);
  std::ifstream rows(out);
  int differing = 0;
  for (const Episode& e : episodes) {
    for (const Step& s : e.steps) {
      std::string line;
      REQUIRE(std::getline(rows, line));
      std::istringstream cells(line);
      std::string cell;
      std::getline(cells, cell, ',');
      REQUIRE(cell == "1");
      for (const WheelCommand& c : s.commands) {
        for (const double expected : {c.steer_rad, c.spin_rate_radps}) {
          std::getline(cells, cell, ',');
          differing += std::stod(cell) != expected;  // %.17g: a double's exact value
        }
      }
    }
    if (e.stopped_at) {  // the header stops there too
      std::string line;
      REQUIRE(std::getline(rows, line));
      CHECK(line.substr(0, 2) == "0,");
    }
  }
  CHECK(differing == 0);
}

// The policy file's controller, installed and through its exported header, replays serl
// compare's episodes of it in every scenario, bit for bit.
void CheckDrivesAsCompare(const std::string& path, const fs::path& dir) {
  const Policy policy = ParsePolicyFile(ReadFile(path), path);
  const TrainConfig config = PolicyTrainConfig(policy, path);
  // Without FMA (the baseline instruction set), and with it and contraction asked for: the
  // header turns contraction off as serl is built, so both are serl's bits.
  const std::vector<std::string> drivers = {
      CompileHeaderDriver(path, dir, "driver_O1", "-O1"),
      CompileHeaderDriver(path, dir, "driver_native", "-O2 -march=native -ffp-contract=fast")};
  for (const Scenario scenario :
       {Scenario::kNominal, Scenario::kMismatch, Scenario::kWheelFault, Scenario::kNoise}) {
    INFO(path << " " << ToString(scenario));
    const std::vector<Episode> episodes =
        CompareEpisodes(config, ConfigPolicy(config, policy.actor), scenario);
    REQUIRE(std::any_of(episodes.begin(), episodes.end(),
                        [](const Episode& e) { return e.stopped_at.has_value(); }));
    Controller installed = LoadPolicyController(path, kData + "/robots/default.yaml");
    CheckReplaysBitForBit(installed, episodes);
    for (const std::string& driver : drivers) {
      INFO(driver);
      CheckHeaderReplaysBitForBit(driver, episodes, dir);
    }
  }
}

}  // namespace

TEST_CASE("every shipped policy's controller, installed and exported, drives as serl compare did") {
  const fs::path dir = testing::FreshTempDir("controller_differential");
  for (const std::string name : {"ours", "ours_deploy", "residual_deploy"})
    CheckDrivesAsCompare(kData + "/policies/" + name + ".policy", dir);
}

TEST_CASE(
    "a residual on the screw law through rigid wheels that drive while they steer, stopping "
    "once the measured pose confirms the estimate, installed and exported, drives and stops as "
    "serl compare did") {
  // No shipped policy has these stages' other branches, nor a stop the measured pose confirms:
  // an untrained actor (PyTorch's initialization) drives them.
  const fs::path dir = testing::FreshTempDir("controller_differential_screw");
  Mlp<float> actor({14, 16, kActionSize}, OutputActivation::kTanh);
  Rng rng(11);
  actor.InitPyTorchDefault(rng);
  const std::string path = (dir / "screw_rigid.policy").string();
  WriteFileAtomically(path, PolicyFileBytes(actor,
                                            "config:\n"
                                            "  residual:\n"
                                            "    enabled: true\n"
                                            "    scale: 0.3\n"
                                            "  analytic:\n"
                                            "    position_gain_per_s: 10\n"
                                            "    heading_gain_per_s: 7\n"
                                            "    law: screw\n"
                                            "  env:\n"
                                            "    observation: paper\n"
                                            "    wheel_commands: rigid_paced\n"
                                            "    drive_while_steering: true\n"
                                            "    pose_estimate: filtered\n"
                                            "    pose_filter_gain: 0.02\n"
                                            "    stop_tolerance_scale: 0.6\n"
                                            "    stop_checks_measurement: true\n"));
  CheckDrivesAsCompare(path, dir);
}

TEST_CASE("the analytic controller from its gains file drives as serl compare did, either law") {
  const fs::path dir = testing::FreshTempDir("controller_differential_analytic");
  const std::string shipped = kData + "/controllers/analytic.yaml";
  const std::string screw = (dir / "screw.yaml").string();
  WriteFileAtomically(screw, ReadFile(shipped) + "law: screw\n");
  for (const std::string& gains : {shipped, screw}) {
    ControlPolicy policy;
    policy.analytic = LoadGainsFile(gains);
    for (const Scenario scenario :
         {Scenario::kNominal, Scenario::kMismatch, Scenario::kWheelFault, Scenario::kNoise}) {
      INFO(gains << " " << ToString(scenario));
      Controller installed = LoadAnalyticController(gains, kData + "/robots/default.yaml");
      CheckReplaysBitForBit(installed, CompareEpisodes(TrainConfig{}, policy, scenario));
    }
  }
  CHECK(LoadGainsFile(screw).law == AnalyticLaw::kScrew);
  CHECK(LoadGainsFile(shipped).law == AnalyticLaw::kProportional);
}

}  // namespace serl
