#include "serl/training/trainer.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <deque>
#include <filesystem>
#include <iomanip>
#include <ostream>
#include <sstream>
#include <stdexcept>

#include "serl/agents/checkpoint.h"
#include "serl/agents/float_environment.h"
#include "serl/agents/lane_pool.h"
#include "serl/evaluation/actor_policy.h"
#include "serl/evaluation/environment_factory.h"
#include "serl/evaluation/test_protocol.h"
#include "serl/io/atomic_file.h"
#include "serl/io/config_error.h"
#include "serl/io/data_paths.h"
#include "serl/io/directory_lock.h"
#include "serl/io/goal_file.h"
#include "serl/io/policy_provenance.h"
#include "serl/io/robot_file.h"
#include "serl/io/run_files.h"
#include "serl/training/episode_columns.h"
#include "serl/training/episodes_in_order.h"
#include "serl/training/learner.h"
#include "serl/training/model_tests.h"
#include "serl/training/run_streams.h"
#include "serl/training/time_split.h"

namespace serl {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

constexpr char kEvaluationsHeader[] = "episode,level,outcome,successes,goals_run,goals";
constexpr char kModelsHeader[] = "episode,level,reason,file";

class TrainingRun {
 public:
  TrainingRun(const TrainConfig& config, const RobotParams& robot, const TrainOptions& options,
              std::ostream& progress)
      : config_(config),
        robot_(robot),
        options_(options),
        progress_(progress),
        dir_(options.run_dir),
        sim_(ParseSimKind(config.sim)),
        env_(MakeEnvironment(config, robot, sim_)),
        learner_(MakeLearner(config, env_)),
        goal_rng_(StreamSeed(config.seed, kGoalStream)),
        eval_rng_(StreamSeed(config.seed, kEvalStream)),
        plant_rng_(StreamSeed(config.seed, kPlantStream)),
        generator_(config.goals),
        evaluator_(config.evaluator),
        classifier_(config.Classifier()),
        // Read now, before the run directory exists: a missing goal file found after training
        // would leave a directory that blocks the rerun.
        test_goals_(LoadGoalFile(ResolveDataPath(config.training.test_goals))) {
    // Evaluations use env_ and one more environment (the fixed plant) per further thread.
    for (int t = 1; t < ResolveThreads(config.training.threads); ++t)
      evaluation_envs_.push_back(MakeEnvironment(config, robot, sim_));
    // The agent to start from, also read before the run directory exists.
    if (!options.init_from.empty()) {
      if (options.resume && fs::exists(CheckpointPath()))
        throw ConfigError("--init-from: " + dir_.string() +
                          " resumes from its own checkpoint, which holds where it started from");
      StartFrom(options.init_from);
    }
  }

  double Run() {
    // One process per run directory, from its first byte (the inputs are checked by now).
    const DirectoryLock lock(dir_.string());
    const bool resumed = CheckRunDirectory();
    fs::create_directories(dir_ / "models");
    // A run killed while it wrote a file leaves that file's temporary (the file itself is the
    // old or the new one, whole), even one killed inside its first checkpoint.
    for (const fs::path& where : {dir_, dir_ / "models", dir_ / "test"})
      RemoveStaleTemporaries(where.string());
    std::uint64_t sizes[3] = {0, 0, 0};
    if (resumed) {
      LoadCheckpoint(sizes);
      CheckLogsHold(sizes);
    } else {
      // The first checkpoint and the run's files before any log: a directory with a log always
      // has them, and one with config.yaml a checkpoint to resume from.
      SaveCheckpoint();
      WriteRunFiles();
    }
    episodes_log_.emplace((dir_ / "episodes.csv").string(), EpisodesCsvHeader(Randomized()),
                          resumed, sizes[0]);
    evaluations_log_.emplace((dir_ / "evaluations.csv").string(), kEvaluationsHeader, resumed,
                             sizes[1]);
    models_log_.emplace((dir_ / "models.csv").string(), kModelsHeader, resumed, sizes[2]);
    if (resumed) {
      progress_ << "resuming " << dir_.string() << " after episode " << episode_ << " ("
                << env_steps_ << " steps)\n";
    } else {
      progress_ << "[" << config_.preset << "] training " << dir_.string() << ": "
                << config_.episodes << " episodes on the " << config_.sim << " simulator, seed "
                << config_.seed << "\n";
    }
    progress_ << std::flush;
    if (options_.time_split) {
      learner_->SetTimeSplit(options_.time_split);
      options_.time_split->Start();
    }
    TrainEpisodes();
    if (!options_.test_models || episode_ < config_.episodes) return 0.0;
    const double best = TestModels();
    Lap(TimeSplit::kTestProtocol);
    return best;
  }

