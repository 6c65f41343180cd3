// serl sweep: many training runs (presets x seeds x robots) from one sweep file.
#include <filesystem>
#include <iostream>

#include "serl/apps/atomic_file.h"
#include "serl/apps/cli_options.h"
#include "serl/apps/sweep.h"

namespace serl {
namespace {

namespace po = boost::program_options;
namespace fs = std::filesystem;

constexpr char kUsage[] =
    "usage: serl sweep FILE.yaml --out DIR [--jobs N]\n"
    "Runs every (group, seed) of the sweep file as its own `serl train` process, N at a time,\n"
    "into DIR/<group>_s<seed>; completed runs are skipped and started ones resumed, so a\n"
    "killed sweep continues. Then prints and writes DIR/table.txt: per group, mean +- std and\n"
    "the 95% bootstrap interval over seeds of episodes to the first pass, to 95% test success,\n"
    "the best test success and the wall time.";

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
    const std::vector<SweepRun> runs = LoadSweepFile(file, out);
    const std::string binary = fs::read_symlink("/proc/self/exe").string();
    const int failures = RunSweepLocally(runs, out, binary, jobs, std::cout);
    const std::string table = SweepTable(runs, out);
    WriteFileAtomically((fs::path(out) / "table.txt").string(), table);
    std::cout << "\n" << table;
    if (failures > 0) std::cout << failures << " run(s) failed: see " << out << "/logs/\n";
    return failures > 0 ? 1 : 0;
  });
}

}  // namespace serl
