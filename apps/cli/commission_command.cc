// serl commission: a new robot from its logs to a verified controller, in five stages
// (docs/commissioning.md): calibrate, tune the analytic law, train in the calibrated model,
// compare both on the ODE plant, write the report.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>

#include "serl/agents/checkpoint.h"
#include "serl/cli/cli_options.h"
#include "serl/cli/command_steps.h"
#include "serl/cli/commission_report.h"
#include "serl/cli/commission_targets.h"
#include "serl/control/env_config.h"
#include "serl/evaluation/analytic_policy.h"
#include "serl/evaluation/environment_factory.h"
#include "serl/evaluation/test_protocol.h"
#include "serl/figures/run_figures.h"
#include "serl/io/atomic_file.h"
#include "serl/io/csv_table.h"
#include "serl/io/data_paths.h"
#include "serl/io/directory_lock.h"
#include "serl/io/gains_file.h"
#include "serl/io/goal_file.h"
#include "serl/io/motion_log_file.h"
#include "serl/io/policy_provenance.h"
#include "serl/io/robot_file.h"
#include "serl/io/run_files.h"
#include "serl/io/train_config.h"
#include "serl/io/yaml_config.h"
#include "serl/training/trainer.h"

namespace serl {
namespace {

namespace po = boost::program_options;
namespace fs = std::filesystem;

constexpr char kUsage[] =
    "usage: serl commission --log LOG.csv [--log LOG.csv ...] --robot START.yaml --out DIR\n"
    "                       [--resume] [--preset NAME] [--seed N] [--episodes N]\n"
    "                       [--most-episodes N]\n"
    "                       [--goals FILE] [--tune-goals FILE] [--threads N]\n"
    "                       [--steer-deadband RAD]\n"
    "                       [--columns serl=theirs[*factor],...]\n"
    "Takes a new robot from its calibration logs (serl log --excitation trail, or a real\n"
    "robot's, docs/commissioning.md) to a verified controller, a line per stage:\n"
    "  1 calibrate  the start robot file to the logs (as serl calibrate --strict: a fit the\n"
    "               logs do not bear out stops here) -> DIR/robot.yaml and its report\n"
    "  2 tune       the analytic controller on the calibrated robot (ODE) -> DIR/analytic.yaml\n"
    "  3 train      the preset in the calibrated kinematic model only, the robot randomized\n"
    "               within the calibration's sigma and with the logs' sensor noise, CAPS x5,\n"
    "               each step's time lost against eq. K10 priced, each wheel steering as\n"
    "               the policy asks, not averaged (DIR/train.yaml), on to\n"
    "               --most-episodes while no model reaches 99% in the model ->\n"
    "               DIR/train/, DIR/controller.policy (of the most successful\n"
    "               models, the one with the fewest steering reversals, its stop confirmed\n"
    "               by the measured pose and its estimate stopping at 0.8 of the tolerance,\n"
    "               with the widest steering deadband up to 0.05 rad\n"
    "               that keeps its success in the model, and a 0.1 cross-speed band on top\n"
    "               for a chattering one if it keeps it);\n"
    "               a short first run that misses the deploy targets in the model, or one\n"
    "               whose training episodes reached the goal in fewer than 7.5% of its\n"
    "               first half (stopped there), is followed by one of the next seed\n"
    "               (DIR/train_2/), and the better ships (DIR/controller_choice.txt)\n"
    "  4 compare    both on the ODE robot of DIR/robot.yaml, four scenarios -> DIR/compare/\n"
    "  5 report     DIR/report.md with its figures\n"
    "--resume continues a commission that was stopped, skipping the stages it finished.";

// The least a log must span: calibration compares motion over 1 s windows, and a log much
// shorter than the 120 s the docs ask for cannot show every wheel coasting both ways.
constexpr double kShortestLogS = 20.0;
// The randomization drawn around the calibrated robot: three of its σ, within these bounds.
constexpr double kSigmas = 3.0;
constexpr double kLeastRadiusSpread = 0.005, kMostRadiusSpread = 0.1;
constexpr double kLeastOffsetSpread = 0.005, kMostOffsetSpread = 0.1;

// ours_deploy in the kinematic model has its first 100% model of test200 at about episode 80
// (docs/commissioning.md); its 400 would take most of the three minutes a commission may.
constexpr int kDefaultEpisodes = 80;
// Training goes on up to this many episodes while no model reaches kModelSuccessTarget.
constexpr int kDefaultMostEpisodes = 160;
// The kinematic model's wheels follow every steering command at once, so a policy that
// chatters loses nothing there and learns to (its reversals per episode grew from 45 at
// episode 53 to 174 at 237, docs/commissioning.md); CAPS' smoothness terms weigh this much more
// than in the preset. 5 halved the reversals on ODE at the same success; 10 was slower and
// rougher.
constexpr double kModelSmoothnessScale = 5.0;
// Eq. (1) asks the policy to track the ideal reference, which slows down near the goal, so the
// model-trained controller was 1.12-1.26x the tuned law's time on ODE. Each step's time lost
// against eq. K10 (env.reward.time_lost) at this weight took the default robot from 1.16 to
// 1.07x and a 1.2 m/s robot from 1.17-1.20x to 1.05-1.07x, with fewer reversals; 0.3 did little
// (docs/commissioning.md).
constexpr double kModelTimeLostWeight = 1.0;
// Each wheel steers as the policy asks, not to the binomial mean of its last 3 asks
// (ours_deploy's env.steer_average_steps, against chatter on ODE): in the model the average only
// lags the steering, by about a control step, which on a fast robot is most of its margin (at
// 1.8 m/s a step is 9 cm). Without it 15 of 16 robots' controllers met every target on ODE, not
// 10, each on its first run; the 1.4-1.8 m/s robots' went from 1.14-1.51x the tuned law's time
// to 1.03-1.14x, with fewer reversals (docs/commissioning.md "Steering as asked").
constexpr int kModelSteerAverageSteps = 1;
// Steering deadbands tried on the shipped model after training, widest first: the widest whose
// success on the goal set in the model is not below the model's own ships with it. Added after
// training it cost the default robot nothing on ODE and took its reversals from 21-29 to 15-17
// per episode at 0.05 rad (trained with it, the small robot lost success: docs/commissioning.md).
constexpr double kDeployDeadbands_rad[] = {0.05, 0.03, 0.02};
// The estimate's stop set the candidate deploys with, widened from the preset's 0.6 of the
// tolerance: the measured pose confirming the stop (env.stop_checks_measurement) now guards what
// the narrower set guarded, an estimate that lags a slip, and the narrow set made a fast robot
// creep (at 1.8 m/s it moves 9 cm a step, and the estimate had to land within 3 cm). On the 14
// commissions that shipped the same model either way, 0.8 took up to 0.13x of the law's time
// (0.01-0.06x on most) and 0.2-10 reversals off on ODE, every success the same but with sensor
// noise (-1.5 to +3 points). 1.0, tried on 8 of them, took 0-0.03x more off and cost 0.5-6.5 points
// of the noise success against 0.8: a noisy reading inside the tolerance confirms a robot just
// outside it (docs/commissioning.md "A wider stop, now that the sensor confirms it").
constexpr double kDeployStopToleranceScale = 0.8;
// Then the cross-speed band (env.steer_deadband_cross_speed: the steer holds while the velocity
// it misses is within this fraction of the speed limit), tried the same way on top of the angle
// band. With the time priced the controllers had time to spare and reversals to lose: at 0.1
// the default robot's seeds 1 and 5 went from 17.6-24.6 reversals on ODE to 11.2-15.8, at
// 1.06-1.14x the law's time instead of 1.04-1.09x and 97.5-100% success (0.15 cost up to 5.5
// points of it; docs/commissioning.md). It is tried only on a candidate whose reversals in the
// model are above kReversalsForCrossSpeedBand: it costs time, and it cost success before the
// deadlock below was mended (a 1.2 m/s robot whose controller had 12.1 in the model fell to
// 95-98.5% with it). ODE showed up to 7.1 more reversals than the model (a 0.7 m/s robot's
// controller, 13.3 there and 20.4 on ODE with sensor noise), so above 12 a controller may miss
// the 20 of the targets; four at 13.1-14.0 in the model, given the band with serl compare --env,
// lost 5-7 reversals on ODE at 0.01-0.03x the law's time and no success (docs/commissioning.md "A
// wider stop, now that the sensor confirms it"). Nor on one slower than kModelTimeRatioTarget in
// the model: the band trades time for smoothness: the 1.5 m/s robot's controller, 1.17x the law
// there, was up to 0.06x the law's time slower on ODE with it. (It also fell from 100% to 89-94%
// then, but that was the band holding wheels a quarter turn off their steer, since mended:
// docs/control.md "Smoothness".)
constexpr double kDeployCrossSpeedBand = 0.1;
constexpr double kReversalsForCrossSpeedBand = 12.0;
// A first run that misses the deploy targets in the model (serl/cli/commission_targets.h) is
// followed by a second only if it took at most this many steps of the model: the default robot's 80
// episodes took 17 823 at about 365 steps/s on 2 cores, so two such runs leave the commission
// within its three minutes. (Not on every machine of the kind: on one that trained at 220-260
// steps/s, an 80 kg robot's two runs of 19 152 and 19 932 steps took 153 s and its commission
// 3 min 5 s.) Counted in steps, not seconds, so that the same inputs make the same commission on
// any machine.
constexpr long kSecondRunStepBudget = 22000;
// A first run whose training episodes reached the goal less often than this over its first half
// has not begun to learn the task: it stops there, and the next seed's run takes over, whatever
// the steps. With the time priced, the default robot's seed 2 drove away from the goal in most
// of its 80 episodes, and its one model reached none of the 200 goals. Such runs reached it in 1
// of their first 40 episodes, the 43 runs that learned, on five robots, in 5 to 18 (40 for a
// residual; docs/commissioning.md). Stopping at the half saves the 40 s of the rest.
constexpr double kLeastTrainingSuccessAtHalf = 0.075;

struct Stage {
  const char* name;
  const char* summary;
};
constexpr Stage kStages[] = {{"calibrate", "the robot file to the logs"},
                             {"tune", "the analytic controller on the calibrated robot (ODE)"},
                             {"train", "in the calibrated kinematic model"},
                             {"compare", "both controllers on the ODE plant"},
                             {"report", "DIR/report.md"}};
constexpr int kStageCount = static_cast<int>(std::size(kStages));

double LogSeconds(const MotionLog& log) {
  return log.samples.size() < 2 ? 0.0 : log.samples.back().t_s - log.samples.front().t_s;
}

// `value` with 4 decimals.
std::string Fixed4(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.4f", value);
  return text;
}

// The training config of stage 3: the preset on the kinematic simulator of the calibrated
// robot, its radii and offsets drawn within kSigmas of the calibration's σ, its pose noise up
// to twice the logs' own; never less than the preset's own spreads (which cover the fixed
// perturbations of serl compare's scenarios); CAPS kModelSmoothnessScale times the preset's;
// time priced per step at kModelTimeLostWeight; no steering average.

std::string TrainingConfigText(const std::string& preset, const TrainConfig& base,
                               const CalibrationReport& report, const std::string& robot_path,
                               std::uint64_t seed, int episodes, double steer_deadband_rad) {
  double radius = 0.0, offset = 0.0;
  for (const CalibratedParameter& p : report.parameters) {
    if (p.name.ends_with(".radius_m"))
      radius = std::max(radius, kSigmas * p.stddev / std::max(p.calibrated, 1e-9));
    if (p.name.ends_with(".steer_offset_rad")) offset = std::max(offset, kSigmas * p.stddev);
  }
  radius = std::clamp(std::max(radius, base.plant.randomize.radius_scale), kLeastRadiusSpread,
                      kMostRadiusSpread);
  offset = std::clamp(std::max(offset, base.plant.randomize.steer_offset_rad), kLeastOffsetSpread,
                      kMostOffsetSpread);
  const double pose_m =
      std::max(base.plant.randomize.pose_noise_m, 2.0 * report.pose_noise.position_m);
  const double pose_rad =
      std::max(base.plant.randomize.pose_noise_rad, 2.0 * report.pose_noise.heading_rad);
  std::string text =
      "# serl commission's stage 3: preset " + preset +
      " on the calibrated robot's kinematic model.\n"
      "# Radii and steering offsets are drawn within " +
      std::to_string(static_cast<int>(kSigmas)) +
      " sigma of the calibration\n"
      "# (robot.report.txt), the pose noise up to twice the logs' own estimate\n"
      "# (" +
      Fixed4(report.pose_noise.position_m) + " m, " + Fixed4(report.pose_noise.heading_rad) +
      " rad); none less than the preset's own. The model prices no steering\n"
      "# chatter, so CAPS weighs " +
      std::to_string(static_cast<int>(kModelSmoothnessScale)) +
      " times the preset's. Each step's time lost against\n"
      "# eq. K10 is priced (env.reward.time_lost), as eq. (1) alone trains a slow controller.\n"
      "# Each wheel steers as the policy asks (env.steer_average_steps): an average lags it.\n";
  text += "preset: " + preset + "\nsim: kinematic\nrobot: " + YamlQuoted(robot_path) +
          "\nseed: " + std::to_string(seed) + "\n";
  if (episodes > 0) text += "episodes: " + std::to_string(episodes) + "\n";
  text += "env:\n  steer_average_steps: " + std::to_string(kModelSteerAverageSteps) +
          "\n  reward:\n    time_lost: " + Fixed4(kModelTimeLostWeight) + "\n";
  if (steer_deadband_rad > 0.0)
    text += "  steer_deadband_rad: " + Fixed4(steer_deadband_rad) + "\n";
  const CapsConfig& caps = base.td3.caps;
  if (caps.enabled())
    text +=
        "td3:\n  caps_temporal_weight: " + Fixed4(kModelSmoothnessScale * caps.temporal_weight) +
        "\n  caps_spatial_weight: " + Fixed4(kModelSmoothnessScale * caps.spatial_weight) + "\n";
  text += "plant:\n  randomize:\n    radius_scale: " + Fixed4(radius) +
          "\n    steer_offset_rad: " + Fixed4(offset) + "\n    pose_noise_m: " + Fixed4(pose_m) +
          "\n    pose_noise_rad: " + Fixed4(pose_rad) + "\n";
  return text;
}

// The episodes a training run has logged whole (a row cut by a kill is not one).
int EpisodesLogged(const fs::path& run) {
  if (!fs::exists(run / "episodes.csv")) return 0;
  const std::string text = ReadFile((run / "episodes.csv").string());
  const auto lines = std::count(text.begin(), text.end(), '\n');
  return lines > 0 ? static_cast<int>(lines - 1) : 0;  // the header
}

// The model steps a training run has logged (episodes.csv's last env_steps; 0: none yet).
long EnvStepsLogged(const fs::path& run) {
  if (EpisodesLogged(run) == 0) return 0;
  const CsvTable episodes = CsvTable::Read((run / "episodes.csv").string());
  return static_cast<long>(episodes.Number(episodes.rows() - 1, "env_steps"));
}

// How many of a training run's first `episodes` episodes reached the goal (episodes.csv).
int TrainingSuccesses(const fs::path& run, int episodes) {
  const CsvTable log = CsvTable::Read((run / "episodes.csv").string());
  int successes = 0;
  for (std::size_t e = 0; e < log.rows() && static_cast<int>(e) < episodes; ++e)
    successes += log.Text(e, "label") == "S";
  return successes;
}

// The episodes of the run its models were last tested after (summary.json; 0: not yet).
int TestedEpisodes(const fs::path& run) {
  if (!fs::exists(run / "summary.json")) return 0;
  const std::string text = ReadFile((run / "summary.json").string());
  constexpr std::string_view kKey = "\"episodes\": ";
  const std::size_t at = text.find(kKey);
  return at == std::string::npos ? 0 : std::atoi(text.c_str() + at + kKey.size());
}

// Of the run's tested models (RUN/tests.csv: the goal set in the model), the most successful,
// and of those the one with the fewest steering reversals (the trainer's best.model is the first
// of them, however it steers).
struct ShippedModel {
  std::string path;
  double success{0.0};  // on the goal set in the model
};
ShippedModel SmoothestOfTheBest(const fs::path& train_dir) {
  const CsvTable tests = CsvTable::Read((train_dir / "tests.csv").string());
  std::size_t best = 0;
  for (std::size_t m = 1; m < tests.rows(); ++m) {
    const double success = tests.Number(m, "success_rate");
    const double best_success = tests.Number(best, "success_rate");
    if (success > best_success ||
        (success == best_success &&
         tests.Number(m, "steering_reversals") < tests.Number(best, "steering_reversals")))
      best = m;
  }
  return {(train_dir / tests.Text(best, "model")).string(), tests.Number(best, "success_rate")};
}

// A run's shipped model as it would deploy: its environment with the stop confirmed by the
// measured pose (env.stop_checks_measurement: the model's wheels never slip, so the policy never
// met an estimate that lags a slip as ODE's does; every episode the narrow robot's controllers
// failed on ODE, up to 23 of 800, and 240 of 800 of a 1.8 m/s robot's were such stops outside
// the tolerance: docs/commissioning.md "The stop the sensor confirms") and the estimate's stop
// set at kDeployStopToleranceScale of the tolerance, the widest of
// kDeployDeadbands_rad that keeps its success on `goals` (the comparison's, --goals) in the
// calibrated kinematic model (its own if none does, or if it was trained with as wide a deadband),
// then kDeployCrossSpeedBand on top if its reversals need it and that keeps the success too, and
// that environment's test in the model.
struct Candidate {
  std::string model;
  Policy policy;
  TrainConfig trained, deployed;
  InModelFigures in_model;  // on `goals` in the calibrated kinematic model, as deployed
};
Candidate DeployCandidate(const fs::path& train_dir, const RobotParams& robot,
                          const std::vector<Pose2>& goals, double analytic_steps) {
  const std::string model = SmoothestOfTheBest(train_dir).path;
  Policy policy = ParsePolicyFile(ReadFile(model), model);
  const TrainConfig trained = PolicyTrainConfig(policy, model);
  const auto test = [&](const TrainConfig& config) {
    PoseRegulationEnv env =
        MakeEnvironment(config, robot, SimKind::kKinematic, ConfigPolicy(config, policy.actor));
    return RunTestProtocol(env, goals, ControllerPolicy(), config.Classifier(), false);
  };
  TrainConfig deployed = trained;
  deployed.env.stop_checks_measurement = true;
  deployed.env.stop_tolerance_scale =
      std::max(trained.env.stop_tolerance_scale, kDeployStopToleranceScale);
  TestReport in_model = test(deployed);
  // Deploys `banded` if its success in the model is not below the deployed environment's.
  const auto deploy_if_as_successful = [&](const TrainConfig& banded) {
    TestReport report = test(banded);
    if (report.success_rate < in_model.success_rate) return false;
    deployed = banded;
    in_model = std::move(report);
    return true;
  };
  for (const double band : kDeployDeadbands_rad) {
    if (band <= trained.env.steer_deadband_rad) break;
    TrainConfig wider = deployed;
    wider.env.steer_deadband_rad = band;
    if (deploy_if_as_successful(wider)) break;
  }
  const auto time_ratio = [&](const TestReport& report) {
    return analytic_steps > 0.0 ? report.median_steps_success / analytic_steps : 0.0;
  };
  if (trained.env.steer_deadband_cross_speed < kDeployCrossSpeedBand &&
      in_model.steering_reversals_per_episode > kReversalsForCrossSpeedBand &&
      time_ratio(in_model) <= kModelTimeRatioTarget) {
    TrainConfig banded = deployed;
    banded.env.steer_deadband_cross_speed = kDeployCrossSpeedBand;
    deploy_if_as_successful(banded);
  }
  return {model,
          std::move(policy),
          trained,
          deployed,
          {in_model.success_rate, in_model.steering_reversals_per_episode, time_ratio(in_model)}};
}

std::string CandidateLine(const Candidate& c, const fs::path& dir) {
  char text[256];
  std::snprintf(text, sizeof text,
                "%s: %.1f%% in the model, %.1f steering reversals, %.3fx the analytic law's "
                "median time, deadband %.2f rad, cross-speed band %.2f, stop at %.1f of the "
                "tolerance",
                fs::relative(c.model, dir).string().c_str(), 100.0 * c.in_model.success_rate,
                c.in_model.reversals_per_episode, c.in_model.time_ratio,
                c.deployed.env.steer_deadband_rad, c.deployed.env.steer_deadband_cross_speed,
                c.deployed.env.stop_tolerance_scale);
  return text;
}

enum class RunOutcome { kFirstEpisodes, kExtended, kDidNotLearn };

// One run of stage 3 in `run_dir`, resumed where it stopped. If `may_give_up`, it pauses at half
// its episodes and stops there if its training episodes reached the goal less often than
// kLeastTrainingSuccessAtHalf. With `most_episodes` above its episodes it goes on, half its first
// episodes at a time, while no model reaches kModelSuccessTarget in the model.
RunOutcome TrainInModel(const std::string& run_dir, TrainConfig config, const RobotParams& robot,
                        int threads, int most_episodes, bool may_give_up) {
  const fs::path run(run_dir);
  bool started = fs::exists(run / "config.yaml");
  if (started) config = LoadRunConfig(run_dir);
  if (threads > 0) config.training.threads = threads;
  const int first = config.episodes, extra = std::max(1, config.episodes / 2);
  if (may_give_up) {
    const int half = std::max(1, first / 2);
    if (EpisodesLogged(run) < half) {
      TrainOptions pause{run_dir, started, "serl commission (stage 3)"};
      pause.pause_after_episodes = half;
      Train(config, robot, pause, std::cout);
      started = true;
    }
    const int successes = TrainingSuccesses(run, half);
    if (successes < kLeastTrainingSuccessAtHalf * half) {
      std::printf(
          "[commission 3/%d train] %d of its first %d training episodes reached the goal (fewer "
          "than %.1f%%): the run has not begun to learn and stops here\n",
          kStageCount, successes, half, 100 * kLeastTrainingSuccessAtHalf);
      std::fflush(stdout);
      return RunOutcome::kDidNotLearn;
    }
  }
  // A commission stopped inside an extension resumes that extension; a phase is done once its
  // models are tested (summary.json).
  const int logged = started ? EpisodesLogged(run) : 0;
  while (logged > config.episodes) config.episodes += extra;
  if (TestedEpisodes(run) != config.episodes)
    Train(config, robot, {run_dir, started, "serl commission (stage 3)"}, std::cout);
  while (SmoothestOfTheBest(run).success < kModelSuccessTarget &&
         config.episodes + extra <= most_episodes) {
    config.episodes += extra;
    std::printf("[commission 3/%d train] no model reached %.0f%% in the model: on to %d episodes\n",
                kStageCount, 100 * kModelSuccessTarget, config.episodes);
    std::fflush(stdout);
    Train(config, robot, {run_dir, true, "serl commission (stage 3)"}, std::cout);
  }
  return config.episodes != first ? RunOutcome::kExtended : RunOutcome::kFirstEpisodes;
}

// DIR/commission.yaml: what this commission was started with, so that --resume continues the
// same one.
std::string InputsText(const std::vector<std::string>& logs, const std::string& robot,
                       const std::string& preset, std::uint64_t seed, int episodes,
                       int most_episodes, const std::string& goals, const std::string& tune_goals,
                       const std::string& columns, double steer_deadband_rad) {
  std::string text = "# serl commission's inputs; --resume requires the same.\nlogs:\n";
  for (const std::string& log : logs) text += "  - " + fs::absolute(log).string() + "\n";
  text += "robot: " + fs::absolute(robot).string() + "\npreset: " + preset +
          "\nseed: " + std::to_string(seed) + "\nepisodes: " + std::to_string(episodes) +
          "\nmost_episodes: " + std::to_string(most_episodes) +
          "\ngoals: " + fs::absolute(goals).string() +
          "\ntune_goals: " + fs::absolute(tune_goals).string() + "\ncolumns: \"" + columns +
          "\"\nsteer_deadband_rad: " + std::to_string(steer_deadband_rad) + "\n";
  return text;
}

}  // namespace

int RunCommission(const CommandArgs& args) {
  return RunGuarded("commission", [&] {
    std::vector<std::string> log_paths;
    std::string robot_path, out, preset, goals_path, tune_goals_path, columns_text;
    std::uint64_t seed = 1;
    int episodes = 0;
    int most_episodes = 0;
    int threads = 0;
    double steer_deadband_rad = 0.0;
    bool resume = false;
    po::options_description options("options");
    options.add_options()("log", po::value(&log_paths)->required(),
                          "calibration log (CSV); repeat for several")(
        "robot", po::value(&robot_path)->required(), "start robot file")(
        "out", po::value(&out)->required(), "commission directory")(
        "resume", po::bool_switch(&resume), "continue a stopped commission in DIR")(
        "preset", po::value(&preset)->default_value("ours_deploy"), "training preset (stage 3)")(
        "seed", po::value(&seed)->default_value(1), "training seed")(
        "episodes", po::value(&episodes)->default_value(kDefaultEpisodes),
        "training episodes (0: the preset's)")(
        "most-episodes", po::value(&most_episodes)->default_value(kDefaultMostEpisodes),
        "while no model reaches 99% of the goals in the model, training goes on, half its "
        "episodes at a time, up to this many")(
        "goals", po::value(&goals_path)->default_value(DataPath("goals/test200.csv")),
        "goals of the comparison (stage 4)")(
        "tune-goals", po::value(&tune_goals_path)->default_value(DataPath("goals/tune20.csv")),
        "goals of the analytic controller's tuning (stage 2)")(
        "threads", po::value(&threads)->default_value(0),
        "threads of tuning, training and comparison (0: all cores)")(
        "steer-deadband", po::value(&steer_deadband_rad)->default_value(0.0),
        "a steering deadband (rad) to train with, the preset's if 0 (docs/commissioning.md: "
        "fewer steering reversals on the plant)")(
        "columns", po::value(&columns_text), "column map of the logs: serl=theirs[*factor],...");
    po::variables_map values;
    if (!ParseCommandLine(args, options, kUsage, &values)) return 0;
    RequireOptionInRange("episodes", episodes, 0, 1e8);
    RequireOptionInRange("most-episodes", most_episodes, 0, 1e8);
    RequireOptionInRange("threads", threads, 0, 1024);
    RequireOptionInRange("steer-deadband", steer_deadband_rad, 0.0, kMaxSteerDeadband_rad);

    // Every input is read and checked before DIR is touched.
    const RobotParams start = LoadRobotFile(robot_path);
    const LogColumnMap columns = ParseLogColumnMap(columns_text, "--columns");
    CalibrationStep calibration;
    calibration.start_path = robot_path;
    calibration.strict = true;
    std::vector<double> log_seconds;
    for (const std::string& path : log_paths) {
      calibration.logs.push_back(LoadMotionLog(path, columns));
      log_seconds.push_back(LogSeconds(calibration.logs.back()));
      if (log_seconds.back() < kShortestLogS) {
        char message[400];
        std::snprintf(message, sizeof message,
                      "%s: %.1f s of samples; commissioning needs at least %.0f s of excitation "
                      "per log (serl log --excitation trail --seconds 120, docs/commissioning.md)",
                      path.c_str(), log_seconds.back(), kShortestLogS);
        throw ConfigError(message);
      }
    }
    const std::vector<Pose2> tune_goals = LoadGoalFile(tune_goals_path);
    const std::vector<Pose2> goals = LoadGoalFile(goals_path);
    // A preset that does not exist is said now, not after calibration.
    const TrainConfig preset_config = LoadPreset(preset);
    const std::string inputs =
        InputsText(log_paths, robot_path, preset, seed, episodes, most_episodes, goals_path,
                   tune_goals_path, columns_text, steer_deadband_rad);

    fs::create_directories(out);
    const DirectoryLock lock(out);
    const fs::path dir = fs::absolute(out);
    const std::string inputs_path = (dir / "commission.yaml").string();
    if (fs::exists(inputs_path)) {
      if (!resume)
        throw ConfigError(out + " already holds a commission (" + inputs_path +
                          "); --resume continues it, or choose another --out");
      if (ReadFile(inputs_path) != inputs)
        throw ConfigError(
            "--resume: the logs, robot, preset, seed, episodes or goals differ "
            "from those " +
            out + " was started with (" + inputs_path + ")");
    } else {
      WriteFileAtomically(inputs_path, inputs);
    }

    const std::string robot_out = (dir / "robot.yaml").string();
    const std::string train_config = (dir / "train.yaml").string();
    const std::string gains_out = (dir / "analytic.yaml").string();
    const std::string policy_out = (dir / "controller.policy").string();
    const std::string train_dir = (dir / "train").string();
    const std::string second_train_dir = (dir / "train_2").string();
    // Which run's model controller.policy is, and how each run's did in the model.
    const std::string choice_out = (dir / "controller_choice.txt").string();
    const std::string compare_dir = (dir / "compare").string();
    const std::string report_out = (dir / "report.md").string();
    std::vector<double> seconds(kStageCount, 0.0);
    auto run_stage = [&](int k, bool done, const auto& body) {
      if (done) {
        std::printf("[commission %d/%d %s] done before, kept\n", k + 1, kStageCount,
                    kStages[k].name);
        return;
      }
      std::printf("[commission %d/%d %s] %s ...\n", k + 1, kStageCount, kStages[k].name,
                  kStages[k].summary);
      std::fflush(stdout);
      const auto t0 = std::chrono::steady_clock::now();
      body();
      seconds[k] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      std::printf("[commission %d/%d %s] done in %.1f s\n", k + 1, kStageCount, kStages[k].name,
                  seconds[k]);
      std::fflush(stdout);
    };

    // 1: the robot file and, from its σ and the logs' noise, the training config, which marks
    // the stage done (a commission stopped between the two calibrates again: it is
    // deterministic).
    run_stage(0, fs::exists(train_config), [&] {
      calibration.out = robot_out;
      const CalibrationReport report = RunCalibrationStep(start, calibration);
      WriteFileAtomically(train_config, TrainingConfigText(preset, preset_config, report, robot_out,
                                                           seed, episodes, steer_deadband_rad));
    });
    const RobotParams calibrated = LoadRobotFile(robot_out);
    run_stage(1, fs::exists(gains_out), [&] {
      RunTuningStep(calibrated, tune_goals,
                    {robot_out, tune_goals_path, "ode",
                     LoadGainsFile(DataPath("controllers/analytic.yaml")), 60, gains_out, threads});
    });
    run_stage(2, fs::exists(policy_out), [&] {
      const AnalyticGains tuned = LoadGainsFile(gains_out);
      TrainConfig first = LoadPresetWithConfig(preset, false, train_config);
      // A residual learns on the law tuned for this robot (stage 2), not on its preset's, and is
      // compared with that law; the run's config.yaml records the gains.
      if (first.residual.enabled) first.analytic = tuned;
      const RunOutcome outcome =
          TrainInModel(train_dir, first, calibrated, threads, most_episodes, true);
      // The tuned law's median time in the model, what the candidates' times are measured by.
      const TrainConfig law;  // serl compare's environment for a gains file
      ControlPolicy law_policy;
      law_policy.analytic = tuned;
      PoseRegulationEnv law_env =
          MakeEnvironment(law, calibrated, SimKind::kKinematic, std::move(law_policy));
      const double analytic_steps =
          RunTestProtocol(law_env, goals, ControllerPolicy(), law.Classifier(), false)
              .median_steps_success;
      char targets[384];
      std::snprintf(targets, sizeof targets,
                    "targets in the model: >= %.0f%% successes, <= %.0f steering reversals, <= "
                    "%.2fx the analytic law's median time; a second run after a first that "
                    "misses one, of <= %ld steps, that needed no more episodes, or after one "
                    "that reached the goal in fewer than %.1f%% of its first half's training "
                    "episodes\n",
                    100 * kModelSuccessTarget, kModelReversalTarget, kModelTimeRatioTarget,
                    kSecondRunStepBudget, 100 * kLeastTrainingSuccessAtHalf);
      std::string choice =
          std::string(targets) + "run 1 (seed " + std::to_string(first.seed) + "): ";
      // A run that did not learn has no tested model to ship.
      std::optional<Candidate> chosen;
      if (outcome == RunOutcome::kDidNotLearn) {
        choice += "stopped at half its episodes, not learning\n";
      } else {
        chosen = DeployCandidate(train_dir, calibrated, goals, analytic_steps);
        choice += CandidateLine(*chosen, dir) + "\n";
      }
      // A run that misses the targets in the model, which needed no more episodes than its first
      // and no more steps than kSecondRunStepBudget (so that a second fits in the commission's
      // time), is followed by one of the next seed; so is a run that did not learn, at any cost.
      const bool missed_and_short = outcome == RunOutcome::kFirstEpisodes &&
                                    MissesTargetsInModel(chosen->in_model) &&
                                    EnvStepsLogged(train_dir) <= kSecondRunStepBudget;
      if (missed_and_short || !chosen) {
        TrainConfig next = first;
        next.seed = first.seed + 1;
        const std::string why =
            chosen ? CandidateLine(*chosen, dir) + ": misses the targets in the model"
                   : "the run did not learn";
        std::printf("[commission 3/%d train] %s, a second run (seed %llu)\n", kStageCount,
                    why.c_str(), static_cast<unsigned long long>(next.seed));
        std::fflush(stdout);
        // After one that did not learn the second is the last chance, so it goes on while it
        // misses kModelSuccessTarget, as far as the first could have.
        TrainInModel(second_train_dir, next, calibrated, threads,
                     chosen ? next.episodes : most_episodes, false);
        Candidate other = DeployCandidate(second_train_dir, calibrated, goals, analytic_steps);
        choice +=
            "run 2 (seed " + std::to_string(next.seed) + "): " + CandidateLine(other, dir) + "\n";
        if (!chosen || BetterInModel(other.in_model, chosen->in_model)) chosen = std::move(other);
      }
      choice += "shipped: " + fs::relative(chosen->model, dir).string() + "\n";
      std::printf("[commission 3/%d train] ships %s\n", kStageCount,
                  CandidateLine(*chosen, dir).c_str());
      WriteFileAtomically(choice_out, choice);
      WriteFileAtomically(
          policy_out, PolicyFileBytes(chosen->policy.actor,
                                      ProvenanceAfterTraining(chosen->policy.provenance,
                                                              chosen->trained, chosen->deployed)));
    });
    run_stage(3, fs::exists(fs::path(compare_dir) / "table.csv"), [&] {
      CommandArgs compare = {"--controller", "analytic=" + gains_out, "--controller",
                             "learned=" + policy_out, "--robot", robot_out, "--goals", goals_path,
                             "--out", compare_dir, "--threads", std::to_string(threads),
                             // The report compares the two controllers; eq. K11 would cost
                             // most of the commission (about 1 s a goal).
                             "--no-minimum-time"};
      if (RunCompare(compare) != 0) throw ConfigError("stage 4 (compare) failed; see above");
    });
    run_stage(4, false, [&] {
      // Every run's learning curve, the shipped run's first: the figures' trajectories are its
      // best model's.
      std::vector<fs::path> runs = {train_dir};
      if (fs::exists(fs::path(second_train_dir) / "episodes.csv")) {
        const bool second_shipped =
            ReadFile(choice_out).find("shipped: train_2/") != std::string::npos;
        runs.insert(second_shipped ? runs.begin() : runs.end(), second_train_dir);
      }
      RenderRunFigures(runs, (dir / "figures").string(), 20);
      CommissionSummary summary;
      summary.robot_name = calibrated.name;
      summary.logs = log_paths;
      summary.log_seconds = log_seconds;
      summary.start_robot = robot_path;
      summary.calibration_report = ReadFile((dir / "robot.report.txt").string());
      summary.analytic_gains = ReadFile(gains_out);
      summary.training_config = ReadFile(train_config);
      summary.controller_choice = ReadFile(choice_out);
      summary.comparison_table = ReadFile((fs::path(compare_dir) / "table.txt").string());
      summary.comparison_csv = ReadFile((fs::path(compare_dir) / "table.csv").string());
      for (int k = 0; k + 1 < kStageCount; ++k) {  // the report's own time is not yet known
        summary.stage_names.push_back(kStages[k].name);
        summary.stage_seconds.push_back(seconds[k]);
      }
      WriteFileAtomically(report_out, CommissionReportMarkdown(summary));
    });
    std::printf("commissioned: %s (robot.yaml, analytic.yaml, controller.policy, compare/)\n",
                report_out.c_str());
    return 0;
  });
}

}  // namespace serl
