#include "serl/experiments/sweep.h"

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <random>

#include "serl/agents/lane_pool.h"
#include "serl/io/atomic_file.h"
#include "serl/io/config_error.h"
#include "serl/io/csv_table.h"
#include "serl/io/data_paths.h"
#include "serl/io/directory_lock.h"
#include "serl/io/train_config.h"
#include "serl/io/yaml_reader.h"
#include "sweep_scheduler.h"

namespace serl {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;
using Presence = YamlReader::Presence;

bool Completed(const SweepRun& run) { return fs::exists(run.dir / "summary.json"); }

// Episode (and environment steps) of the first passed evaluation, episode of the first saved
// model with ≥ 95% test success, the best test success; NaN when never.
struct RunMetrics {
  double first_pass{NAN}, first_pass_steps{NAN}, to_95{NAN}, best{NAN}, wall_s{NAN};
};

RunMetrics Metrics(const SweepRun& run, const std::map<std::string, double>& walls) {
  RunMetrics m;
  const CsvTable evaluations = CsvTable::Read((run.dir / "evaluations.csv").string());
  for (std::size_t r = 0; r < evaluations.rows(); ++r) {
    if (evaluations.Text(r, "outcome") == "S") {
      m.first_pass = evaluations.Number(r, "episode");
      break;
    }
  }
  if (!std::isnan(m.first_pass)) {
    const CsvTable episodes = CsvTable::Read((run.dir / "episodes.csv").string());
    for (std::size_t r = 0; r < episodes.rows(); ++r)
      if (episodes.Number(r, "episode") == m.first_pass)
        m.first_pass_steps = episodes.Number(r, "env_steps");
  }
  const CsvTable tests = CsvTable::Read((run.dir / "tests.csv").string());
  for (std::size_t r = 0; r < tests.rows(); ++r) {
    const double success = tests.Number(r, "success_rate");
    const double episode = tests.Number(r, "episode");
    m.best = std::isnan(m.best) ? success : std::max(m.best, success);
    if (success >= 0.95 && (std::isnan(m.to_95) || episode < m.to_95)) m.to_95 = episode;
  }
  const auto wall = walls.find(run.dir.filename().string());
  if (wall != walls.end()) m.wall_s = wall->second;
  return m;
}

// "mean ± std [lo, hi] (n/m)" over the finite values; the interval is the 2.5–97.5 percentile
// of 2000 bootstrap means (seeded: the table is reproducible). Without any, `none` (0/m): "never"
// for what a run may not reach, "not recorded" for what sweep.csv does not hold.
std::string Statistic(const std::vector<double>& all, double scale, const char* format,
                      const char* none = "never") {
  std::vector<double> x;
  for (double v : all)
    if (std::isfinite(v)) x.push_back(v * scale);
  char text[320];
  if (x.empty()) {
    std::snprintf(text, sizeof text, "%s (0/%zu)", none, all.size());
    return text;
  }
  const double n = static_cast<double>(x.size());
  double mean = 0.0, var = 0.0;
  for (double v : x) mean += v / n;
  for (double v : x) var += (v - mean) * (v - mean) / std::max(1.0, n - 1.0);
  std::mt19937_64 rng(0);
  std::vector<double> means(2000);
  for (double& b : means) {
    double sum = 0.0;
    for (std::size_t k = 0; k < x.size(); ++k) sum += x[rng() % x.size()];
    b = sum / n;
  }
  std::sort(means.begin(), means.end());
  char value[64], lo[64], hi[64], sd[64];
  std::snprintf(value, sizeof value, format, mean);
  std::snprintf(sd, sizeof sd, format, std::sqrt(var));
  std::snprintf(lo, sizeof lo, format, means[50]);
  std::snprintf(hi, sizeof hi, format, means[1949]);
  std::snprintf(text, sizeof text, "%s ± %s [%s, %s] (%zu/%zu)", value, sd, lo, hi, x.size(),
                all.size());
  return text;
}

// A group's seeds (its own, or the file's that it inherits): at least one, none negative, none
// twice (a seed is one run directory; twice, it would count twice in the table's statistics).
void RequireSeeds(const YamlReader& where, const std::vector<int>& seeds) {
  if (seeds.empty()) where.Fail(where.Path("seeds"), "expected at least one seed");
  for (auto seed = seeds.begin(); seed != seeds.end(); ++seed) {
    if (*seed < 0)
      where.Fail(where.Path("seeds"), "expected seeds >= 0, got " + std::to_string(*seed));
    if (std::find(seeds.begin(), seed, *seed) != seed)
      where.Fail(where.Path("seeds"), "seed " + std::to_string(*seed) + " is given twice");
  }
}

}  // namespace