 private:
  fs::path CheckpointPath() const { return dir_ / "checkpoint.ckpt"; }

  // The learner from `source`: a run directory's checkpoint (its agent, critics and optimizer
  // state), or a policy file's actor.
  void StartFrom(const std::string& source) {
    if (fs::is_directory(source)) {
      const std::string name = (fs::path(source) / "checkpoint.ckpt").string();
      const Sections sections = UnpackSections(ReadFile(name), "CKPT", name);
      learner_->StartFrom({name, &sections, nullptr});
    } else {
      const Policy policy = ParsePolicyFile(ReadFile(source), source);
      learner_->StartFrom({source, nullptr, &policy.actor});
    }
    progress_ << "starting from " << source << "\n";
  }

  // Whether the run resumes; refuses, before anything is written, a directory that holds a run
  // without --resume, or one that cannot be resumed exactly (its config or checkpoint lost).
  bool CheckRunDirectory() const {
    const bool has_config = fs::exists(dir_ / "config.yaml");
    const bool has_checkpoint = fs::exists(CheckpointPath());
    const std::string dir = dir_.string();
    if (!options_.resume && (has_config || has_checkpoint))
      throw ConfigError(dir +
                        ": already holds a run; continue it with --resume or choose "
                        "another --out");
    if (options_.resume && has_config && !has_checkpoint)
      throw ConfigError(dir +
                        ": holds a run (config.yaml) but no checkpoint.ckpt to resume "
                        "from; move the directory away to start the run again");
    if (options_.resume && has_checkpoint && !has_config)
      throw ConfigError(dir +
                        ": holds checkpoint.ckpt but no config.yaml, the run's own "
                        "config; move the directory away to start the run again");
    if (options_.resume && !has_checkpoint && !has_config)
      for (const char* log : {"episodes.csv", "evaluations.csv", "models.csv"})
        if (fs::exists(dir_ / log))
          throw ConfigError(dir + ": holds " + log +
                            " but neither checkpoint.ckpt nor config.yaml (the run stopped "
                            "before its first checkpoint): nothing to resume; move the "
                            "directory away to start the run again");
    return has_checkpoint;
  }

  void Lap(TimeSplit::Part part) {
    if (options_.time_split) options_.time_split->Lap(part);
  }

  void WriteRunFiles() {
    WriteFileAtomically((dir_ / "config.yaml").string(), TrainConfigText(config_));
    WriteFileAtomically((dir_ / "robot.yaml").string(), RobotFileText(robot_));
    if (!config_.plant.robot.empty()) {  // the simulated robot's own file, for the record
      WriteFileAtomically((dir_ / "plant_robot.yaml").string(),
                          RobotFileText(LoadRobotFile(ResolveDataPath(config_.plant.robot))));
    }
    std::ostringstream run;
    run << "seed: " << config_.seed << "\n"
        << "git_revision: " << SourceRevision() << "\n"
        << "preset: " << config_.preset << "\n"
        << "command: \"" << options_.command_line << "\"\n";
    WriteFileAtomically((dir_ / "run.yaml").string(), run.str());
  }

  // ---- the training loop ----

