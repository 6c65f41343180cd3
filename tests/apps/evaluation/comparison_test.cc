// serl compare and its scenarios.
#include "serl/evaluation/comparison.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <limits>
#include <sstream>

#include "serl/agents/checkpoint.h"
#include "serl/cli/command.h"
#include "serl/dynamics/simulator_factory.h"
#include "serl/evaluation/actor_policy.h"
#include "serl/evaluation/analytic_policy.h"
#include "serl/evaluation/comparison_run.h"
#include "serl/evaluation/environment_factory.h"
#include "serl/evaluation/statistics.h"
#include "serl/evaluation/test_protocol.h"
#include "serl/io/atomic_file.h"
#include "serl/io/csv_table.h"
#include "serl/io/gains_file.h"
#include "serl/io/goal_file.h"
#include "serl/io/train_config.h"
#include "support/temp_paths.h"

namespace serl {
namespace {

namespace fs = std::filesystem;

// Drives every wheel forward at the same commanded speed for `seconds`; returns the true pose.
Pose2 DriveStraight(Simulator& simulator, double spin_radps, double seconds) {
  simulator.Reset(Pose2{}, 1);
  WheelCommands forward;
  for (WheelCommand& c : forward) c = {0.0, spin_radps};
  simulator.Command(forward);
  simulator.Advance(seconds);
  return simulator.TruePose();
}

// A tiny untrained actor, written to DIR/tiny.policy with the provenance a trained one carries
// (kinematic simulator, the default environment).
std::string WriteTinyPolicy(const fs::path& dir) {
  TrainConfig config;
  config.sim = "kinematic";
  PoseRegulationEnv env = MakeEnvironment(config, RobotParams{}, SimKind::kKinematic);
  Mlp<float> actor({env.ObservationSize(), 8, kActionSize}, OutputActivation::kTanh);
  Rng rng(1);
  actor.InitPyTorchDefault(rng);
  std::string provenance = "serl_policy:\n  preset: \"tiny\"\nconfig:\n";
  std::istringstream lines(TrainConfigText(config));
  for (std::string line; std::getline(lines, line);) provenance += "  " + line + "\n";
  const std::string policy = (dir / "tiny.policy").string();
  WriteFileAtomically(policy, PolicyFileBytes(actor, provenance));
  return policy;
}

}  // namespace

// The compare table's effort and steering-reversal columns rest on these two formulas: a
// scripted policy whose commands are known gives them by hand.
TEST_CASE("compare's effort and steering reversals match a hand-computed episode",
          "[apps][compare]") {
  TrainConfig config;
  config.sim = "kinematic";
  config.env.max_steps = 20;  // the far goal is never reached: 20 steps exactly
  PoseRegulationEnv env = MakeEnvironment(config, RobotParams{}, SimKind::kKinematic);
  // Every wheel at 40% of the wheel speed limit, its steering alternating +0.1, −0.1, ... rad.
  int step = 0;
  const PolicyFn wiggle = [&step](const PoseRegulationEnv&, Action* action) {
    const double steer = step++ % 2 == 0 ? 0.1 : -0.1;
    for (std::size_t i = 0; i < kNumWheels; ++i) {
      (*action)[3 * i] = 0.4;
      (*action)[3 * i + 1] = std::sin(steer);
      (*action)[3 * i + 2] = std::cos(steer);
    }
  };
  const ComparisonRow row =
      MeasureController(env, {Pose2{3.0, 0.0, 0.0}}, wiggle, config.Classifier());
  // Effort: mean over steps of Σ_i (commanded speed / v_max)² = 4 · 0.4².
  CHECK(row.effort == Approx(4 * 0.16).epsilon(1e-12));
  // Reversals: the first step moves each steer from 0 to +0.1 (no earlier direction); each of
  // the 19 later steps turns it back the other way: 19 per wheel, 76 in the episode.
  CHECK(row.reversals == 76.0);
  CHECK(row.success_rate == 0.0);
  // The test protocol (serl eval, a run's tests) reports the same, per episode.
  step = 0;
  const TestReport report = RunTestProtocol(env, {Pose2{3.0, 0.0, 0.0}, Pose2{3.0, 1.0, 0.0}},
                                            wiggle, config.Classifier(), false);
  CHECK(report.mean_effort == Approx(4 * 0.16).epsilon(1e-12));
  // The second episode starts from a zero steer history again (and at step 20, +0.1): 76 too.
  CHECK(report.steering_reversals_per_episode == 76.0);
  CHECK_THAT(SummaryJson(report, ""), Catch::Contains("\"steering_reversals_per_episode\": ") &&
                                          Catch::Contains("\"mean_effort\": 0.64"));
}

TEST_CASE("summary.json stays valid JSON when a statistic is not finite", "[apps][eval]") {
  TestReport report;
  report.success_rate = 0.5;
  report.median_final_lin = std::numeric_limits<double>::quiet_NaN();
  report.p95_final_ang = std::numeric_limits<double>::infinity();
  const std::string json = SummaryJson(report, "  \"episodes\": 3");
  CHECK_THAT(json, Catch::Contains("\"median_final_lin\": null,") &&
                       Catch::Contains("\"p95_final_ang\": null,") &&
                       Catch::Contains("\"success_rate\": 0.5,"));
  CHECK(json.find("nan") == std::string::npos);
  CHECK(json.find("inf") == std::string::npos);
}

TEST_CASE("the test CSV's normalized distances agree with its labels", "[apps][eval]") {
  TestReport report;
  ClassifierConfig c;  // the ∞-norm reading, where the larger component decides
  c.serious_failure_rule = SeriousFailureRule::kWorstComponent;
  // A heading that started 0.01 rad off and ended 0.048 rad off is done (inside 0.05 rad): a
  // failure by its position, not a serious failure by its heading.
  for (const EpisodeDistances& d :
       {EpisodeDistances{1.0, 0.01, 0.5, 0.048}, EpisodeDistances{1.0, 0.2, 0.98, 0.1},
        EpisodeDistances{1.0, 0.2, 0.01, 0.02}}) {
    EpisodeResult r;
    r.distances = d;
    r.label = Classify(d, c);
    report.episodes.push_back(r);
  }
  const CsvTable t = CsvTable::Parse(TestEpisodesCsv(report, c), "best.csv");
  REQUIRE(t.rows() == 3);
  for (std::size_t k = 0; k < t.rows(); ++k) {
    const double worst = std::max(t.Number(k, "norm_lin"), t.Number(k, "norm_ang"));
    const bool serious = t.Text(k, "label") == "SF";
    CHECK(serious == (t.Text(k, "label") != "S" && worst >= 1.0 - c.serious_failure_margin));
  }
  CHECK(t.Number(0, "norm_ang") == 0.0);
  CHECK(t.Text(0, "label") == "F");
  CHECK(t.Text(1, "label") == "SF");
  CHECK(t.Text(2, "label") == "S");
}

// Eq. (K10) claims that no controller gets there sooner; the tuned analytic controller, on both
// simulators, takes longer on every goal it reaches, also than eq. (K11) from its own starts
// alone, but not by much: the bound is informative. The screw law (A2) is faster than eq. K11's
// own starts lead on one goal in 40 (goal 17: 2.60 s against 2.628 s, a local optimum of SLSQP's),
// so it is held to the optimum as serl compare solves it, also started from its trajectories.
TEST_CASE("no controller reaches a goal sooner than the time bound or the minimum time",
          "[apps][compare]") {
  const RobotParams robot;
  const TrainConfig config;
  std::vector<Pose2> goals = LoadGoalFile(std::string(SERL_TEST_DATA_DIR) + "/goals/test200.csv");
  goals.resize(40);
  const std::vector<double> bounds = TimeBoundsS(robot, goals, config.Classifier());
  const GoalTolerance tolerance{config.Classifier().success_distance_m,
                                config.Classifier().success_angle_rad};
  std::vector<double> cold;  // eq. (K11) from its own starts alone
  for (const Pose2& goal : goals) {
    const MinimumTimeResult result = SolveMinimumTime(robot, Pose2{}, goal, tolerance);
    REQUIRE(result.found);
    cold.push_back(result.trajectory.time_s);
    CHECK(cold.back() >= bounds[cold.size() - 1]);
  }
  const AnalyticGains gains =
      LoadGainsFile(std::string(SERL_TEST_DATA_DIR) + "/controllers/analytic.yaml");
  AnalyticGains screw_gains = gains;
  screw_gains.law = AnalyticLaw::kScrew;
  const auto rows_of = [&](const AnalyticGains& law) {
    std::vector<ComparisonRow> rows;
    for (SimKind sim : {SimKind::kKinematic, SimKind::kOde}) {
      PoseRegulationEnv env = MakeEnvironment(config, robot, sim);
      rows.push_back(MeasureController(env, goals, AnalyticPolicy(AnalyticController(robot, law)),
                                       config.Classifier()));
    }
    return rows;
  };
  const std::vector<ComparisonRow> proportional = rows_of(gains), screw = rows_of(screw_gains);
  const std::vector<double> warm =
      ComputeMinimumTimes(robot, goals, config.Classifier(), screw, 2).time_s;
  const auto check = [&](const std::vector<ComparisonRow>& rows,
                         const std::vector<double>& optimum) {
    for (const ComparisonRow& row : rows) {
      std::vector<double> ratios;
      for (std::size_t g = 0; g < goals.size(); ++g) {
        if (!row.reached[g]) continue;
        INFO("goal " << g);
        CHECK(row.time_s[g] >= bounds[g]);
        CHECK(row.time_s[g] >= optimum[g]);
        ratios.push_back(row.time_s[g] / bounds[g]);
      }
      REQUIRE(ratios.size() >= 39);
      CHECK(Quantile(ratios, 0.5) > 1.0);
      CHECK(Quantile(ratios, 0.5) < 1.5);
    }
  };
  {
    INFO("the proportional law, against the cold optimum");
    check(proportional, cold);
  }
  INFO("the screw law, against the optimum started from it too");
  check(screw, warm);
  for (std::size_t g = 0; g < goals.size(); ++g) CHECK(warm[g] >= bounds[g]);
}

// A plant faster than the robot file says (wheels a quarter larger, and their speed limit with
// them) reaches long goals sooner than eq. (K10) allows for the file: compare counts those cells
// and says so.
TEST_CASE("compare warns of cells that beat the time bound, and only then", "[apps][compare]") {
  const fs::path dir = testing::FreshTempDir("compare_beating_bound");
  const std::string data = SERL_TEST_DATA_DIR;
  std::string robot_text = ReadFile(data + "/robots/default.yaml");
  for (std::size_t at = robot_text.find("radius_m: 0.10"); at != std::string::npos;
       at = robot_text.find("radius_m: 0.10", at))
    robot_text.replace(at, 14, "radius_m: 0.125");
  const std::size_t limit = robot_text.find("wheel_speed_mps: 1.0");
  REQUIRE(limit != std::string::npos);
  robot_text.replace(limit, 20, "wheel_speed_mps: 1.25");
  const std::string big_wheels = (dir / "big_wheels.yaml").string();
  WriteFileAtomically(big_wheels, robot_text);
  ComparisonSetup setup;
  setup.controllers = {{"analytic", TrainConfig{},
                        LoadGainsFile(data + "/controllers/analytic.yaml"), std::nullopt}};
  setup.scenarios = {Scenario::kNominal};
  setup.goals = {Pose2{2.5, 0.0, 0.0}, Pose2{-2.0, 2.0, 1.0}, Pose2{0.0, -2.5, -0.5}};
  setup.sim = SimKind::kKinematic;
  setup.minimum_time = false;
  std::ostringstream progress;
  const ComparisonResult honest = RunComparison(setup, progress);
  CHECK(honest.cells_beating_bound == 0);
  CHECK_THAT(TimeReferencesText(honest), !Catch::Contains("WARNING"));
  setup.plant_robot_path = big_wheels;
  const ComparisonResult fast = RunComparison(setup, progress);
  CHECK(fast.cells_beating_bound == 3);
  CHECK_THAT(TimeReferencesText(fast),
             Catch::Contains("WARNING: 3 (controller, scenario, goal) cells reached the goal "
                             "sooner than eq. K10 allows"));
}

TEST_CASE("the mismatch scenario shrinks the front-left wheel and turns the front-right encoder",
          "[apps][compare]") {
  const RobotParams robot;
  const RobotParams truth = TrueRobot(robot, ScenarioPlant(Scenario::kMismatch));
  CHECK(truth.wheels[0].radius_m == Approx(0.095));
  CHECK(truth.wheels[1].steer_offset_rad == Approx(3.0 * kPi / 180.0));
  // The same straight command now curves: the small left wheel and the turned right one.
  auto nominal = MakeSimulator(SimKind::kKinematic, robot);
  auto mismatched = MakeSimulator(SimKind::kKinematic, robot, ScenarioPlant(Scenario::kMismatch));
  const Pose2 a = DriveStraight(*nominal, 5.0, 2.0);
  const Pose2 b = DriveStraight(*mismatched, 5.0, 2.0);
  CHECK(a.theta_rad == Approx(0.0).margin(1e-9));
  CHECK(std::abs(b.theta_rad) > 0.005);
  CHECK(b.x_m < a.x_m);
}

TEST_CASE("the wheel-fault scenario kills the rear-left drive motor", "[apps][compare]") {
  const RobotParams robot;
  const PlantOptions fault = ScenarioPlant(Scenario::kWheelFault);
  CHECK(fault.drive_torque_scale[2] == 0.0);
  // On ODE, only the rear-left wheel asked to spin: with its motor dead nothing moves.
  auto ode = MakeSimulator(SimKind::kOde, robot, fault);
  ode->Reset(Pose2{}, 1);
  WheelCommands only_rl{};
  only_rl[2] = {0.0, 8.0};
  ode->Command(only_rl);
  ode->Advance(1.0);
  CHECK(std::abs(ode->State().wheels[2].spin_rate_radps) < 0.5);
  CHECK(std::hypot(ode->TruePose().x_m, ode->TruePose().y_m) < 0.01);
}

TEST_CASE("the noise scenario adds sensor noise of the stated size", "[apps][compare]") {
  const PlantOptions noise = ScenarioPlant(Scenario::kNoise);
  auto simulator = MakeSimulator(SimKind::kKinematic, RobotParams{}, noise);
  simulator->Reset(Pose2{}, 3);
  double sum_sq = 0.0;
  const int samples = 400;
  for (int k = 0; k < samples; ++k) {
    simulator->Advance(0.05);
    const double dx = simulator->State().pose.x_m - simulator->TruePose().x_m;
    sum_sq += dx * dx;
  }
  CHECK(std::sqrt(sum_sq / samples) == Approx(noise.pose_noise_m).epsilon(0.15));
  CHECK(ScenarioPlant(Scenario::kNominal).HasSensorNoise() == false);
}

TEST_CASE("serl compare on two controllers and two goals writes the table and every figure",
          "[apps][compare]") {
  const fs::path dir = fs::temp_directory_path() / "serl_test_compare";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string policy = WriteTinyPolicy(dir);
  const std::string goals = (dir / "goals.csv").string();
  WriteFileAtomically(goals, "x,y,theta\n1.0,0.5,0.5\n-0.5,1.0,-1.0\n");
  // The analytic controller as a config runs it: stopping at a fifth of the tolerance.
  const std::string inside = (dir / "inside.yaml").string();
  WriteFileAtomically(inside, "preset: residual\nenv:\n  stop_tolerance_scale: 0.2\n");
  const std::string out = (dir / "cmp").string();
  REQUIRE(
      RunCompare({"--controller", "analytic", "--controller", "tiny=" + policy, "--controller",
                  "inside=analytic:" + inside, "--goals", goals, "--sim", "kinematic", "--scenario",
                  "nominal", "--scenario", "wheel-fault", "--out", out, "--plot-goals", "2"}) == 0);
  const CsvTable table = CsvTable::Read(out + "/table.csv");
  REQUIRE(table.rows() == 6);
  CHECK(table.Text(0, "controller") == "analytic");
  CHECK(table.Text(1, "scenario") == "wheel-fault");
  CHECK(table.Text(2, "controller") == "tiny");
  CHECK(table.Text(4, "controller") == "inside");
  CHECK(table.Number(0, "success_rate") == 1.0);
  CHECK(table.Number(4, "success_rate") == 1.0);
  CHECK(table.Number(0, "final_lin_median_m") > 0.02);  // stops just inside 0.05 m
  CHECK(table.Number(4, "final_lin_median_m") < 0.01);
  CHECK(table.Number(4, "time_median_s") > table.Number(0, "time_median_s"));
  CHECK(table.Number(0, "time_over_bound_median") > 1.0);
  CHECK_THAT(ReadFile(out + "/table.txt"), Catch::Contains("lower bound on the time to goal"));
  CHECK_THAT(ReadFile(out + "/table.txt"), Catch::Contains("minimum time of the kinematic model"));
  // One row per controller, scenario and goal; the optimum between the bound and every time
  // taken (eq. K11 on the simulator it is the exact model of).
  const CsvTable per_goal = CsvTable::Read(out + "/goals.csv");
  REQUIRE(per_goal.rows() == 12);
  CHECK(per_goal.Text(2, "controller") == "analytic");
  CHECK(per_goal.Text(2, "scenario") == "wheel-fault");
  CHECK(per_goal.Number(3, "goal") == 1.0);
  CHECK(per_goal.Number(1, "theta") == -1.0);
  for (std::size_t r = 0; r < per_goal.rows(); ++r) {
    CHECK(per_goal.Number(r, "optimum_s") >= per_goal.Number(r, "bound_s"));
    if (per_goal.Number(r, "success") == 1.0)
      CHECK(per_goal.Number(r, "time_s") >= per_goal.Number(r, "optimum_s"));
  }
  CHECK(table.Number(0, "time_over_optimum_median") >= 1.0);
  CHECK(table.Number(0, "time_over_optimum_p95") >= table.Number(0, "time_over_optimum_median"));
  // The cells ran at once on every core (the default); on one thread, the same table.
  REQUIRE(RunCompare({"--controller", "analytic",
                      "--controller", "tiny=" + policy,
                      "--controller", "inside=analytic:" + inside,
                      "--goals",      goals,
                      "--sim",        "kinematic",
                      "--scenario",   "nominal",
                      "--scenario",   "wheel-fault",
                      "--out",        out + "_one",
                      "--plot-goals", "2",
                      "--threads",    "1"}) == 0);
  CHECK(ReadFile(out + "_one/table.csv") == ReadFile(out + "/table.csv"));
  // A residual preset's base alone is the analytic controller, bit for bit.
  const std::string base = (dir / "base.yaml").string();
  WriteFileAtomically(base, "preset: residual\n");
  REQUIRE(RunCompare({"--controller", "analytic", "--controller", "base=analytic:" + base,
                      "--goals", goals, "--sim", "kinematic", "--scenario", "nominal", "--out",
                      out + "_base"}) == 0);
  const CsvTable same = CsvTable::Read(out + "_base/table.csv");
  REQUIRE(same.rows() == 2);
  for (const char* column : {"success_rate", "time_median_s", "path_mean_m", "final_lin_median_m",
                             "effort", "steering_reversals"})
    CHECK(same.Number(0, column) == same.Number(1, column));
  // Two gains files in one run, each under its name: the shipped screw law's drives otherwise.
  REQUIRE(
      RunCompare({"--controller", "analytic", "--controller",
                  "screw=analytic=" + std::string(SERL_TEST_DATA_DIR) + "/controllers/screw.yaml",
                  "--goals", goals, "--sim", "kinematic", "--scenario", "nominal", "--out",
                  out + "_screw", "--no-minimum-time"}) == 0);
  const CsvTable laws = CsvTable::Read(out + "_screw/table.csv");
  REQUIRE(laws.rows() == 2);
  CHECK(laws.Text(1, "controller") == "screw");
  CHECK(laws.Number(1, "success_rate") == 1.0);
  CHECK(laws.Number(1, "path_mean_m") != laws.Number(0, "path_mean_m"));
  CHECK(RunCompare({"--controller", "screw=analytic=" + goals, "--goals", goals}) == 1);
  // Without eq. K11: the same table otherwise, its optimum cells empty, no optimum line.
  REQUIRE(RunCompare({"--controller", "analytic", "--controller", "base=analytic:" + base,
                      "--goals", goals, "--sim", "kinematic", "--scenario", "nominal", "--out",
                      out + "_no_optimum", "--no-minimum-time"}) == 0);
  const CsvTable quick = CsvTable::Read(out + "_no_optimum/table.csv");
  REQUIRE(quick.rows() == 2);
  CHECK(quick.header() == same.header());
  CHECK(quick.Text(0, "time_over_optimum_median").empty());
  CHECK(quick.Text(1, "time_over_optimum_p95").empty());
  for (const char* column : {"success_rate", "time_median_s", "steering_reversals"})
    CHECK(quick.Text(0, column) == same.Text(0, column));
  const std::string quick_text = ReadFile(out + "_no_optimum/table.txt");
  CHECK_THAT(quick_text, Catch::Contains("lower bound on the time to goal"));
  CHECK_THAT(quick_text, !Catch::Contains("minimum time") && !Catch::Contains("nan"));
  const CsvTable quick_goals = CsvTable::Read(out + "_no_optimum/goals.csv");
  REQUIRE(quick_goals.rows() == 4);
  CHECK(quick_goals.Text(0, "optimum_s").empty());
  CHECK(quick_goals.Number(0, "bound_s") > 0.0);
  for (const char* column :
       {"time_median_s", "time_p95_s", "path_mean_m", "final_lin_median_m", "final_lin_p95_m",
        "final_ang_median_rad", "final_ang_p95_rad", "effort", "steering_reversals"})
    CHECK(table.HasColumn(column));
  for (const char* figure : {"ccdf.png", "trajectories.png", "success.png"})
    CHECK(fs::file_size(fs::path(out) / figure) > 1000);
  CHECK(RunCompare({"--controller", "analytic", "--scenario", "earthquake"}) == 1);
  CHECK(RunCompare({"--controller", "ours"}) == 1);  // no policy file
  CHECK(RunCompare({"--controller", "analytic", "--threads", "-1"}) == 1);
  CHECK(RunCompare({"--controller", "x=" + goals, "--goals", goals}) == 1);  // not a policy
  CHECK(RunCompare({"--controller", "x=analytic:" + (dir / "absent.yaml").string(), "--goals",
                    goals}) == 1);
  fs::remove_all(dir);
}

TEST_CASE("serl compare --env changes one controller's environment, and refuses what it cannot",
          "[apps][compare]") {
  const fs::path dir = fs::temp_directory_path() / "serl_test_compare_env";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string policy = WriteTinyPolicy(dir);
  const std::string goals = (dir / "goals.csv").string();
  WriteFileAtomically(goals, "x,y,theta\n1.0,0.5,0.5\n-0.5,1.0,-1.0\n");
  const auto write = [&](const std::string& name, const std::string& text) {
    return testing::WriteTestFile(dir, name, text);
  };
  const std::string inside = write("inside.yaml", "env:\n  stop_tolerance_scale: 0.2\n");
  const std::string short_episodes = write("short.yaml", "env:\n  max_steps: 2\n");
  const std::vector<std::string> common = {
      "--controller", "analytic", "--controller", "tiny=" + policy, "--goals",
      goals,          "--sim",    "kinematic",    "--scenario",     "nominal"};
  const auto compare = [&](const std::string& out, std::vector<std::string> extra) {
    std::vector<std::string> args = common;
    args.insert(args.end(), extra.begin(), extra.end());
    args.insert(args.end(), {"--out", (dir / out).string()});
    return RunCompare(args);
  };
  REQUIRE(compare("plain", {}) == 0);
  REQUIRE(compare("env", {"--env", "analytic=" + inside, "--env", "tiny=" + short_episodes}) == 0);
  const CsvTable plain = CsvTable::Read((dir / "plain/table.csv").string());
  const CsvTable changed = CsvTable::Read((dir / "env/table.csv").string());
  REQUIRE(changed.rows() == 2);
  // The analytic controller now drives on to a fifth of the tolerance, the policy stops after
  // two steps (0.1 s at most 1 m/s), each only in its own row.
  CHECK(plain.Number(0, "final_lin_median_m") > 0.02);
  CHECK(changed.Number(0, "success_rate") == 1.0);
  CHECK(changed.Number(0, "final_lin_median_m") < 0.01);
  CHECK(plain.Number(1, "path_mean_m") > 0.2);
  CHECK(changed.Number(1, "path_mean_m") < 0.1 + 1e-9);

  // Refused before anything is written: no '=', an unknown controller, a file with more than
  // env:, an invalid value, another observation than the actor reads, a scoring tolerance.
  const std::string training = write("training.yaml", "env:\n  max_steps: 2\ntd3:\n  tau: 0.1\n");
  const std::string wide = write("wide.yaml", "env:\n  steer_deadband_rad: 0.5\n");
  const std::string paper = write("paper.yaml", "env:\n  observation: paper\n");
  const std::string tolerance = write("tolerance.yaml", "env:\n  success_distance_m: 0.1\n");
  // What the actor was trained on (its rate, what a speed means), and a stop no sensor resolves.
  const std::string rate = write("rate.yaml", "env:\n  control_dt_s: 1\n");
  const std::string gain = write("gain.yaml", "env:\n  action_speed_gain: 2\n");
  const std::string stop = write("stop.yaml", "env:\n  stop_tolerance_scale: 1e-300\n");
  for (const std::string& bad :
       {std::string("tiny"), "nobody=" + inside, "tiny=" + training, "tiny=" + wide,
        "tiny=" + paper, "tiny=" + tolerance, "tiny=" + rate, "tiny=" + gain, "tiny=" + stop,
        "tiny=" + (dir / "absent.yaml").string()}) {
    CAPTURE(bad);
    CHECK(compare("refused", {"--env", bad}) == 1);
    CHECK_FALSE(fs::exists(dir / "refused"));
  }
  fs::remove_all(dir);
}

TEST_CASE("each shipped policy rebuilds its environment from its provenance and drives",
          "[apps][compare]") {
  // Their tables: data/policies/<name>.yaml (92.5%, and 100% for the deploy ones, on all 200).
  const std::string name = GENERATE("ours", "ours_deploy", "residual_deploy");
  const std::string path = std::string(SERL_TEST_DATA_DIR) + "/policies/" + name + ".policy";
  const Policy policy = ParsePolicyFile(ReadFile(path), path);
  TrainConfig config;
  ApplyTrainConfigSection(policy.provenance, path, "config", &config);
  CHECK(config.preset == name);
  CHECK(config.sim == "ode");
  PoseRegulationEnv env = MakeEnvironment(config, RobotParams{}, SimKind::kOde);
  CheckActorFits(policy.actor, env, path);
  ActorPolicy actor(policy.actor);
  std::vector<Pose2> goals = LoadGoalFile(std::string(SERL_TEST_DATA_DIR) + "/goals/test200.csv");
  goals.resize(10);
  const TestReport report =
      RunTestProtocol(env, goals, actor.AsFunction(), config.Classifier(), false);
  CHECK(report.success_rate >= 0.8);
}

TEST_CASE("tables use one quantile: linear interpolation between order statistics",
          "[apps][compare]") {
  CHECK(Quantile({4.0, 1.0, 3.0, 2.0}, 0.5) == Approx(2.5));
  CHECK(Quantile({4.0, 1.0, 3.0, 2.0}, 0.95) == Approx(3.85));
  CHECK(Quantile({7.0}, 0.95) == 7.0);
  CHECK(Quantile({}, 0.5) == 0.0);
}

TEST_CASE("each controller is paired with its scenario's first over the same goals",
          "[apps][compare]") {
  const auto row = [](std::string controller, std::string scenario, std::vector<bool> reached,
                      std::vector<double> time_s) {
    ComparisonRow r;
    r.controller = std::move(controller);
    r.scenario = std::move(scenario);
    r.reached = std::move(reached);
    r.time_s = std::move(time_s);
    return r;
  };
  std::vector<ComparisonRow> rows = {
      row("a", "nominal", {true, true, true, false}, {3.0, 4.0, 5.0, 20.0}),
      row("a", "noise", {true, true, true, true}, {3.0, 3.0, 3.0, 3.0}),
      row("b", "nominal", {true, false, true, true}, {2.5, 20.0, 4.5, 6.0}),
      row("b", "noise", {true, true, true, true}, {3.5, 3.5, 3.5, 3.5})};
  CompareWithFirst(&rows);
  CHECK(rows[0].mcnemar_p == 1.0);
  CHECK(rows[0].time_difference_median_s == 0.0);
  CHECK(rows[2].mcnemar_p == McNemarExactP(1, 1));  // each lost one goal the other reached
  CHECK(rows[2].paired_goals == 2);
  CHECK(rows[2].time_difference_median_s == Approx(-0.5));
  CHECK(rows[3].paired_goals == 4);
  CHECK(rows[3].time_difference_median_s == Approx(0.5));  // against noise's own first
  CHECK(rows[3].time_difference_interval.low == Approx(0.5));
  CHECK(rows[3].time_difference_interval.high == Approx(0.5));
}

}  // namespace serl
