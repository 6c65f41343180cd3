// serl sweep: runs as child processes, N at a time, skipped when completed, one table.
#include "serl/experiments/sweep.h"

#include <unistd.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <set>
#include <sstream>

#include "serl/cli/command.h"
#include "serl/figures/sweep_figures.h"
#include "serl/io/atomic_file.h"
#include "serl/io/config_error.h"
#include "serl/io/csv_table.h"
#include "serl/io/train_config.h"
#include "support/temp_paths.h"

namespace serl {
namespace {

namespace fs = std::filesystem;

// Each test its own directory: ctest runs them in parallel.
fs::path SweepDir(const std::string& name) {
  const fs::path dir = testing::FreshTempDir("sweep_" + name);
  WriteFileAtomically((dir / "goals.csv").string(), "x,y,theta\n0.5,0.2,0.3\n-0.4,0.6,-1.0\n");
  WriteFileAtomically((dir / "small.yaml").string(),
                      "sim: kinematic\nenv:\n  max_steps: 100\n"
                      "curriculum:\n  evaluation_goals: 4\n  window: 2\n  eta: 0.6\n"
                      "training:\n  learning_starts: 100\n  checkpoint_every_episodes: 3\n"
                      "  save_every_episodes: 3\n  test_goals: " +
                          (dir / "goals.csv").string() +
                          "\ntd3:\n  actor_hidden: [16]\n  critic_hidden: [16]\n");
  return dir;
}

}  // namespace

TEST_CASE(
    "a sweep of 2 presets x 2 seeds runs 2 at a time, makes its table and skips "
    "completed runs",
    "[apps][sweep]") {
  const fs::path dir = SweepDir("runs");
  const std::string config = (dir / "small.yaml").string();
  WriteFileAtomically((dir / "sweep.yaml").string(),
                      "seeds: [1, 2]\nepisodes: 4\nruns:\n  ours: {preset: ours, config: " +
                          config + "}\n  bl: {preset: bl, config: " + config + "}\n");
  const fs::path out = dir / "out";
  const std::vector<SweepRun> runs = LoadSweepFile((dir / "sweep.yaml").string(), out);
  REQUIRE(runs.size() == 4);
  CHECK(runs[0].dir == out / "ours_s1");
  CHECK(runs[3].dir == out / "bl_s2");
  std::ostringstream progress;
  CHECK(RunSweepLocally(runs, out, SERL_BINARY, 2, progress) == 0);
  for (const SweepRun& run : runs) CHECK(fs::exists(run.dir / "summary.json"));
  CHECK(CsvTable::Read((out / "sweep.csv").string()).rows() == 4);
  const std::string table = SweepTable(runs, out);
  CHECK_THAT(table,
             Catch::Contains("ours | ") && Catch::Contains("bl | ") && Catch::Contains("(2/2)"));
  // Rerun: everything is skipped, nothing is run again.
  std::ostringstream again;
  CHECK(RunSweepLocally(runs, out, SERL_BINARY, 2, again) == 0);
  CHECK_THAT(again.str(), Catch::Contains("skip ours_s1 (completed)") && !Catch::Contains("start"));
  CHECK(CsvTable::Read((out / "sweep.csv").string()).rows() == 4);
  CHECK_THAT(table, !Catch::Contains("not recorded"));
  // Runs that sweep.csv does not hold (run by hand into the directory) count in every column
  // but the wall time, which is then not recorded rather than never reached.
  const fs::path copied = dir / "copied";
  fs::create_directories(copied);
  for (const SweepRun& run : runs) fs::copy(run.dir, copied / run.dir.filename());
  const std::string table_of_copies =
      SweepTable(LoadSweepFile((dir / "sweep.yaml").string(), copied), copied);
  CHECK_THAT(table_of_copies,
             Catch::Contains("| not recorded (0/2)\n") && !Catch::Contains("never (0/2)\n"));

  // The figures over seeds: groups from the directory names, tools from the configs.
  const std::vector<SweepMember> members = FindSweepMembers({out});
  REQUIRE(members.size() == 4);
  CHECK(members[0].group == "bl");
  CHECK(members[1].seed == 2);
  CHECK(members[0].without_tools());
  CHECK(members[2].with_tools());  // ours: DM and episodic noise
  REQUIRE(RunPlot({out.string(), "--out", (dir / "figures").string()}) == 0);
  for (const char* png : {"fig3_algorithms.png", "fig4a_evaluations.png", "fig4b_test_success.png",
                          "fig5_ccdf.png"}) {
    INFO(png);
    REQUIRE(fs::exists(dir / "figures" / png));
    CHECK(fs::file_size(dir / "figures" / png) > 1000);
  }
  // Fig. 4b against environment steps too: a band per group on a grid in thousands of steps
  // that ends within the longest seed's steps.
  const std::string steps_band =
      ReadFile((dir / "figures/data/ours_best_test_steps_band.dat").string());
  std::istringstream rows(steps_band);
  double x = 0, mean = 0, lo = 0, hi = 0, last_x = -1;
  int points = 0;
  while (rows >> x >> mean >> lo >> hi) {
    CHECK(x > last_x);
    CHECK((lo <= mean && mean <= hi && hi <= 100));
    last_x = x;
    ++points;
  }
  CHECK(points > 10);
  double most_steps = 0;
  for (const char* run : {"ours_s1", "ours_s2"}) {
    const CsvTable episodes = CsvTable::Read((out / run / "episodes.csv").string());
    most_steps = std::max(most_steps, episodes.Number(episodes.rows() - 1, "env_steps"));
  }
  CHECK(last_x * 1000 <= most_steps);
  CHECK(last_x * 1000 > 0.95 * most_steps);
  // A sweep of runs with the tools only (the sample-efficiency study's kind): the panels
  // without any say so, and gnuplot draws the rest.
  const std::vector<SweepMember> with_tools(members.begin() + 2, members.end());
  REQUIRE(RenderSweepFigures(with_tools, dir / "tools_only", 50).size() == 4);
  CHECK(fs::file_size(dir / "tools_only" / "fig3_algorithms.png") > 1000);
  // Sweep and run directories do not mix.
  CHECK(RunPlot({out.string(), (out / "bl_s1").string(), "--out", (dir / "f2").string()}) != 0);
  fs::remove_all(dir);
}

// `mpirun -np 2 serl sweep ...` as a shell command, output in LOG.
int MpiSweep(const fs::path& sweep_file, const fs::path& out, const fs::path& log) {
  std::string command = std::string(SERL_MPIEXEC) + " -np 2 --oversubscribe";
  if (geteuid() == 0) command += " --allow-run-as-root";
  command += std::string(" '") + SERL_BINARY + "' sweep '" + sweep_file.string() + "' --out '" +
             out.string() + "' > '" + log.string() + "' 2>&1";
  return std::system(command.c_str());
}

TEST_CASE("under mpirun -np 2 a sweep shares its runs between the ranks and skips completed ones",
          "[apps][sweep]") {
  const fs::path dir = SweepDir("mpi");
  const std::string config = (dir / "small.yaml").string();
  WriteFileAtomically((dir / "sweep.yaml").string(),
                      "seeds: [1, 2]\nepisodes: 4\nruns:\n  ours: {preset: ours, config: " +
                          config + "}\n  bl: {preset: bl, config: " + config + "}\n");
  const fs::path out = dir / "out";
  REQUIRE(MpiSweep(dir / "sweep.yaml", out, dir / "mpi.log") == 0);
  INFO(ReadFile((dir / "mpi.log").string()));
  for (const char* run : {"ours_s1", "ours_s2", "bl_s1", "bl_s2"})
    CHECK(fs::exists(out / run / "summary.json"));
  const CsvTable table = CsvTable::Read((out / "sweep.csv").string());
  REQUIRE(table.rows() == 4);
  std::set<std::string> ranks;
  for (std::size_t r = 0; r < table.rows(); ++r) {
    CHECK(table.Text(r, "exit_code") == "0");
    ranks.insert(table.Text(r, "rank"));
  }
  CHECK(ranks == std::set<std::string>{"0", "1"});  // both ranks ran runs
  CHECK_THAT(ReadFile((out / "table.txt").string()),
             Catch::Contains("ours | ") && Catch::Contains("bl | ") && Catch::Contains("(2/2)"));
  // Rerun under MPI: all four skipped.
  REQUIRE(MpiSweep(dir / "sweep.yaml", out, dir / "again.log") == 0);
  const std::string again = ReadFile((dir / "again.log").string());
  CHECK_THAT(again, Catch::Contains("skip bl_s2 (completed)") && !Catch::Contains("start"));
  CHECK(CsvTable::Read((out / "sweep.csv").string()).rows() == 4);
  fs::remove_all(dir);
}

TEST_CASE("the shipped sweep files load, every preset exists", "[apps][sweep]") {
  // The paper's study (4 agents x 3 seeds) and the sample-efficiency study (9 groups x 5 seeds).
  for (const auto& [name, count] : {std::pair<const char*, std::size_t>{"paper_td3", 12},
                                    {"paper_fig3", 12},
                                    {"sample_efficiency", 45}}) {
    INFO(name);
    const std::vector<SweepRun> runs =
        LoadSweepFile(std::string(SERL_TEST_DATA_DIR) + "/sweeps/" + name + ".yaml", "out");
    CHECK(runs.size() == count);
    for (const SweepRun& run : runs) {
      const auto preset = std::find(run.train_args.begin(), run.train_args.end(), "--preset");
      REQUIRE(preset + 1 < run.train_args.end());
      CHECK_NOTHROW(LoadPreset(*(preset + 1)));
    }
  }
}

TEST_CASE("bad sweep files name the file, the line and the key", "[apps][sweep]") {
  const fs::path dir = SweepDir("bad");
  const std::string path = (dir / "bad.yaml").string();
  WriteFileAtomically(path, "runs:\n  ours: {preset: ours, seed: [1]}\n");
  CHECK_THROWS_WITH(LoadSweepFile(path, dir),
                    Catch::Contains("bad.yaml:2") && Catch::Contains("runs.ours.seed"));
  WriteFileAtomically(path, "seeds: [1]\n");
  CHECK_THROWS_WITH(LoadSweepFile(path, dir), Catch::Contains("runs"));
  WriteFileAtomically(path, "runs:\n  ours: {config: x.yaml}\n");
  CHECK_THROWS_WITH(LoadSweepFile(path, dir), Catch::Contains("runs.ours.preset"));
  // Paths out of --out, no episodes, negative seeds.
  for (const char* name : {"../x", "/tmp/x", "a/b", "..", "''"}) {
    INFO(name);
    WriteFileAtomically(path, std::string("runs:\n  ") + name + ": {preset: ours}\n");
    CHECK_THROWS_WITH(LoadSweepFile(path, dir),
                      Catch::Contains("bad.yaml:2") && Catch::Contains("a group name must be"));
  }
  for (const char* episodes : {"0", "-1"}) {
    WriteFileAtomically(path,
                        std::string("episodes: ") + episodes + "\nruns:\n  ours: {preset: ours}\n");
    CHECK_THROWS_WITH(LoadSweepFile(path, dir), Catch::Contains("bad.yaml:1: episodes"));
  }
  // A group's preset and config are read at load: an unknown preset, a config naming another
  // shipped preset, a bad key in the config.
  WriteFileAtomically(path, "runs:\n  x: {preset: no_such_preset}\n");
  CHECK_THROWS_WITH(LoadSweepFile(path, dir), Catch::Contains("bad.yaml:2") &&
                                                  Catch::Contains("runs.x.preset") &&
                                                  Catch::Contains("no_such_preset"));
  const std::string config = (dir / "c.yaml").string();
  WriteFileAtomically(config, "preset: residual\n");
  WriteFileAtomically(path, "runs:\n  x: {preset: ours, config: " + config + "}\n");
  CHECK_THROWS_WITH(LoadSweepFile(path, dir),
                    Catch::Contains("runs.x.config") && Catch::Contains("'residual'"));
  WriteFileAtomically(config, "td3:\n  gama: 0.9\n");
  CHECK_THROWS_WITH(LoadSweepFile(path, dir),
                    Catch::Contains("runs.x.config") && Catch::Contains("td3.gama"));
  CHECK_FALSE(fs::exists(dir / "x_s1"));  // nothing was made
  WriteFileAtomically(path, "runs:\n  ours: {preset: ours, seeds: [1, -2]}\n");
  CHECK_THROWS_WITH(LoadSweepFile(path, dir), Catch::Contains("bad.yaml:2") &&
                                                  Catch::Contains("expected seeds >= 0, got -2"));
  // A seed given twice would be one run counted twice in the table; the file's own seeds,
  // inherited by a group, are blamed at their line.
  WriteFileAtomically(path, "runs:\n  ours: {preset: ours, seeds: [3, 1, 3]}\n");
  CHECK_THROWS_WITH(LoadSweepFile(path, dir),
                    Catch::Contains("bad.yaml:2") && Catch::Contains("seed 3 is given twice"));
  WriteFileAtomically(path, "seeds: [-1]\nruns:\n  ours: {preset: ours}\n");
  CHECK_THROWS_WITH(LoadSweepFile(path, dir), Catch::Contains("bad.yaml:1: seeds") &&
                                                  Catch::Contains("expected seeds >= 0, got -1"));
  fs::remove_all(dir);
}

}  // namespace serl
