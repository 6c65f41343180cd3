// serl sweep: many training runs (presets x seeds x robots) from one sweep file.
#include <filesystem>
#include <iostream>

#include "serl/cli/cli_options.h"
#include "serl/experiments/sweep.h"
#include "serl/io/atomic_file.h"

namespace serl {
namespace {

namespace po = boost::program_options;
namespace fs = std::filesystem;

constexpr char kUsage[] =
    "usage: serl sweep FILE.yaml --out DIR [--jobs N]\n"
    "       mpirun -np K serl sweep FILE.yaml --out DIR     (or srun -n K serl sweep ...)\n"
    "Runs every (group, seed) of the sweep file as its own `serl train` process into\n"
    "DIR/<group>_s<seed>: N at a time here, or under an MPI launcher one per rank from a queue\n"
    "that rank 0 holds (DIR must be shared by the machines; as root, OpenMPI's mpirun needs\n"
    "--allow-run-as-root, and --oversubscribe for more ranks than cores). Completed runs are\n"
    "skipped and started ones resumed, so a killed sweep continues. Progress and DIR/sweep.csv\n"
    "(exit code, wall time, rank, host of every run), then DIR/table.txt, printed too: per\n"
    "group, mean +- std and the 95% bootstrap interval over seeds of episodes to the first\n"
    "pass, to 95% test success, the best test success and the wall time.";

}  // namespace

int RunSweep(const CommandArgs& args) {
  return RunGuarded("sweep", [&] {
    std::string file, out;
    int jobs = 1;
    po::options_description options("options");
    options.add_options()("file", po::value(&file)->required(), "sweep file (positional)")(
        "out", po::value(&out)->required(), "sweep directory")(
        "jobs", po::value(&jobs)->default_value(1), "runs at a time");
    po::positional_options_description positional;
    positional.add("file", 1);
    po::variables_map values;
    if (!ParseCommandLine(args, options, kUsage, &values, &positional)) return 0;
    if (jobs < 1) throw ConfigError("--jobs: expected a positive number");
    const bool mpi = StartedByMpiLauncher();
    if (mpi && !values["jobs"].defaulted())
      throw ConfigError("--jobs: under MPI every rank runs one run at a time; start more ranks");
    const std::vector<SweepRun> runs = LoadSweepFile(file, out);
    const std::string binary = fs::read_symlink("/proc/self/exe").string();
    bool is_root = true;
    const int failures = mpi ? RunSweepMpi(runs, out, binary, std::cout, &is_root)
                             : RunSweepLocally(runs, out, binary, jobs, std::cout);
    if (!is_root) return 0;  // rank 0 reports for all
    const std::string table = SweepTable(runs, out);
    WriteFileAtomically((fs::path(out) / "table.txt").string(), table);
    std::cout << "\n" << table;
    if (failures > 0) std::cout << failures << " run(s) failed: see " << out << "/logs/\n";
    return failures > 0 ? 1 : 0;
  });
}

}  // namespace serl