  void TrainEpisodes() {
    const auto start = Clock::now();
    const std::int64_t steps_at_start = env_steps_;
    const int episodes_at_start = episode_;
    const int last = options_.pause_after_episodes > 0
                         ? std::min(options_.pause_after_episodes, config_.episodes)
                         : config_.episodes;
    while (episode_ < last) {
      const EpisodeResult result = TrainingEpisode();
      ++episode_;
      LogEpisode(result);
      evaluator_.RecordTraining(result.label);
      recent_.push_back(result.label == EpisodeLabel::kSuccess);
      if (recent_.size() > 50) recent_.pop_front();
      Lap(TimeSplit::kLogging);
      if (evaluator_.CriteriaMet()) {
        Evaluate();
        Lap(TimeSplit::kEvaluations);
      }
      if (episode_ % config_.training.save_every_episodes == 0)
        SaveModel("every" + std::to_string(config_.training.save_every_episodes));
      if (episode_ % config_.training.checkpoint_every_episodes == 0 || episode_ == last)
        SaveCheckpoint();
      const double elapsed = std::chrono::duration<double>(Clock::now() - start).count();
      ShowProgress(elapsed, env_steps_ - steps_at_start, episode_ - episodes_at_start);
      Lap(TimeSplit::kLogging);
    }
    if (interactive_) progress_ << "\n";
  }

  bool Randomized() const { return config_.plant.randomize.Enabled(); }

  EpisodeResult TrainingEpisode() {
    const int level = evaluator_.level();
    if (Randomized()) {
      episode_plant_ =
          DrawPlant(config_.plant.options, config_.plant.randomize, plant_rng_, &dead_wheel_);
      env_.SetPlant(episode_plant_);
    }
    const Pose2 goal = generator_.TrainingGoal(level, goal_rng_);
    env_.Reset(goal, goal_rng_());
    learner_->StartEpisode();
    Lap(TimeSplit::kEnvironment);
    double episode_return = 0.0;
    Action action;
    for (;;) {
      const Eigen::VectorXd& obs = env_.Observation();
      learner_->Explore(obs, env_steps_, &action);
      observation_ = obs;  // the step overwrites the environment's observation
      Lap(TimeSplit::kActing);
      const StepResult& step = env_.Step(action);
      episode_return += step.reward;
      ++env_steps_;
      Lap(TimeSplit::kEnvironment);
      learner_->Learn(observation_, action, step, env_.Observation(), env_steps_);
      Lap(TimeSplit::kReplay);
      if (step.terminated || step.truncated) {
        learner_->EndEpisode(episode_return);
        return EndOfEpisode(env_, episode_return, step.truncation, classifier_);
      }
    }
  }

  // The evaluation phase of §III-A: N goals over the range reached so far, the actor without
  // noise, aborted by the first SF.
  void Evaluate() {
    const int level = evaluator_.level();
    if (Randomized()) env_.SetPlant(config_.plant.options);  // evaluations: the fixed plant
    // The goals run one per thread at a time, in order (episodes_in_order.h): the same bits on
    // any number of threads.
    std::vector<ActorPolicy> policies(evaluation_envs_.size() + 1, ActorPolicy(learner_->Actor()));
    std::vector<EpisodeLane> lanes{{&env_, policies[0].AsFunction()}};
    for (std::size_t k = 0; k < evaluation_envs_.size(); ++k)
      lanes.push_back({&evaluation_envs_[k], policies[k + 1].AsFunction()});
    evaluator_.BeginEvaluation();
    RunEpisodesInOrder(
        lanes, eval_rng_, [&](Rng& rng) { return generator_.EvaluationGoal(level, rng); },
        classifier_, [&](const EpisodeResult& r) { return evaluator_.RecordEvaluation(r.label); });
    const int successes = evaluator_.evaluation_successes();
    const int run = evaluator_.evaluation_episodes();
    const EvaluationOutcome outcome = evaluator_.FinishEvaluation();
    std::ostringstream row;
    row << episode_ << "," << level << "," << ToString(outcome) << "," << successes << "," << run
        << "," << config_.evaluator.evaluation_goals;
    evaluations_log_->Append(row.str());
    if (outcome == EvaluationOutcome::kPassed)
      SaveModel(config_.goals.difficulty_manager ? "level" + std::to_string(level) : "pass");
  }