std::vector<SweepRun> LoadSweepFile(const std::string& path, const fs::path& out) {
  YamlReader file = YamlReader::FromFile(path);
  std::vector<int> default_seeds{1};
  std::string sim;
  int episodes = 0;
  file.Read("seeds", &default_seeds, Presence::kOptional);
  file.Read("sim", &sim, Presence::kOptional);
  file.Read("episodes", &episodes, Presence::kOptional);
  if (file.Has("episodes") && !(episodes >= 1 && episodes <= 100'000'000))
    file.Fail("episodes", "expected an integer in [1, 1e8], got " + std::to_string(episodes));
  YamlReader groups = file.Map("runs");
  std::vector<SweepRun> runs;
  for (const std::string& name : groups.Keys()) {
    YamlReader group = groups.Map(name);
    // A group names directories under --out: `../x` or `/x` would write outside it.
    const bool plain = !name.empty() && name != "." && name != ".." &&
                       name.find_first_not_of(
                           "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz"
                           "0123456789_.-") == std::string::npos;
    if (!plain)
      groups.Fail(groups.Path(name),
                  "a group name must be letters, digits, '_', '.' or '-' (it names directories "
                  "under --out)");
    std::string preset, config, robot;
    std::vector<int> seeds = default_seeds;
    group.Read("preset", &preset, Presence::kRequired);
    group.Read("config", &config, Presence::kOptional);
    group.Read("robot", &robot, Presence::kOptional);
    group.Read("seeds", &seeds, Presence::kOptional);
    group.Finish();
    RequireSeeds(group.Has("seeds") ? group : file, seeds);
    // Each group's preset and config are read now, before any run directory is made, as its
    // `serl train` children will read them (otherwise they would fail one by one).
    try {
      LoadPresetWithConfig(preset, true, config.empty() ? "" : ResolveDataPath(config));
    } catch (const ConfigError& e) {
      group.Fail(group.Path(config.empty() ? "preset" : "config"), e.what());
    }
    for (int seed : seeds) {
      SweepRun run{name, seed, {"--preset", preset, "--seed", std::to_string(seed)}, {}};
      if (!config.empty()) run.train_args.insert(run.train_args.end(), {"--config", config});
      if (!robot.empty()) run.train_args.insert(run.train_args.end(), {"--robot", robot});
      if (!sim.empty()) run.train_args.insert(run.train_args.end(), {"--sim", sim});
      if (episodes > 0)
        run.train_args.insert(run.train_args.end(), {"--episodes", std::to_string(episodes)});
      run.dir = out / (name + "_s" + std::to_string(seed));
      runs.push_back(std::move(run));
    }
  }
  file.Finish();
  if (runs.empty()) file.Fail("runs", "expected at least one run");
  return runs;
}

std::vector<const SweepRun*> PendingRuns(const std::vector<SweepRun>& runs, const fs::path& out,
                                         std::ostream& progress) {
  fs::create_directories(out / "logs");
  std::vector<const SweepRun*> queue;
  for (const SweepRun& run : runs) {
    if (Completed(run)) {
      progress << "skip " << run.dir.filename().string() << " (completed)\n";
    } else {
      queue.push_back(&run);
    }
  }
  progress << std::flush;
  return queue;
}

