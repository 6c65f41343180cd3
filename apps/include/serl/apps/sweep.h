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

// Sweep files (README.md "Sweeps"):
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

// The pieces both schedulers share.
// The runs without summary.json, in order; says "skip" for the others.
std::vector<const SweepRun*> PendingRuns(const std::vector<SweepRun>& runs,
                                         const std::filesystem::path& out, std::ostream& progress);
// fork + exec of `serl train --threads THREADS` for `run` (resumed when it has a checkpoint),
// output appended to OUT/logs/<run>.log; returns the child's pid. Runs side by side share the
// cores: THREADS is the cores per run (the results do not depend on it).
int StartRun(const SweepRun& run, const std::string& serl_binary, const std::filesystem::path& out,
             int threads, std::ostream& progress);
// The exit code of a child's wait status (128 + signal when killed).
int ExitCode(int wait_status);
// Appends the finished run to OUT/sweep.csv (run, exit_code, wall_s, rank, host) and says so.
void RecordRun(const std::filesystem::path& out, const std::string& name, int exit_code,
               double wall_s, int rank, const std::string& host, int finished, std::size_t total,
               std::ostream& progress);
std::string HostName();

// Per group over its seeds: mean ± std and the 95% bootstrap interval of the mean of episodes
// (and thousands of environment steps) to the first passed evaluation, episodes to ≥ 95% test
// success, best test success, and wall time; "n/m" says how many seeds got there at all.
std::string SweepTable(const std::vector<SweepRun>& runs, const std::filesystem::path& out);

}  // namespace serl