  void SaveModel(const std::string& reason) {
    CheckActorFinite();
    std::ostringstream name;
    name << "ep" << std::setw(6) << std::setfill('0') << episode_ << "_" << reason << ".policy";
    const ProvenanceFacts facts = {{"preset", "\"" + config_.preset + "\""},
                                   {"algorithm", std::string(ToString(config_.algorithm))},
                                   {"episode", std::to_string(episode_)},
                                   {"env_steps", std::to_string(env_steps_)},
                                   {"level", std::to_string(evaluator_.level())},
                                   {"reason", reason},
                                   {"seed", std::to_string(config_.seed)},
                                   {"git_revision", SourceRevision()}};
    WriteFileAtomically((dir_ / "models" / name.str()).string(),
                        PolicyFileBytes(learner_->Actor(), PolicyProvenanceText(facts, config_)));
    models_log_->Append(std::to_string(episode_) + "," + std::to_string(evaluator_.level()) + "," +
                        reason + ",models/" + name.str());
  }

  void LogEpisode(const EpisodeResult& r) {
    const LearnerDiagnostics learned = learner_->TakeDiagnostics();
    // A diverged learner stops the run here, before a NaN reaches episodes.csv, a model or
    // the checkpoint; checkpoint.ckpt keeps the last good state.
    const std::pair<const char*, double> values[] = {
        {"return", r.episode_return},
        {"final distance", r.distances.final_linear_m + r.distances.final_angular_rad},
        {"learner loss", learned.loss},
        {"learner statistic", learned.statistic}};
    for (const auto& [what, value] : values)
      if (!std::isfinite(value)) Diverged(std::string("a non-finite ") + what);
    episodes_log_->Append(EpisodesCsvRow({.episode = episode_,
                                          .env_steps = env_steps_,
                                          .level = evaluator_.level(),
                                          .result = r,
                                          .noise_scale = learner_->noise_scale(),
                                          .learned = learned,
                                          .plant = Randomized() ? &episode_plant_ : nullptr,
                                          .dead_wheel = dead_wheel_}));
  }

  void ShowProgress(double elapsed, std::int64_t steps, int episodes) {
    // The first episode of this process too: long work shows its pace at once.
    const bool line_due = episodes == 1 ||
                          episode_ % config_.training.progress_every_episodes == 0 ||
                          episode_ == config_.episodes;
    if (!interactive_ && !line_due) return;
    const double rate = elapsed > 0 ? steps / elapsed : 0.0;
    const double eta = episodes > 0 ? elapsed / episodes * (config_.episodes - episode_) : 0.0;
    const double success =
        recent_.empty() ? 0.0
                        : 100.0 * std::count(recent_.begin(), recent_.end(), true) / recent_.size();
    char line[256];
    std::snprintf(line, sizeof line,
                  "[%s] episode %d/%d  steps %lld  level %d  window %-*s  success(last %zu) %3.0f%%"
                  "  %5.0f steps/s  ETA %s",
                  config_.preset.c_str(), episode_, config_.episodes,
                  static_cast<long long>(env_steps_), evaluator_.level(), config_.evaluator.window,
                  evaluator_.WindowText().c_str(), recent_.size(), success, rate,
                  FormatDuration(eta).c_str());
    progress_ << (interactive_ ? "\r" : "") << line << (interactive_ ? "" : "\n") << std::flush;
  }

  // ---- checkpoints ----

  [[noreturn]] void Diverged(const std::string& what) const {
    throw std::runtime_error(
        dir_.string() + ": training diverged in episode " + std::to_string(episode_) + " (" + what +
        "); nothing of it was written, and checkpoint.ckpt still holds "
        "episode " +
        std::to_string(checkpoint_episode_) + " (lower the learning rates or reward weights)");
  }

  void CheckActorFinite() const {
    if (!learner_->Actor().parameters().allFinite()) Diverged("non-finite actor parameters");
  }

