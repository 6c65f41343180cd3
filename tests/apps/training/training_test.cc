// End-to-end: a short training writes every file of a run; a run killed mid-way and resumed
// writes exactly what an uninterrupted run does; serl eval and serl plot work on the result.
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <set>
#include <sstream>
#include <thread>
#include <vector>

#include "serl/agents/checkpoint.h"
#include "serl/cli/command.h"
#include "serl/io/atomic_file.h"
#include "serl/io/csv_table.h"
#include "serl/io/data_paths.h"
#include "serl/io/robot_file.h"
#include "serl/io/train_config.h"
#include "serl/training/time_split.h"
#include "serl/training/trainer.h"
#include "support/temp_paths.h"

namespace serl {
namespace {

namespace fs = std::filesystem;

fs::path Scratch(const std::string& name) { return testing::FreshTempDir(name); }

// A small, quick run on the kinematic simulator; the paper's network sizes keep episodes slow
// enough that a kill lands mid-run. `extra` adds keys.
fs::path SmallConfig(const fs::path& dir, const std::string& sim = "kinematic", int episodes = 12,
                     const std::string& extra = "") {
  WriteFileAtomically((dir / "goals.csv").string(),
                      "x,y,theta\n0.5,0.2,0.3\n-0.4,0.6,-1.0\n1,1,2\n");
  const std::string config = "sim: " + sim + "\n" +
                             "seed: 7\n"
                             "episodes: " +
                             std::to_string(episodes) +
                             "\n"
                             "env:\n  max_steps: 150\n"
                             "curriculum:\n  evaluation_goals: 4\n  window: 2\n  eta: 0.6\n"
                             "training:\n  learning_starts: 100\n  checkpoint_every_episodes: 3\n"
                             "  test_goals: " +
                             (dir / "goals.csv").string() +
                             "\n"
                             "  save_every_episodes: 5\n" +
                             extra;
  WriteFileAtomically((dir / "small.yaml").string(), config);
  return dir / "small.yaml";
}

int Run(const std::vector<std::string>& args) {
  if (args[0] == "train") return RunTrain({args.begin() + 1, args.end()});
  if (args[0] == "eval") return RunEval({args.begin() + 1, args.end()});
  return RunPlot({args.begin() + 1, args.end()});
}

TEST_CASE("A short training writes every file of its run directory", "[apps][training]") {
  const fs::path dir = Scratch("train");
  const fs::path config = SmallConfig(dir);
  const fs::path run = dir / "run";
  REQUIRE(Run({"train", "--preset", "bl", "--config", config.string(), "--out", run.string()}) ==
          0);
  for (const char* file :
       {"config.yaml", "robot.yaml", "run.yaml", "episodes.csv", "evaluations.csv", "models.csv",
        "checkpoint.ckpt", "tests.csv", "best.model", "summary.json", "test/best.csv",
        "test/best_trajectories.csv", "test/best_ccdf.csv"}) {
    INFO(file);
    CHECK(fs::exists(run / file));
  }
  const CsvTable episodes = CsvTable::Read((run / "episodes.csv").string());
  CHECK(episodes.rows() == 12);
  CHECK(episodes.Text(11, "episode") == "12");
  for (const char* column : {"goal_x", "initial_lin", "label", "return", "final_lin", "steps",
                             "level", "noise_scale", "learner_loss", "learner_statistic"})
    CHECK(episodes.HasColumn(column));
  // bl saves a model every save_every_episodes (5): after episodes 5 and 10.
  const CsvTable models = CsvTable::Read((run / "models.csv").string());
  REQUIRE(models.rows() >= 2);
  CHECK(models.Text(0, "reason") == "every5");
  CHECK(fs::exists(run / models.Text(0, "file")));
  const CsvTable tests = CsvTable::Read((run / "tests.csv").string());
  REQUIRE(tests.rows() == models.rows());
  for (std::size_t m = 0; m < tests.rows(); ++m) {
    // The median time to goal of the successes: none (0) exactly when nothing succeeded.
    CHECK(tests.Number(m, "median_steps_to_goal") >= 0.0);
    CHECK((tests.Number(m, "median_steps_to_goal") > 0.0) == (tests.Number(m, "success_rate") > 0));
    CHECK(tests.HasColumn("steering_reversals"));
  }
  const std::string run_yaml = ReadFile((run / "run.yaml").string());
  CHECK_THAT(run_yaml, Catch::Contains("seed: 7") && Catch::Contains("git_revision: "));
  CHECK_THAT(ReadFile((run / "config.yaml").string()), Catch::Contains("preset: \"bl\""));

  SECTION("serl eval runs a policy file and writes its summary") {
    const fs::path out = dir / "eval";
    REQUIRE(Run({"eval", "--policy", (run / "best.model").string(), "--goals",
                 (dir / "goals.csv").string(), "--out", out.string()}) == 0);
    const std::string summary = ReadFile((out / "summary.json").string());
    for (const char* key : {"\"success_rate\"", "\"goals\": 3", "\"median_final_lin\"",
                            "\"median_final_ang\"", "\"p95_final_lin\"", "\"p95_final_ang\""})
      CHECK_THAT(summary, Catch::Contains(key));
    CHECK(CsvTable::Read((out / "goals.csv").string()).rows() == 3);
    CHECK(Run({"eval", "--policy", (run / "episodes.csv").string()}) == 1);  // not a policy
  }
  SECTION("serl plot renders every figure") {
    const fs::path figures = dir / "figures";
    REQUIRE(Run({"plot", run.string(), run.string(), "--out", figures.string()}) == 0);
    for (const char* png : {"learning_curve.png", "fig4a_evaluations.png", "fig4b_test_success.png",
                            "fig5_ccdf.png", "trajectories.png"}) {
      INFO(png);
      REQUIRE(fs::exists(figures / png));
      CHECK(fs::file_size(figures / png) > 1000);
    }
  }
}

// Starts `serl train ARGS...` as a child process, its output (stdout and stderr) to `log`, with
// SIGXFSZ ignored so that a lowered file-size limit makes writes fail instead of killing it;
// `environment` ("NAME=VALUE") is added to the child's.
pid_t StartTraining(const std::vector<std::string>& args, const fs::path& log,
                    rlim_t file_size_limit = RLIM_INFINITY,
                    const std::vector<std::string>& environment = {}) {
  std::vector<std::string> argv{SERL_BINARY, "train"};
  argv.insert(argv.end(), args.begin(), args.end());
  std::vector<char*> pointers;
  for (std::string& a : argv) pointers.push_back(a.data());
  pointers.push_back(nullptr);
  std::fflush(stdout);  // the child must not inherit (and print again) buffered output
  const pid_t child = fork();
  REQUIRE(child >= 0);
  if (child == 0) {
    std::freopen(log.c_str(), "w", stdout);
    std::freopen(log.c_str(), "a", stderr);
    signal(SIGXFSZ, SIG_IGN);
    const rlimit fsize{file_size_limit, file_size_limit};  // as a disk that fills up
    setrlimit(RLIMIT_FSIZE, &fsize);
    for (const std::string& entry : environment) putenv(const_cast<char*>(entry.c_str()));
    execv(SERL_BINARY, pointers.data());
    _exit(127);
  }
  return child;
}

// Resumes the killed run with the command that started it, --resume added, on one thread (the
// thread count changes nothing): it must write the same files as the uninterrupted run `whole`.
void CheckResumesLikeWhole(const fs::path& config, const fs::path& killed, const fs::path& whole) {
  REQUIRE(Run({"train", "--config", config.string(), "--out", killed.string(), "--resume",
               "--threads", "1"}) == 0);
  for (const char* file : {"episodes.csv", "evaluations.csv", "models.csv", "tests.csv",
                           "summary.json", "best.model", "checkpoint.ckpt"}) {
    INFO(file);
    CHECK(ReadFile((killed / file).string()) == ReadFile((whole / file).string()));
  }
  // A temporary file the kill left half-written is gone.
  for (const auto& entry : fs::recursive_directory_iterator(killed))
    CHECK(entry.path().filename().string().find(".tmp.") == std::string::npos);
}

// Runs `config` whole into DIR/whole, and again as a process on two threads killed with SIGKILL
// once past its first checkpoint, then resumed, into DIR/killed: both must write the same files.
void CheckKilledRunResumesIdentically(const fs::path& dir, const fs::path& config) {
  const fs::path whole = dir / "whole", killed = dir / "killed";
  REQUIRE(Run({"train", "--config", config.string(), "--out", whole.string()}) == 0);

  const pid_t child = StartTraining(
      {"--config", config.string(), "--out", killed.string(), "--threads", "2"}, dir / "child.log");
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  bool past_checkpoint = false;
  while (!past_checkpoint && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    if (fs::exists(killed / "checkpoint.ckpt") && fs::exists(killed / "episodes.csv")) {
      try {
        past_checkpoint = CsvTable::Read((killed / "episodes.csv").string()).rows() >= 5;
      } catch (const std::exception&) {
        // A row being written right now: look again.
      }
    }
  }
  kill(child, SIGKILL);
  int status = 0;
  waitpid(child, &status, 0);
  REQUIRE(past_checkpoint);
  REQUIRE(WIFSIGNALED(status));  // killed, not finished
  REQUIRE_FALSE(fs::exists(killed / "tests.csv"));
  CheckResumesLikeWhole(config, killed, whole);
}

// A moment to kill a run at: the `nth` write(2) to a file whose path contains `file`, cut
// after `fraction` of its bytes (support/kill_on_write.cc).
struct KillMoment {
  const char* what;
  const char* file;
  int nth;
  double fraction;
};

// Runs `config` as a process killed at `moment`, then resumed into DIR/<moment>: it must
// write what DIR/whole (already run) holds.
void CheckKilledAtResumesIdentically(const fs::path& dir, const fs::path& config,
                                     const KillMoment& moment, int run_index) {
  const fs::path killed = dir / ("killed" + std::to_string(run_index));
  const pid_t child =
      StartTraining({"--config", config.string(), "--out", killed.string()},
                    dir / ("child" + std::to_string(run_index) + ".log"), RLIM_INFINITY,
                    {std::string("LD_PRELOAD=") + SERL_KILL_ON_WRITE_LIBRARY,
                     "SERL_KILL_ON_WRITE=" + std::string(moment.file) + ":" +
                         std::to_string(moment.nth) + ":" + std::to_string(moment.fraction)});
  int status = 0;
  waitpid(child, &status, 0);
  REQUIRE(WIFSIGNALED(status));  // killed there, not finished
  REQUIRE(WTERMSIG(status) == SIGKILL);
  CheckResumesLikeWhole(config, killed, dir / "whole");
}

// Fault injection: a disk that fills up while a checkpoint is written. Once the run is past
// its first checkpoint (episode 0), its file-size limit is lowered (prlimit; SIGXFSZ ignored, so
// writes fail with EFBIG) to admit that checkpoint but not the next, larger one (episode 3, with
// a fuller replay buffer): the run must stop with an error naming the file, the last good
// checkpoint must survive byte for byte, and a resume with room again must write what an
// uninterrupted run writes.
TEST_CASE("A disk that fails mid-checkpoint loses nothing: the previous checkpoint survives",
          "[apps][training][slow]") {
  const fs::path dir = Scratch("disk_full");
  const fs::path config = SmallConfig(dir, "kinematic", 9);
  const fs::path whole = dir / "whole", run = dir / "run";
  REQUIRE(Run({"train", "--config", config.string(), "--out", whole.string()}) == 0);

  const pid_t child =
      StartTraining({"--config", config.string(), "--out", run.string()}, dir / "child.log");
  std::string good;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (good.empty() && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    if (!fs::exists(run / "config.yaml")) continue;  // written after the first checkpoint
    const std::string checkpoint = ReadFile((run / "checkpoint.ckpt").string());
    const rlim_t limit = checkpoint.size() + 32 * 1024;
    const rlimit fsize{limit, limit};
    REQUIRE(prlimit(child, RLIMIT_FSIZE, &fsize, nullptr) == 0);
    good = checkpoint;
  }
  int status = 0;
  waitpid(child, &status, 0);
  const std::string log = ReadFile((dir / "child.log").string());
  INFO(log);
  REQUIRE_FALSE(good.empty());
  REQUIRE(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 1);  // an error, not a crash
  CHECK_THAT(log, Catch::Contains("checkpoint.ckpt"));
  CHECK(ReadFile((run / "checkpoint.ckpt").string()) == good);
  for (const auto& entry : fs::directory_iterator(run))  // no temporary file left behind
    CHECK(entry.path().string().find(".tmp") == std::string::npos);
  // Room again: the run finishes with the bits of the uninterrupted one.
  REQUIRE(Run({"train", "--out", run.string(), "--resume"}) == 0);
  for (const char* file : {"episodes.csv", "evaluations.csv", "checkpoint.ckpt", "tests.csv"}) {
    INFO(file);
    CHECK(ReadFile((run / file).string()) == ReadFile((whole / file).string()));
  }
}

// A disk too full for the first checkpoint: the run stops with an error naming it and leaves
// nothing a later command would take for a run (no logs without a checkpoint and config).
TEST_CASE("A run whose first checkpoint cannot be written leaves no run behind",
          "[apps][training]") {
  const fs::path dir = Scratch("disk_full_at_start");
  const fs::path config = SmallConfig(dir, "kinematic", 2);
  const fs::path run = dir / "run";
  const pid_t child = StartTraining({"--config", config.string(), "--out", run.string()},
                                    dir / "child.log", 16 * 1024);
  int status = 0;
  waitpid(child, &status, 0);
  const std::string log = ReadFile((dir / "child.log").string());
  INFO(log);
  REQUIRE(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 1);
  CHECK_THAT(log, Catch::Contains("checkpoint.ckpt"));
  for (const char* file :
       {"episodes.csv", "evaluations.csv", "models.csv", "config.yaml", "checkpoint.ckpt"})
    CHECK_FALSE(fs::exists(run / file));
  // A resume of a directory holding only a log says what is missing; a fresh run starts over.
  WriteFileAtomically((run / "episodes.csv").string(), "episode\n");
  CHECK(Run({"train", "--out", run.string(), "--resume"}) == 1);
  fs::remove(run / "episodes.csv");
  CHECK(Run({"train", "--config", config.string(), "--out", run.string()}) == 0);
}

// Fault injection: SIGKILL while the checkpoint is being written. The test watches for the
// child's temporary checkpoint file (WriteFileAtomically's "checkpoint.ckpt.tmp.<pid>") and
// kills at once; a kill that came too late (the file already renamed) is tried again. The old
// checkpoint must be whole, and a resume must remove the stale temporary and write what an
// uninterrupted run writes.
TEST_CASE("A run directory that cannot be resumed exactly is refused and left untouched",
          "[apps][training]") {
  const fs::path dir = Scratch("refuse");
  const fs::path config = SmallConfig(dir, "kinematic", 4);
  const fs::path run = dir / "run";
  // --resume on a directory that does not exist yet starts the run (the main job's first call).
  REQUIRE(Run({"train", "--config", config.string(), "--out", run.string(), "--resume"}) == 0);
  REQUIRE(fs::exists(run / "checkpoint.ckpt"));
  CHECK(Run({"train", "--config", config.string(), "--out", run.string()}) == 1);  // no --resume
  for (const char* lost : {"config.yaml", "checkpoint.ckpt", "evaluations.csv", "models.csv"}) {
    INFO(lost);
    const fs::path copy = dir / (std::string("without_") + lost);
    fs::copy(run, copy, fs::copy_options::recursive);
    fs::remove(copy / lost);
    const std::string episodes = ReadFile((copy / "episodes.csv").string());
    REQUIRE(episodes.size() > 100);
    const auto files = std::distance(fs::recursive_directory_iterator(copy), {});
    CHECK(Run({"train", "--out", copy.string(), "--resume"}) == 1);
    CHECK(ReadFile((copy / "episodes.csv").string()) == episodes);
    CHECK(std::distance(fs::recursive_directory_iterator(copy), {}) == files);
  }
}

TEST_CASE("A learner larger than the machine's memory is refused naming its keys, before a file",
          "[apps][training]") {
  // 100 M transitions and hidden layers of 65536 units are each valid, and together need
  // hundreds of GB: refused up front (Linux would let a replay buffer that size be allocated,
  // and the run be killed when filling it).
  const fs::path dir = Scratch("too_large");
  const fs::path config = SmallConfig(dir, "kinematic", 2,
                                      "replay:\n  capacity: 100000000\n"
                                      "td3:\n  actor_hidden: [65536, 65536]\n");
  TrainConfig loaded = LoadPresetWithConfig("ours", false, config.string());
  CHECK_THROWS_WITH(Train(loaded, LoadRobotFile(ResolveDataPath(loaded.robot)),
                          {(dir / "run").string(), false, ""}, std::cout),
                    Catch::Contains("replay.capacity, td3.actor_hidden") &&
                        Catch::Contains("more than this machine's"));
  CHECK(Run({"train", "--config", config.string(), "--out", (dir / "run").string()}) == 1);
  CHECK_FALSE(fs::exists(dir / "run"));
}

TEST_CASE("A diverging run stops before a NaN is written, and its checkpoint stays good",
          "[apps][training]") {
  const fs::path dir = Scratch("diverge");
  const fs::path config =
      SmallConfig(dir, "kinematic", 12, "td3:\n  critic_lr: 1.0e30\n  actor_lr: 1.0e30\n");
  const fs::path run = dir / "run";
  CHECK(Run({"train", "--config", config.string(), "--out", run.string()}) == 1);
  const std::string episodes = ReadFile((run / "episodes.csv").string());
  CHECK(episodes.find("nan") == std::string::npos);
  CHECK(episodes.find("inf") == std::string::npos);
  CHECK(CsvTable::Read((run / "episodes.csv").string()).rows() < 12);
  // The checkpoint restores, and the run resumes into the same divergence: an error again.
  CHECK(Run({"train", "--out", run.string(), "--resume"}) == 1);
  CHECK(ReadFile((run / "episodes.csv").string()) == episodes);
}

TEST_CASE("A checkpoint with a valid CRC but absurd counters is refused, the run untouched",
          "[apps][training]") {
  const fs::path dir = Scratch("absurd");
  const fs::path run = dir / "run";
  REQUIRE(Run({"train", "--config", SmallConfig(dir, "kinematic", 3).string(), "--out",
               run.string()}) == 0);
  const std::string good = ReadFile((run / "checkpoint.ckpt").string());
  const std::string episodes = ReadFile((run / "episodes.csv").string());
  // The trainer section starts with episode (int32), environment steps (int64), level (int32).
  auto patched = [&](std::size_t offset, auto value, const std::string& tail) {
    Sections sections = UnpackSections(good, "CKPT", "good");
    std::string& trainer = sections["trainer"];
    std::memcpy(trainer.data() + offset, &value, sizeof value);
    trainer += tail;
    return PackSections("CKPT", sections);
  };
  const std::pair<std::string, std::string> cases[] = {
      {patched(0, std::int32_t{2147483647}, ""), "beyond 1e8"},
      {patched(4, std::int64_t{1} << 62, ""), "environment steps in 3 episodes"},
      {patched(12, std::int32_t{1000000000}, ""), "after 3 episodes"},
      {patched(0, std::int32_t{3}, "xyz"), "trailing bytes"}};
  for (const auto& [bytes, message] : cases) {
    INFO(message);
    WriteFileAtomically((run / "checkpoint.ckpt").string(), bytes);
    CHECK(Run({"train", "--out", run.string(), "--resume", "--episodes", "5"}) == 1);
    CHECK(ReadFile((run / "episodes.csv").string()) == episodes);
    CHECK(ReadFile((run / "checkpoint.ckpt").string()) == bytes);
  }
}

TEST_CASE("A missing test goal file is an error before the run directory exists",
          "[apps][training]") {
  const fs::path dir = Scratch("no_goals");
  const fs::path config = SmallConfig(dir, "kinematic", 2);
  fs::remove(dir / "goals.csv");
  CHECK(Run({"train", "--config", config.string(), "--out", (dir / "run").string()}) == 1);
  CHECK_FALSE(fs::exists(dir / "run"));
}

// SmallConfig's run that never updates (learning starts after the run ends).
fs::path FrozenConfig(const fs::path& dir, int episodes) {
  fs::create_directories(dir);
  const fs::path config = SmallConfig(dir, "kinematic", episodes);
  std::string text = ReadFile(config.string());
  text.replace(text.find("learning_starts: 100"), 20, "learning_starts: 100000");
  WriteFileAtomically(config.string(), text);
  return config;
}

TEST_CASE("A run started with --init-from takes a policy file's actor or a run's whole agent",
          "[apps][training]") {
  const fs::path dir = Scratch("init_from");
  const fs::path source = SmallConfig(dir, "kinematic", 6);
  REQUIRE(Run({"train", "--config", source.string(), "--out", (dir / "a").string()}) == 0);
  const fs::path frozen = FrozenConfig(dir / "frozen", 1);
  // From the policy: the run's final actor is the source's, untouched by a run that never
  // updates.
  REQUIRE(Run({"train", "--config", frozen.string(), "--init-from", (dir / "a/best.model").string(),
               "--out", (dir / "b").string()}) == 0);
  auto actor = [](const fs::path& file) {
    return ParsePolicyFile(ReadFile(file.string()), file.string()).actor.parameters();
  };
  CHECK(actor(dir / "b/best.model") == actor(dir / "a/best.model"));
  // From the run: its TD3 section (actor, critics, targets, Adam moments, update count) whole.
  REQUIRE(Run({"train", "--config", frozen.string(), "--init-from", (dir / "a").string(), "--out",
               (dir / "c").string()}) == 0);
  auto td3 = [](const fs::path& run) {
    const std::string name = (run / "checkpoint.ckpt").string();
    return UnpackSections(ReadFile(name), "CKPT", name).at("td3");
  };
  CHECK(td3(dir / "c") == td3(dir / "a"));
  // ... and explores as the source last did: its noise goes on decaying from the source's.
  const CsvTable run_a = CsvTable::Read((dir / "a/episodes.csv").string());
  const CsvTable continued = CsvTable::Read((dir / "c/episodes.csv").string());
  const double last = run_a.Number(run_a.rows() - 1, "noise_scale");
  const double decay = run_a.Number(1, "noise_scale") / run_a.Number(0, "noise_scale");
  CHECK(continued.Number(0, "noise_scale") < last);
  CHECK(continued.Number(0, "noise_scale") == Approx(last * decay));
  // An actor of another shape, another algorithm, a resumed run: refused, nothing written.
  fs::create_directories(dir / "wider");
  const fs::path wider = SmallConfig(dir / "wider", "kinematic", 1, "td3:\n  actor_hidden: [32]\n");
  CHECK(Run({"train", "--config", wider.string(), "--init-from", (dir / "a/best.model").string(),
             "--out", (dir / "d").string()}) == 1);
  CHECK_FALSE(fs::exists(dir / "d"));
  CHECK(Run({"train", "--preset", "ppo", "--config", frozen.string(), "--init-from",
             (dir / "a").string(), "--out", (dir / "e").string()}) == 1);
  CHECK_FALSE(fs::exists(dir / "e"));
  CHECK(Run({"train", "--out", (dir / "b").string(), "--resume", "--init-from",
             (dir / "a").string()}) == 1);
}

TEST_CASE("A timed run charges its wall time to the parts of the training loop",
          "[apps][training]") {
  const fs::path dir = Scratch("time_split");
  TrainConfig config = LoadPreset("ours");
  // Long enough that the run's set-up before the split starts (its first checkpoint, the run
  // files) is well under a fifth of it: at 6 episodes it was about a fifth.
  ApplyTrainConfigFile(SmallConfig(dir, "kinematic", 16).string(), &config);
  TimeSplit split;
  const auto start = std::chrono::steady_clock::now();
  std::ostringstream progress;
  const double best =
      Train(config, RobotParams{}, {(dir / "run").string(), false, "test", &split}, progress);
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  CHECK(best >= 0.0);
  for (TimeSplit::Part part :
       {TimeSplit::kEnvironment, TimeSplit::kActing, TimeSplit::kReplay, TimeSplit::kCritic,
        TimeSplit::kActor, TimeSplit::kOptimizer, TimeSplit::kLogging, TimeSplit::kTestProtocol}) {
    INFO(TimeSplit::Name(part));
    CHECK(split.seconds(part) > 0.0);
  }
  CHECK(split.total_seconds() <= wall);
  CHECK(split.total_seconds() > 0.8 * wall);  // the parts cover the run
  CHECK_THAT(split.Percentages(), Catch::StartsWith("environment=") &&
                                      Catch::Contains(" critic=") && Catch::EndsWith("%"));
}

TEST_CASE("A run killed at any moment resumes to the same results", "[apps][training][slow]") {
  const fs::path dir = Scratch("resume");
  // Level 0's goals inside the tolerance: the Difficulty Manager evaluates and moves on, so
  // that one moment below falls between an evaluation and its row. 8 episodes: checkpoints
  // at 0, 3, 6 and 8, a model at 5.
  const fs::path config = SmallConfig(dir, "kinematic", 8);
  std::string text = ReadFile(config.string());
  text.replace(text.find("eta: 0.6"), 8,
               "eta: 0.6\n  initial_distance_m: 0.03\n  initial_angle_rad: 0.03");
  WriteFileAtomically(config.string(), text);
  CheckKilledRunResumesIdentically(dir, config);  // a timed kill, mid-episode as likely as not
  CHECK(Run({"train", "--out", (dir / "killed").string(), "--resume", "--seed", "3"}) == 1);
  REQUIRE(CsvTable::Read((dir / "whole" / "evaluations.csv").string()).rows() >= 1);
  const KillMoment moments[] = {
      {"inside the first checkpoint's bytes, before the run's files", "checkpoint.ckpt", 1, 0.5},
      {"inside a later checkpoint's bytes", "checkpoint.ckpt", 3, 0.5},
      {"inside an episode's row", "episodes.csv", 4, 0.5},
      {"inside an evaluation: its episodes run, its row not written", "evaluations.csv", 2, 0.0},
      {"inside a model file", "models/", 1, 0.5},
      {"inside the test protocol after training", "test/", 1, 0.5},
      {"inside the best model's copy", "best.model", 1, 0.5}};
  int index = 0;
  for (const KillMoment& moment : moments) {
    INFO(moment.what);
    CheckKilledAtResumesIdentically(dir, config, moment, ++index);
  }
}

// serl commission pauses a run at half its episodes to see whether it has begun to learn.
TEST_CASE(
    "A paused run keeps its checkpoint, skips the test protocol and resumes to the same results",
    "[apps][training]") {
  const fs::path dir = Scratch("pause");
  TrainConfig config = LoadPreset("ours");
  ApplyTrainConfigFile(SmallConfig(dir, "kinematic", 8).string(), &config);
  std::ostringstream progress;
  const fs::path whole = dir / "whole", paused = dir / "paused";
  REQUIRE(Train(config, RobotParams{}, {whole.string(), false, "test"}, progress) >= 0.0);
  TrainOptions pause{paused.string(), false, "test"};
  pause.pause_after_episodes = 4;  // between the checkpoints at 3 and 6
  CHECK(Train(config, RobotParams{}, pause, progress) == 0.0);
  CHECK(CsvTable::Read((paused / "episodes.csv").string()).rows() == 4);
  CHECK(fs::exists(paused / "checkpoint.ckpt"));
  for (const char* untested : {"tests.csv", "summary.json", "best.model"})
    CHECK_FALSE(fs::exists(paused / untested));
  CHECK_THAT(ReadFile((paused / "config.yaml").string()), Catch::Contains("episodes: 8"));
  Train(config, RobotParams{}, {paused.string(), true, "test"}, progress);
  for (const char* file : {"episodes.csv", "evaluations.csv", "models.csv", "tests.csv",
                           "summary.json", "best.model", "checkpoint.ckpt", "config.yaml"}) {
    INFO(file);
    CHECK(ReadFile((paused / file).string()) == ReadFile((whole / file).string()));
  }
}

TEST_CASE("A TD3 run with goal relabeling and n-step returns resumes to the same results",
          "[apps][training][slow]") {
  const fs::path dir = Scratch("resume_relabel");
  CheckKilledRunResumesIdentically(
      dir, SmallConfig(dir, "kinematic", 12,
                       "td3:\n  n_step: 3\nrelabel:\n  strategy: future\n  ratio: 2\n"));
}

TEST_CASE("Domain randomization draws a plant per training episode, logged, and resumes exactly",
          "[apps][training][slow]") {
  const fs::path dir = Scratch("randomize");
  const std::string spreads =
      "plant:\n  randomize:\n    radius_scale: 0.05\n    steer_offset_rad: 0.03\n"
      "    pose_noise_m: 0.004\n    dead_motor_probability: 0.3\n";
  CheckKilledRunResumesIdentically(dir, SmallConfig(dir, "kinematic", 12, spreads));
  const CsvTable episodes = CsvTable::Read((dir / "whole" / "episodes.csv").string());
  REQUIRE(episodes.rows() == 12);
  std::set<std::string> scales, dead;
  for (std::size_t row = 0; row < episodes.rows(); ++row) {
    CHECK(std::abs(episodes.Number(row, "fl_radius_scale") - 1.0) <= 0.05);
    CHECK(std::abs(episodes.Number(row, "rr_steer_offset_rad")) <= 0.03);
    CHECK((episodes.Number(row, "pose_noise_m") >= 0.0 &&
           episodes.Number(row, "pose_noise_m") <= 0.004));
    scales.insert(episodes.Text(row, "fl_radius_scale"));
    dead.insert(episodes.Text(row, "dead_motor"));
  }
  CHECK(scales.size() == 12);  // a new plant every episode
  CHECK(dead.contains("none"));
  CHECK(dead.size() > 1);  // and some with a dead motor (p = 0.3 over 12 episodes)
}

// PPO with rollouts of 100 steps: checkpoints land mid-rollout. On ODE, so that episodes are
// slow enough for the kill to land mid-run with these small networks.
TEST_CASE("PPO and SSRL runs killed mid-way resume to the same results", "[apps][training][slow]") {
  for (const char* algorithm : {"ppo", "ssrl"}) {
    INFO(algorithm);
    const fs::path dir = Scratch(std::string("resume_") + algorithm);
    const std::string extra = std::string("algorithm: ") + algorithm +
                              "\nnoise:\n  kind: episodic\n"
                              "ppo:\n  rollout_steps: 100\n  minibatch_size: 20\n"
                              "ssrl:\n  batch_size: 32\n";
    CheckKilledRunResumesIdentically(dir, SmallConfig(dir, "ode", 40, extra));
  }
}

}  // namespace
}  // namespace serl
