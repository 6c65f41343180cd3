// serl sweep under mpirun or srun: rank 0 holds the queue and runs too; the other ranks ask
// it for work, one run at a time, and report each result.
#include <mpi.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <sstream>
#include <thread>

#include "serl/base/sanitizers.h"
#include "serl/experiments/sweep.h"
#include "sweep_scheduler.h"

namespace serl {
namespace {

// A rank runs one run at a time; launchers start one rank per core, so each run gets one.
constexpr int kThreadsPerRank = 1;

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

constexpr int kRoot = 0;
constexpr int kReportTag = 1;  // worker → root: "index,exit_code,wall_s,host" (index −1: none)
constexpr int kAssignTag = 2;  // root → worker: a run's index in the sweep, −1: stop
constexpr int kMaxReport = 512;

struct Report {
  int index{-1};
  int exit_code{0};
  double wall_s{0.0};
  std::string host;
};

std::string ReportText(const Report& r) {
  std::ostringstream text;
  text << r.index << "," << r.exit_code << "," << r.wall_s << "," << r.host;
  return text.str();
}

Report ParseReport(const std::string& text) {
  Report r;
  std::istringstream in(text);
  char comma = 0;
  in >> r.index >> comma >> r.exit_code >> comma >> r.wall_s >> comma;
  std::getline(in, r.host);
  return r;
}

// Runs `run` as a child and waits for it.
Report RunToEnd(const SweepRun& run, int index, const std::string& binary, const fs::path& out,
                const std::string& host) {
  std::ostringstream quiet;
  const auto start = Clock::now();
  const int pid = StartRun(run, binary, out, kThreadsPerRank, quiet);
  int status = 0;
  waitpid(pid, &status, 0);
  return {index, ExitCode(status), std::chrono::duration<double>(Clock::now() - start).count(),
          host};
}

int Worker(const std::vector<SweepRun>& runs, const fs::path& out, const std::string& binary) {
  Report report;
  report.host = HostName();
  for (;;) {
    const std::string text = ReportText(report);
    MPI_Send(text.data(), static_cast<int>(text.size()), MPI_CHAR, kRoot, kReportTag,
             MPI_COMM_WORLD);
    int index = -1;
    MPI_Recv(&index, 1, MPI_INT, kRoot, kAssignTag, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    if (index < 0 || index >= static_cast<int>(runs.size())) return 0;
    report = RunToEnd(runs[index], index, binary, out, report.host);
  }
}

int Root(const std::vector<SweepRun>& runs, const fs::path& out, const std::string& binary,
         int ranks, std::ostream& progress) {
  const std::vector<const SweepRun*> queue = PendingRuns(runs, out, progress);
  const std::string host = HostName();
  auto index_of = [&](const SweepRun* run) { return static_cast<int>(run - runs.data()); };
  std::size_t next = 0;
  int failures = 0, finished = 0, workers = ranks - 1;
  auto record = [&](const Report& r, int rank) {
    ++finished;
    failures += r.exit_code != 0;
    RecordRun(out, {runs[r.index].dir.filename().string(), r.exit_code, r.wall_s, rank, r.host},
              finished, queue.size(), progress);
  };
  int own_pid = -1, own_index = -1;
  Clock::time_point own_start;
  while (next < queue.size() || own_pid > 0 || workers > 0) {
    bool busy = false;
    if (own_pid < 0 && next < queue.size()) {
      own_index = index_of(queue[next++]);
      own_start = Clock::now();
      std::ostringstream quiet;
      own_pid = StartRun(runs[own_index], binary, out, kThreadsPerRank, quiet);
      progress << "rank 0 (" << host << "): " << quiet.str() << std::flush;
      busy = true;
    }
    int waiting = 0;
    MPI_Status status;
    MPI_Iprobe(MPI_ANY_SOURCE, kReportTag, MPI_COMM_WORLD, &waiting, &status);
    if (waiting) {
      int length = 0;
      MPI_Get_count(&status, MPI_CHAR, &length);
      std::string text(std::min(length, kMaxReport), '\0');
      MPI_Recv(text.data(), static_cast<int>(text.size()), MPI_CHAR, status.MPI_SOURCE, kReportTag,
               MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      const Report report = ParseReport(text);
      if (report.index >= 0 && report.index < static_cast<int>(runs.size()))
        record(report, status.MPI_SOURCE);
      int assign = -1;
      if (next < queue.size()) {
        assign = index_of(queue[next++]);
        progress << "rank " << status.MPI_SOURCE << " (" << report.host << "): start "
                 << runs[assign].dir.filename().string() << "\n"
                 << std::flush;
      } else {
        --workers;
      }
      MPI_Send(&assign, 1, MPI_INT, status.MPI_SOURCE, kAssignTag, MPI_COMM_WORLD);
      busy = true;
    }
    if (own_pid > 0) {
      int wait_status = 0;
      if (waitpid(own_pid, &wait_status, WNOHANG) == own_pid) {
        const double wall = std::chrono::duration<double>(Clock::now() - own_start).count();
        record({own_index, ExitCode(wait_status), wall, host}, kRoot);
        own_pid = -1;
        busy = true;
      }
    }
    if (!busy) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return failures;
}

}  // namespace

bool StartedByMpiLauncher() {
  for (const char* variable : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK", "PMI_SIZE"})
    if (std::getenv(variable) != nullptr) return true;
  return false;
}

int RunSweepMpi(const std::vector<SweepRun>& runs, const fs::path& out,
                const std::string& serl_binary, std::ostream& progress, bool* is_root) {
  // OpenMPI allocates, in MPI_Init and in threads of its own, memory it never frees, and
  // unloads its components before exit: a rank's leak check runs before MPI starts. The
  // scheduling code is shared with the single-process sweep and checked there; every run is a
  // process of its own, checked on its own.
  CheckLeaksNowNotAtExit();
  MPI_Init(nullptr, nullptr);
  int rank = 0, ranks = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &ranks);
  *is_root = rank == kRoot;
  int failures = 0;
  try {
    if (rank == kRoot) {
      progress << "serl sweep under MPI: " << ranks << " rank(s), one run each at a time\n";
      failures = Root(runs, out, serl_binary, ranks, progress);
    } else {
      failures = Worker(runs, out, serl_binary);
    }
  } catch (const std::exception& e) {
    // A rank that cannot go on would leave the others waiting for it: stop them all.
    progress << "serl sweep: rank " << rank << ": " << e.what() << "\n" << std::flush;
    MPI_Abort(MPI_COMM_WORLD, 2);
  }
  MPI_Finalize();
  return failures;
}

}  // namespace serl