  void SaveCheckpoint() {
    CheckActorFinite();
    checkpoint_episode_ = episode_;
    Sections sections;
    learner_->Save(&sections);
    SaveRng("goals", goal_rng_, &sections);
    SaveRng("evaluation", eval_rng_, &sections);
    if (Randomized()) SaveRng("plant", plant_rng_, &sections);
    ByteWriter w;
    w.Put<std::int32_t>(episode_);
    w.Put<std::int64_t>(env_steps_);
    w.Put<std::int32_t>(evaluator_.level());
    w.Put<std::uint32_t>(static_cast<std::uint32_t>(evaluator_.window().size()));
    for (EpisodeLabel l : evaluator_.window()) w.Put<std::uint8_t>(static_cast<std::uint8_t>(l));
    // Before the logs exist (the first checkpoint), each is recorded as its header alone.
    const auto size = [](const std::optional<CsvLog>& log, const std::string& header) {
      return log ? log->size() : static_cast<std::uint64_t>(header.size() + 1);
    };
    w.Put<std::uint64_t>(size(episodes_log_, EpisodesCsvHeader(Randomized())));
    w.Put<std::uint64_t>(size(evaluations_log_, kEvaluationsHeader));
    w.Put<std::uint64_t>(size(models_log_, kModelsHeader));
    sections["trainer"] = w.bytes();
    WriteFileAtomically(CheckpointPath().string(), PackSections("CKPT", sections));
  }

  void LoadCheckpoint(std::uint64_t sizes[3]) {
    const std::string name = CheckpointPath().string();
    const Sections sections = UnpackSections(ReadFile(name), "CKPT", name);
    ByteReader r(SectionOf(sections, name, "trainer"), name + ": section 'trainer'");
    const int episode = r.Get<std::int32_t>("episode");
    const std::int64_t env_steps = r.Get<std::int64_t>("env steps");
    const int level = r.Get<std::int32_t>("level");
    const auto window_size = r.Get<std::uint32_t>("window size");
    if (window_size > static_cast<std::uint32_t>(config_.evaluator.window))
      r.Fail("window of " + std::to_string(window_size) +
             " labels, the config has W = " + std::to_string(config_.evaluator.window));
    std::vector<EpisodeLabel> window;
    for (std::uint32_t k = 0; k < window_size; ++k) {
      const auto label = r.Get<std::uint8_t>("window label");
      if (label > 2) r.Fail("unknown episode label " + std::to_string(label));
      window.push_back(static_cast<EpisodeLabel>(label));
    }
    for (int k = 0; k < 3; ++k) sizes[k] = r.Get<std::uint64_t>("log size");
    if (!r.AtEnd()) r.Fail("trailing bytes");
    if (episode < 0 || env_steps < 0 || level < 0) r.Fail("negative counters");
    // A valid CRC does not make the counters plausible: a run takes at most max_steps steps
    // an episode and passes at most one level an episode.
    if (episode > 100'000'000) r.Fail("episode " + std::to_string(episode) + " beyond 1e8");
    if (env_steps > static_cast<std::int64_t>(episode) * config_.env.max_steps)
      r.Fail(std::to_string(env_steps) + " environment steps in " + std::to_string(episode) +
             " episodes of at most " + std::to_string(config_.env.max_steps));
    if (level > episode)
      r.Fail("level " + std::to_string(level) + " after " + std::to_string(episode) + " episodes");
    learner_->Restore(sections, name);
    RestoreRng(sections, name, "goals", &goal_rng_);
    RestoreRng(sections, name, "evaluation", &eval_rng_);
    if (Randomized()) RestoreRng(sections, name, "plant", &plant_rng_);
    episode_ = episode;
    checkpoint_episode_ = episode;
    env_steps_ = env_steps;
    evaluator_.Restore(level, window);
  }

  // Every log must still hold what the checkpoint counted, checked for all three before any
  // is cut back to its checkpointed size.
  void CheckLogsHold(const std::uint64_t sizes[3]) const {
    const char* names[3] = {"episodes.csv", "evaluations.csv", "models.csv"};
    const std::string headers[3] = {EpisodesCsvHeader(Randomized()), kEvaluationsHeader,
                                    kModelsHeader};
    for (int k = 0; k < 3; ++k)
      CsvLog::CheckResumable((dir_ / names[k]).string(), headers[k], sizes[k], episode_ == 0);
  }

  // ---- the test protocol on every saved model ----

