#pragma once

#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

namespace serl {

// One training run of a sweep: `serl train <args> --out <dir>`.
struct SweepRun {
  std::string group;  // the sweep file's name for it: runs are grouped by it in the table
  int seed{0};
  std::vector<std::string> train_args;
  std::filesystem::path dir;  // OUT/<group>_s<seed>
};

// Sweep files (docs/sweeps.md):
//   seeds: [1, 2, 3]          # default seeds of every group
//   sim: ode                  # optional, passed to every run
//   episodes: 1000            # optional cap
//   runs:
//     ours: {preset: ours}
//     bl: {preset: bl, seeds: [1]}
//     ours_cal: {preset: ours, config: mm.yaml, robot: cal.yaml}
// Errors are ConfigErrors naming file, line and key.
std::vector<SweepRun> LoadSweepFile(const std::string& path, const std::filesystem::path& out);

// Runs every run whose directory holds no summary.json yet (a started one with --resume) as a
// child `serl train` process, `jobs` at a time, output in OUT/logs/<run>.log, each finished
// run's exit code and wall time appended to OUT/sweep.csv. Returns the number that failed.
int RunSweepLocally(const std::vector<SweepRun>& runs, const std::filesystem::path& out,
                    const std::string& serl_binary, int jobs, std::ostream& progress);

// Under an MPI launcher (mpirun, or srun with PMI/PMIx): every rank runs one run at a time,
// taken from a queue that rank 0 holds; rank 0 alone writes OUT/sweep.csv and the progress.
// Each run is still a `serl train` child in its own directory (OUT must be shared by the
// machines). Returns the number of failed runs on rank 0, 0 elsewhere; *is_root says which.
int RunSweepMpi(const std::vector<SweepRun>& runs, const std::filesystem::path& out,
                const std::string& serl_binary, std::ostream& progress, bool* is_root);
// True when this process was started by an MPI launcher (its environment says so).
bool StartedByMpiLauncher();

// Per group over its seeds: mean ± std and the 95% bootstrap interval of the mean of episodes
// (and thousands of environment steps) to the first passed evaluation, episodes to ≥ 95% test
// success, best test success, and wall time; "n/m" says how many seeds got there at all.
std::string SweepTable(const std::vector<SweepRun>& runs, const std::filesystem::path& out);

}  // namespace serl
