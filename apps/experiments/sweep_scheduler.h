#pragma once

// What the local and the MPI scheduler of a sweep share; private to apps/experiments.
#include <cstddef>
#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

#include "serl/experiments/sweep.h"

namespace serl {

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
std::string HostName();

// A finished run, as OUT/sweep.csv records it.
struct FinishedRun {
  std::string name;  // its directory's name
  int exit_code{0};
  double wall_s{0.0};
  int rank{0};  // the MPI rank that ran it (0 when local)
  std::string host;
};
// Appends `run` to OUT/sweep.csv (run, exit_code, wall_s, rank, host) and says so, with
// `finished` of `total` runs done.
void RecordRun(const std::filesystem::path& out, const FinishedRun& run, int finished,
               std::size_t total, std::ostream& progress);

}  // namespace serl