  // The test protocol on every saved model (docs/commands.md "Training runs": tests.csv, test/, and
  // the best as best.model with its trajectories, CCDF and summary.json).
  double TestModels() {
    std::vector<SavedModel> models = ReadSavedModels(dir_);
    // A run that never saved a model (no passed evaluation) is still tested: its final actor.
    if (models.empty()) {
      SaveModel("final");
      models = ReadSavedModels(dir_);
    }
    const std::vector<Pose2>& goals = test_goals_;
    fs::create_directories(dir_ / "test");
    progress_ << "test protocol: " << models.size() << " model(s) x " << goals.size()
              << " goals on the " << config_.sim << " simulator\n";
    const int threads = config_.training.threads > 0 ? config_.training.threads : HardwareThreads();
    const std::vector<TestReport> reports =
        TestSavedModels(models, dir_, config_, robot_, sim_, goals, threads);
    for (std::size_t m = 0; m < models.size(); ++m) {
      const std::string stem = fs::path(models[m].file).stem().string();
      WriteFileAtomically((dir_ / "test" / (stem + ".csv")).string(),
                          TestEpisodesCsv(reports[m], classifier_));
    }
    WriteFileAtomically((dir_ / "tests.csv").string(), TestsTableCsv(models, reports));
    // The best model: its file, and its test again with trajectories for the figures.
    const std::size_t best = BestReport(reports, config_.training.best_model);
    const std::string best_path = (dir_ / models[best].file).string();
    WriteFileAtomically((dir_ / "best.model").string(), ReadFile(best_path));
    PoseRegulationEnv env = MakeEnvironment(config_, robot_, sim_);
    ActorPolicy policy(ParsePolicyFile(ReadFile(best_path), best_path).actor);
    const TestReport best_report =
        RunTestProtocol(env, goals, policy.AsFunction(), classifier_, true);
    WriteFileAtomically((dir_ / "test" / "best.csv").string(),
                        TestEpisodesCsv(best_report, classifier_));
    WriteFileAtomically((dir_ / "test" / "best_trajectories.csv").string(),
                        TrajectoriesCsv(best_report));
    WriteFileAtomically((dir_ / "test" / "best_ccdf.csv").string(),
                        CcdfCsv(best_report, classifier_));
    WriteFileAtomically(
        (dir_ / "summary.json").string(),
        SummaryJson(best_report, "  \"best_model\": \"" + models[best].file +
                                     "\",\n  \"episodes\": " + std::to_string(episode_) +
                                     ",\n  \"env_steps\": " + std::to_string(env_steps_)));
    progress_ << TestsTableText(models, reports, best, config_.env.control_dt_s);
    return reports[best].success_rate;
  }

  TrainConfig config_;
  RobotParams robot_;
  TrainOptions options_;
  std::ostream& progress_;
  fs::path dir_;
  SimKind sim_;
  PoseRegulationEnv env_;
  std::vector<PoseRegulationEnv> evaluation_envs_;
  std::unique_ptr<Learner> learner_;
  Rng goal_rng_, eval_rng_;
  Rng plant_rng_;               // plant.randomize's draws
  PlantOptions episode_plant_;  // what the current training episode drew ...
  int dead_wheel_{-1};          // ... and which motor died, if any
  GoalGenerator generator_;
  DifficultyEvaluator evaluator_;
  ClassifierConfig classifier_;
  std::vector<Pose2> test_goals_;
  std::optional<CsvLog> episodes_log_, evaluations_log_, models_log_;
  Eigen::VectorXd observation_;
  int episode_{0};
  int checkpoint_episode_{0};  // of the last checkpoint written or restored
  std::int64_t env_steps_{0};
  std::deque<bool> recent_;
  bool interactive_{isatty(STDOUT_FILENO) != 0};
};

}  // namespace

double Train(const TrainConfig& config, const RobotParams& robot, const TrainOptions& options,
             std::ostream& progress) {
  const ScopedSubnormalFlush flush;  // the same run from serl, a test or another program
  std::string error;
  if (!config.Validate(&error)) throw ConfigError("config: " + error);
  TrainingRun run(config, robot, options, progress);
  return run.Run();
}

}  // namespace serl
