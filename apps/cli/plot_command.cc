// serl plot: the paper's figures for one or several run directories, rendered by gnuplot.
#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "serl/cli/cli_options.h"
#include "serl/figures/run_figures.h"
#include "serl/figures/sweep_figures.h"
#include "serl/io/config_error.h"

namespace serl {
namespace {

namespace fs = std::filesystem;
namespace po = boost::program_options;

constexpr char kUsage[] =
    "usage: serl plot DIR... [--out DIR] [--window N]\n"
    "       serl plot SWEEP_DIR... [--out DIR] [--window N]\n"
    "Renders, from training run directories (several compare agents), as PNG:\n"
    "  learning_curve.png   success rate and return vs episode (moving average)\n"
    "  fig4a_evaluations.png  every evaluation per agent: passed, failed, aborted by an SF\n"
    "  fig4b_test_success.png test200 success of every saved model\n"
    "  fig5_ccdf.png        CCDFs of the best models' final distances, tolerance lines\n"
    "  trajectories.png     the first run's best model on 16 test goals\n"
    "From sweep directories (serl sweep's --out; runs <group>_s<seed>, seeds aggregated):\n"
    "  fig3_algorithms.png  training success and return of every algorithm without and with\n"
    "                       the tools (mean and min-max band over seeds)\n"
    "  fig4a_evaluations.png, fig4b_test_success.png (best model so far), fig5_ccdf.png\n"
    "                       (seeds pooled) across the TD3 groups\n"
    "Needs gnuplot (Debian package gnuplot-nox).";

}  // namespace

int RunPlot(const CommandArgs& args) {
  return RunGuarded("plot", [&] {
    std::vector<std::string> dirs;
    std::string out;
    int window = 50;
    po::options_description options("options");
    options.add_options()("runs", po::value(&dirs)->multitoken(), "run directories (positional)")(
        "out", po::value(&out), "figure directory (default DIR/figures for one run, figures/)")(
        "window", po::value(&window)->default_value(50), "moving-average window (episodes)");
    po::positional_options_description positional;
    positional.add("runs", -1);
    po::variables_map values;
    if (!ParseCommandLine(args, options, kUsage, &values, &positional)) return 0;
    if (dirs.empty()) throw ConfigError("no run directory given (see serl plot --help)");
    if (window < 1) throw ConfigError("--window: expected a positive number");
    // Every directory is checked before any figure directory is made.
    for (const std::string& dir : dirs) {
      if (!fs::is_directory(dir)) throw ConfigError(dir + ": no such run or sweep directory");
      if (!IsSweepDirectory(dir) && !fs::exists(fs::path(dir) / "episodes.csv"))
        throw ConfigError(dir + ": holds no run (episodes.csv) and no sweep (sweep.csv)");
    }
    const std::size_t sweeps = static_cast<std::size_t>(std::count_if(
        dirs.begin(), dirs.end(), [](const std::string& d) { return IsSweepDirectory(d); }));
    if (sweeps > 0 && sweeps < dirs.size())
      throw ConfigError(
          "give either run directories or sweep directories (with sweep.csv), not both");
    if (out.empty()) out = dirs.size() == 1 ? (fs::path(dirs[0]) / "figures").string() : "figures";
    if (sweeps > 0) {
      fs::create_directories(out);
      const std::vector<fs::path> sweep_dirs(dirs.begin(), dirs.end());
      std::string names;
      for (const std::string& f : RenderSweepFigures(FindSweepMembers(sweep_dirs), out, window))
        names += " " + f;
      std::printf("figures in %s/:%s\n", out.c_str(), names.c_str());
      return 0;
    }
    RenderRunFigures(std::vector<fs::path>(dirs.begin(), dirs.end()), out, window);
    std::printf(
        "figures in %s/: learning_curve.png fig4a_evaluations.png fig4b_test_success.png "
        "fig5_ccdf.png trajectories.png\n",
        out.c_str());
    return 0;
  });
}

}  // namespace serl