int StartRun(const SweepRun& run, const std::string& binary, const fs::path& out, int threads,
             std::ostream& progress) {
  const fs::path log = out / "logs" / (run.dir.filename().string() + ".log");
  const bool resume = fs::exists(run.dir / "checkpoint.ckpt");
  std::vector<std::string> args{binary, "train", "--threads", std::to_string(threads)};
  if (resume) {
    args.insert(args.end(), {"--resume", "--out", run.dir.string()});
  } else {
    args.insert(args.end(), run.train_args.begin(), run.train_args.end());
    args.insert(args.end(), {"--out", run.dir.string()});
  }
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error("fork failed for " + run.dir.string());
  if (pid == 0) {
    const int fd = open(log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
    if (fd >= 0) {
      dup2(fd, STDOUT_FILENO);
      dup2(fd, STDERR_FILENO);
    }
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    execv(binary.c_str(), argv.data());
    _exit(127);
  }
  progress << (resume ? "resume " : "start ") << run.dir.filename().string() << "\n" << std::flush;
  return pid;
}

int ExitCode(int status) {
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

std::string HostName() {
  char name[256] = {};
  gethostname(name, sizeof name - 1);
  return name;
}

void RecordRun(const fs::path& out, const FinishedRun& run, int finished, std::size_t total,
               std::ostream& progress) {
  const fs::path table = out / "sweep.csv";
  const std::string before =
      fs::exists(table) ? ReadFile(table.string()) : "run,exit_code,wall_s,rank,host\n";
  WriteFileAtomically(table.string(), before + run.name + "," + std::to_string(run.exit_code) +
                                          "," + std::to_string(run.wall_s) + "," +
                                          std::to_string(run.rank) + "," + run.host + "\n");
  char line[300];
  std::snprintf(line, sizeof line, "done %s: exit %d, %.0f s on rank %d (%d/%zu finished)\n",
                run.name.c_str(), run.exit_code, run.wall_s, run.rank, finished, total);
  progress << line << std::flush;
}

int RunSweepLocally(const std::vector<SweepRun>& runs, const fs::path& out,
                    const std::string& serl_binary, int jobs, std::ostream& progress) {
  const DirectoryLock lock(out.string());  // one local sweep per directory (MPI ranks share it)
  const std::vector<const SweepRun*> queue = PendingRuns(runs, out, progress);
  const std::string host = HostName();
  struct Running {
    const SweepRun* run;
    Clock::time_point start;
  };
  std::map<pid_t, Running> running;
  const int threads = std::max(1, HardwareThreads() / std::max(1, jobs));
  std::size_t next = 0;
  int failures = 0, finished = 0;
  while (next < queue.size() || !running.empty()) {
    while (next < queue.size() && static_cast<int>(running.size()) < jobs) {
      const SweepRun& run = *queue[next++];
      running[StartRun(run, serl_binary, out, threads, progress)] = {&run, Clock::now()};
    }
    int status = 0;
    const pid_t pid = waitpid(-1, &status, 0);
    const auto it = running.find(pid);
    if (it == running.end()) continue;
    const double wall = std::chrono::duration<double>(Clock::now() - it->second.start).count();
    const int code = ExitCode(status);
    const std::string name = it->second.run->dir.filename().string();
    running.erase(it);
    ++finished;
    failures += code != 0;
    RecordRun(out, {name, code, wall, 0, host}, finished, queue.size(), progress);
  }
  return failures;
}

std::string SweepTable(const std::vector<SweepRun>& runs, const fs::path& out) {
  std::map<std::string, double> walls;
  if (fs::exists(out / "sweep.csv")) {
    const CsvTable table = CsvTable::Read((out / "sweep.csv").string());
    for (std::size_t r = 0; r < table.rows(); ++r)
      if (table.Text(r, "exit_code") == "0")
        walls[table.Text(r, "run")] = table.Number(r, "wall_s");
  }
  std::vector<std::string> groups;
  for (const SweepRun& run : runs)
    if (std::find(groups.begin(), groups.end(), run.group) == groups.end())
      groups.push_back(run.group);
  std::string text =
      "group | episodes to first pass | steps to first pass (k) | episodes to >= 95% test | best "
      "test success (%) | wall time (s)\n";
  for (const std::string& group : groups) {
    std::vector<double> pass, pass_steps, to95, best, wall;
    for (const SweepRun& run : runs) {
      if (run.group != group) continue;
      RunMetrics m;
      if (Completed(run)) m = Metrics(run, walls);
      pass.push_back(m.first_pass);
      pass_steps.push_back(m.first_pass_steps);
      to95.push_back(m.to_95);
      best.push_back(m.best);
      wall.push_back(m.wall_s);
    }
    text += group + " | " + Statistic(pass, 1.0, "%.0f") + " | " +
            Statistic(pass_steps, 1e-3, "%.0f") + " | " + Statistic(to95, 1.0, "%.0f") + " | " +
            Statistic(best, 100.0, "%.1f") + " | " + Statistic(wall, 1.0, "%.1f", "not recorded") +
            "\n";
  }
  return text;
}

}  // namespace serl
