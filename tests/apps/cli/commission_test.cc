// serl commission (docs/commissioning.md): its stages end to end on a small budget, resuming,
// and every input refused before anything is written.
#include <catch2/catch.hpp>
#include <filesystem>

#include "serl/agents/checkpoint.h"
#include "serl/cli/command.h"
#include "serl/io/atomic_file.h"
#include "serl/io/csv_table.h"
#include "serl/io/gains_file.h"
#include "serl/io/robot_file.h"
#include "serl/io/train_config.h"
#include "support/temp_paths.h"

namespace serl {
namespace {

namespace fs = std::filesystem;
using testing::FreshTempDir;
using testing::WriteTestFile;

const std::string kDefaultRobot = std::string(SERL_TEST_DATA_DIR) + "/robots/default.yaml";

// A trail log of an ODE robot whose front-left wheel is 3% larger than its file says.
std::string TrailLog(const fs::path& dir, double seconds) {
  const std::string mismatch = WriteTestFile(dir, "mismatch.yaml", "radius_scale: {fl: 1.03}\n");
  const std::string log = (dir / "trail.csv").string();
  REQUIRE(RunLog({"--sim", "ode", "--mismatch", mismatch, "--excitation", "trail", "--seconds",
                  std::to_string(seconds), "--out", log}) == 0);
  return log;
}

// A commission's inputs in a fresh directory: the trail log, two goals (for tuning and
// comparing) and the output directory, not yet made.
struct CommissionInputs {
  std::string log, goals, out;
};
CommissionInputs FreshInputs(const std::string& name) {
  const fs::path dir = FreshTempDir(name);
  return {TrailLog(dir, 40.0),
          WriteTestFile(dir, "goals.csv", "x,y,theta\n1.0,0.5,0.5\n-0.5,1.0,-1.0\n"),
          (dir / "robot1").string()};
}

// controller_choice.txt's two runs, each named with its seed, and the model it shipped.
std::string ShippedModel(const std::string& out) {
  const std::string choice = ReadFile(out + "/controller_choice.txt");
  CHECK_THAT(choice, Catch::Contains("run 1 (seed 1): ") &&
                         Catch::Contains("run 2 (seed 2): train_2/models/"));
  const std::size_t at = choice.find("shipped: ");
  REQUIRE(at != std::string::npos);
  return choice.substr(at + 9, choice.find('\n', at) - at - 9);
}

// The actor's parameters of a policy file.
Eigen::VectorXf ActorOf(const std::string& path) {
  return ParsePolicyFile(ReadFile(path), path).actor.parameters();
}

}  // namespace

TEST_CASE(
    "serl commission calibrates, tunes, trains in the model, compares and reports, and "
    "--resume keeps what is done, an extension included",
    "[apps][commission]") {
  const auto [log, goals, out] = FreshInputs("commission");
  const CommandArgs args = {"--log",           log,   "--robot",          kDefaultRobot,
                            "--out",           out,   "--episodes",       "2",
                            "--most-episodes", "3",   "--goals",          goals,
                            "--tune-goals",    goals, "--steer-deadband", "0.01"};
  REQUIRE(RunCommission(args) == 0);
  // The calibrated file has the wheel the log showed.
  const RobotParams calibrated = LoadRobotFile(out + "/robot.yaml");
  CHECK(calibrated.wheels[0].radius_m == Approx(0.103).margin(0.0005));
  for (const char* file : {"analytic.yaml", "controller.policy", "train.yaml", "report.md",
                           "robot.report.txt", "robot.residuals.png", "compare/table.csv",
                           "compare/goals.csv", "figures/learning_curve.png"})
    CHECK(fs::exists(fs::path(out) / file));
  // Trained in the kinematic model of the calibrated file, randomized at least as the preset.
  const std::string training = ReadFile(out + "/train.yaml");
  CHECK_THAT(training, Catch::Contains("sim: kinematic"));
  CHECK_THAT(training, Catch::Contains("steer_deadband_rad: 0.0100"));
  CHECK_THAT(training,
             Catch::Contains("robot: \"" + fs::absolute(out + "/robot.yaml").string() + "\""));
  const std::size_t spread = training.find("radius_scale: ");
  REQUIRE(spread != std::string::npos);
  CHECK(std::stod(training.substr(spread + 14)) >= 0.03);  // ours_deploy's own
  // The first run's first episode, half of its 2, did not reach the goal: the run had not begun
  // to learn and stopped there, untested. The next seed's run goes on, 1 episode at a time, to
  // --most-episodes, as no model of it reaches 99% in the model.
  const CsvTable first_run = CsvTable::Read(out + "/train/episodes.csv");
  REQUIRE(first_run.rows() == 1);
  CHECK(first_run.Text(0, "label") != "S");
  CHECK_FALSE(fs::exists(out + "/train/tests.csv"));
  CHECK_THAT(ReadFile(out + "/controller_choice.txt"),
             Catch::Contains("run 1 (seed 1): stopped at half its episodes, not learning"));
  CHECK(CsvTable::Read(out + "/train_2/episodes.csv").rows() == 3);
  CHECK_THAT(ReadFile(out + "/train_2/config.yaml"), Catch::Contains("seed: 2"));
  const std::string shipped_model = ShippedModel(out);
  const std::string run = out + "/" + shipped_model.substr(0, shipped_model.find("/models/"));
  // CAPS five times ours_deploy's weights of 1: the model prices no chatter.
  CHECK_THAT(training, Catch::Contains("caps_temporal_weight: 5.0000") &&
                           Catch::Contains("caps_spatial_weight: 5.0000"));
  // The shipped controller is a tested model of the run's actor: none more successful in the
  // model, none as successful with fewer steering reversals.
  const std::string policy_path = out + "/controller.policy";
  const CsvTable tests = CsvTable::Read(run + "/tests.csv");
  std::size_t shipped = tests.rows();
  for (std::size_t m = 0; m < tests.rows(); ++m)
    if (ActorOf(run + "/" + tests.Text(m, "model")) == ActorOf(policy_path)) shipped = m;
  REQUIRE(shipped < tests.rows());
  // It ships with the trained deadband or a wider one chosen in the model, said in its
  // provenance.
  const Policy deployed = ParsePolicyFile(ReadFile(policy_path), policy_path);
  const TrainConfig trained_with = PolicyTrainConfig(deployed, policy_path);
  const double band = trained_with.env.steer_deadband_rad;
  // Time was priced per step on top of the preset's reward, which is otherwise its own.
  CHECK(trained_with.env.reward.time_lost == 1.0);
  CHECK(trained_with.env.reward.steer_change == LoadPreset("ours_deploy").env.reward.steer_change);
  CHECK(trained_with.env.reward.linear == 1.0);
  // Each wheel steered as the policy asked, not to the preset's average of its last 3 asks.
  REQUIRE(LoadPreset("ours_deploy").env.steer_average_steps == 3);
  CHECK(trained_with.env.steer_average_steps == 1);
  CHECK_THAT(training, Catch::Contains("steer_average_steps: 1"));
  INFO("deadband " << band);
  CHECK((band == 0.01 || band == 0.02 || band == 0.03 || band == 0.05));
  CHECK((band > 0.01) == (deployed.provenance.find("env.steer_deadband_rad") != std::string::npos &&
                          deployed.provenance.find("env_after_training") != std::string::npos));
  // Its stop waits for the measured pose to confirm the estimate, said there too.
  CHECK(trained_with.env.stop_checks_measurement);
  CHECK(deployed.provenance.find("env.stop_checks_measurement: true") != std::string::npos);
  // ... and its estimate stops at 0.8 of the tolerance, not at the preset's 0.6.
  REQUIRE(LoadPreset("ours_deploy").env.stop_tolerance_scale == 0.6);
  CHECK(trained_with.env.stop_tolerance_scale == 0.8);
  CHECK(deployed.provenance.find("env.stop_tolerance_scale: 0.8") != std::string::npos);
  CHECK_THAT(ReadFile(out + "/controller_choice.txt"),
             Catch::Contains("stop at 0.8 of the tolerance"));
  // The cross-speed band is the preset's or the one tried after training, said there too.
  const double cross = trained_with.env.steer_deadband_cross_speed;
  INFO("cross-speed band " << cross);
  CHECK((cross == 0.0 || cross == 0.1));
  CHECK((cross == 0.1) ==
        (deployed.provenance.find("env.steer_deadband_cross_speed") != std::string::npos));
  for (std::size_t m = 0; m < tests.rows(); ++m) {
    CHECK(tests.Number(m, "success_rate") <= tests.Number(shipped, "success_rate"));
    if (tests.Number(m, "success_rate") == tests.Number(shipped, "success_rate"))
      CHECK(tests.Number(m, "steering_reversals") >= tests.Number(shipped, "steering_reversals"));
  }
  CHECK_THAT(ReadFile(run + "/config.yaml"), Catch::Contains("sim: \"kinematic\""));
  const CsvTable table = CsvTable::Read(out + "/compare/table.csv");
  REQUIRE(table.rows() == 8);  // two controllers, four scenarios
  CHECK(table.Text(0, "controller") == "analytic");
  CHECK(table.Text(4, "controller") == "learned");
  const std::string report = ReadFile(out + "/report.md");
  for (const char* part :
       {"## 1. What was fitted", "wheels.fl.radius_m", "## 3. What was trained", "| nominal |",
        "robot.residuals.png", "figures/learning_curve.png", "shipped: train"})
    CHECK_THAT(report, Catch::Contains(part));
  // The learning curve has both runs, the first one stopped at its half included.
  CHECK(fs::exists(out + "/figures/data/train_curve.dat"));
  CHECK(fs::exists(out + "/figures/data/train_2_curve.dat"));

  // Stopped after training: the comparison and the report are made again, nothing before.
  const std::string policy = ReadFile(out + "/controller.policy");
  const std::string gains = ReadFile(out + "/analytic.yaml");
  fs::remove_all(out + "/compare");
  fs::remove(out + "/report.md");
  CommandArgs resumed = args;
  resumed.push_back("--resume");
  REQUIRE(RunCommission(resumed) == 0);
  CHECK(ReadFile(out + "/controller.policy") == policy);
  CHECK(ReadFile(out + "/analytic.yaml") == gains);
  CHECK(fs::exists(out + "/compare/table.csv"));
  CHECK(fs::exists(out + "/report.md"));
  // Stopped in the extension's test protocol (its summary not yet written): the run is
  // tested again at its 3 episodes, and ships the same controller.
  for (const char* gone : {"/controller.policy", "/train_2/summary.json", "/report.md"})
    fs::remove(out + gone);
  fs::remove_all(out + "/compare");
  REQUIRE(RunCommission(resumed) == 0);
  CHECK(CsvTable::Read(out + "/train/episodes.csv").rows() == 1);
  CHECK(CsvTable::Read(out + "/train_2/episodes.csv").rows() == 3);
  CHECK(ReadFile(out + "/controller.policy") == policy);
  // Without --resume the directory is refused; with other inputs, --resume is.
  CHECK(RunCommission(args) == 1);
  CommandArgs other = resumed;
  other[7] = "5";  // --episodes
  CHECK(RunCommission(other) == 1);
}

TEST_CASE(
    "serl commission trains a second run, of the next seed, when the first learned but misses "
    "the targets in the model without an extension, and ships the better of the two",
    "[apps][commission]") {
  const auto [log, near_goals, out] = FreshInputs("commission_second_run");
  // A residual starts as the analytic law, so its first run has learned the task (test200 in
  // the model). The comparison's second goal, 25 m away, is beyond 20 s at 1 m/s: half the
  // comparison's goals in the model, far from the 99% of the targets.
  const std::string goals = WriteTestFile(fs::path(out).parent_path(), "far_goals.csv",
                                          "x,y,theta\n1.0,0.5,0.5\n25.0,0.0,0.0\n");
  CommandArgs args = {"--log",      log,   "--robot",         kDefaultRobot,
                      "--out",      out,   "--preset",        "residual_deploy",
                      "--episodes", "2",   "--most-episodes", "2",
                      "--goals",    goals, "--tune-goals",    near_goals};
  REQUIRE(RunCommission(args) == 0);
  const CsvTable first_tests = CsvTable::Read(out + "/train/tests.csv");
  for (std::size_t m = 0; m < first_tests.rows(); ++m)
    CHECK(first_tests.Number(m, "success_rate") >= 0.5);  // it learned: not the other path
  CHECK(CsvTable::Read(out + "/train/episodes.csv").rows() == 2);
  CHECK(CsvTable::Read(out + "/train_2/episodes.csv").rows() == 2);
  CHECK_THAT(ReadFile(out + "/controller_choice.txt"),
             Catch::Contains("train/models/ep000002_final.policy: 50.0% in the model"));
  CHECK_THAT(ReadFile(out + "/train_2/config.yaml"), Catch::Contains("seed: 2"));
  // Both runs' residuals learned on the law tuned for this robot, not on the preset's.
  const AnalyticGains tuned = LoadGainsFile(out + "/analytic.yaml");
  const AnalyticGains preset = LoadPreset("residual_deploy").analytic;
  CHECK((tuned.position_gain_per_s != preset.position_gain_per_s ||
         tuned.heading_gain_per_s != preset.heading_gain_per_s));
  for (const char* run : {"/train/best.model", "/train_2/best.model", "/controller.policy"}) {
    INFO(run);
    const std::string path = out + run;
    const AnalyticGains base =
        PolicyTrainConfig(ParsePolicyFile(ReadFile(path), path), path).analytic;
    CHECK(base.position_gain_per_s == tuned.position_gain_per_s);
    CHECK(base.heading_gain_per_s == tuned.heading_gain_per_s);
  }
  // The shipped actor is the named run's model; the report quotes the choice.
  const std::string shipped = ShippedModel(out);
  CHECK(ActorOf(out + "/" + shipped) == ActorOf(out + "/controller.policy"));
  const std::string choice = ReadFile(out + "/controller_choice.txt");
  CHECK_THAT(ReadFile(out + "/report.md"), Catch::Contains(choice));
  // Killed before the choice was written: --resume trains nothing more, chooses again and
  // ships the same bytes.
  const std::string policy = ReadFile(out + "/controller.policy");
  fs::remove_all(out + "/compare");
  for (const char* gone : {"/report.md", "/controller.policy", "/controller_choice.txt"})
    fs::remove(out + gone);
  args.push_back("--resume");
  REQUIRE(RunCommission(args) == 0);
  CHECK(ReadFile(out + "/controller.policy") == policy);
  CHECK(ReadFile(out + "/controller_choice.txt") == choice);
  CHECK(CsvTable::Read(out + "/train_2/episodes.csv").rows() == 2);
}

TEST_CASE("serl commission refuses a short log, a missing one and a bad preset before writing",
          "[apps][commission]") {
  const fs::path dir = FreshTempDir("commission_refused");
  const std::string short_log = TrailLog(dir, 8.0);
  const std::string out = (dir / "out").string();
  CHECK(RunCommission({"--log", short_log, "--robot", kDefaultRobot, "--out", out}) == 1);
  CHECK(RunCommission({"--log", (dir / "missing.csv").string(), "--robot", kDefaultRobot, "--out",
                       out}) == 1);
  const std::string log = TrailLog(dir, 30.0);
  CHECK(RunCommission({"--log", log, "--robot", kDefaultRobot, "--out", out, "--preset",
                       "no_such_preset"}) == 1);
  CHECK(RunCommission({"--log", log, "--robot", kDefaultRobot, "--out", out, "--episodes", "-1"}) ==
        1);
  CHECK(RunCommission({"--log", log, "--robot", kDefaultRobot, "--out", out, "--steer-deadband",
                       "0.5"}) == 1);
  CHECK_FALSE(fs::exists(out));
}

TEST_CASE("serl commission stops at a calibration the logs do not bear out", "[apps][commission]") {
  const fs::path dir = FreshTempDir("commission_unexplained");
  // The pose sensor's x and y read swapped (a mirrored frame): no wheel parameters explain it.
  const std::string log = TrailLog(dir, 40.0);
  const std::string out = (dir / "out").string();
  CHECK(RunCommission({"--log", log, "--robot", kDefaultRobot, "--out", out, "--columns",
                       "x_m=y_m,y_m=x_m"}) == 1);
  CHECK_FALSE(fs::exists(out + "/robot.yaml"));
  CHECK_FALSE(fs::exists(out + "/train"));
}

}  // namespace serl
