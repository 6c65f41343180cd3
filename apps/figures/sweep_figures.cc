#include "serl/figures/sweep_figures.h"

#include <algorithm>
#include <cmath>
#include <regex>
#include <sstream>

#include "serl/figures/gnuplot.h"
#include "serl/figures/run_figures.h"
#include "serl/io/atomic_file.h"
#include "serl/io/config_error.h"
#include "serl/io/csv_table.h"
#include "serl/io/run_files.h"

namespace serl {
namespace {

namespace fs = std::filesystem;

// Series of several seeds on one x grid: mean, min and max at each x of all seeds' common
// range, as "x mean min max" lines.
std::string BandData(const std::vector<std::vector<std::pair<double, double>>>& seeds) {
  std::size_t n = seeds.empty() ? 0 : seeds[0].size();
  for (const auto& s : seeds) n = std::min(n, s.size());
  std::ostringstream out;
  for (std::size_t k = 0; k < n; ++k) {
    double sum = 0.0, lo = INFINITY, hi = -INFINITY;
    for (const auto& s : seeds) {
      sum += s[k].second;
      lo = std::min(lo, s[k].second);
      hi = std::max(hi, s[k].second);
    }
    out << seeds[0][k].first << " " << sum / seeds.size() << " " << lo << " " << hi << "\n";
  }
  return out.str();
}

// A band and its mean line, in colour `index`.
std::string BandPlot(const std::string& file, const std::string& title, int index) {
  std::ostringstream p;
  p << GnuplotQuoted(file) << " using 1:3:4 with filledcurves fs transparent solid 0.2 noborder"
    << " lc " << index + 1 << " notitle, " << GnuplotQuoted(file)
    << " using 1:2 with lines lw 2 lc " << index + 1 << " title " << GnuplotQuoted(title);
  return p.str();
}

struct Group {
  std::string name;
  std::vector<const SweepMember*> runs;
};

std::vector<Group> Groups(const std::vector<SweepMember>& members,
                          bool (*keep)(const SweepMember&)) {
  std::vector<Group> groups;
  for (const SweepMember& m : members) {
    if (!keep(m)) continue;
    if (groups.empty() || groups.back().name != m.group) groups.push_back({m.group, {}});
    groups.back().runs.push_back(&m);
  }
  return groups;
}

std::string Title(const Group& g) {
  return g.name + " (" + std::to_string(g.runs.size()) +
         (g.runs.size() == 1 ? " seed)" : " seeds)");
}

bool IsTd3(const SweepMember& m) { return m.config.algorithm == Algorithm::kTd3; }

// Fig. 3: moving averages of training success and return, per algorithm, without and with
// the tools; a panel per (quantity, tools).
std::string Fig3(const std::vector<SweepMember>& members, const fs::path& data, int window,
                 const std::string& png) {
  std::ostringstream gp;
  gp << "set output " << GnuplotQuoted(png) << "\n"
     << "set multiplot layout 2,2 title 'Training of the algorithms, moving average over " << window
     << " episodes, mean and min-max band over seeds (Fig. 3)'\n";
  bool any = false;
  for (int quantity = 0; quantity < 2; ++quantity) {
    for (int tools = 0; tools < 2; ++tools) {
      const std::vector<Group> groups = Groups(
          members, tools ? +[](const SweepMember& m) { return m.with_tools(); }
                         : +[](const SweepMember& m) { return m.without_tools(); });
      std::ostringstream plot;
      for (std::size_t g = 0; g < groups.size(); ++g) {
        std::vector<std::vector<std::pair<double, double>>> seeds;
        for (const SweepMember* run : groups[g].runs) {
          const MovingAverages curve = TrainingCurve(run->dir, window);
          std::vector<std::pair<double, double>> s;
          for (std::size_t k = 0; k < curve.episode.size(); ++k)
            s.emplace_back(curve.episode[k], quantity == 0 ? curve.success[k] : curve.ret[k]);
          seeds.push_back(std::move(s));
        }
        const std::string file =
            (data / (groups[g].name + (quantity == 0 ? "_success" : "_return") + "_band.dat"))
                .string();
        WriteFileAtomically(file, BandData(seeds));
        plot << (g ? ", " : "plot ") << BandPlot(file, Title(groups[g]), static_cast<int>(g));
        any = true;
      }
      gp << "set title '" << (tools ? "with DM + Episodic Noise (Fig. 3b)" : "without (Fig. 3a)")
         << "'\nset xlabel 'episode'\nset ylabel '"
         << (quantity == 0 ? "training success (%)" : "return") << "'\n"
         << (quantity == 0 ? "set yrange [0:100]\n" : "set yrange [*:*]\n")
         << (plot.tellp() > 0 ? plot.str()
                              : "set label 1 'no runs of this kind' at graph 0.5, graph 0.5 "
                                "center\nplot [0:1][0:1] NaN notitle\nunset label 1")
         << "\n";
    }
  }
  gp << "unset multiplot\nset yrange [*:*]\nunset title\n";
  return any ? gp.str() : "";
}

// A saved model's test success (%), and when it was saved: episode and environment steps.
struct TestedModel {
  double episode, env_steps, success;
};

std::vector<TestedModel> TestedModels(const SweepMember& run) {
  const fs::path tests = run.dir / "tests.csv";
  if (!fs::exists(tests)) return {};
  const CsvTable t = CsvTable::Read(tests.string());
  const MovingAverages curve = TrainingCurve(run.dir, 1);  // episode k's steps at index k − 1
  std::vector<TestedModel> models;
  for (std::size_t k = 0; k < t.rows(); ++k) {
    const double episode = t.Number(k, "episode");
    const auto index = static_cast<std::size_t>(std::max(1.0, episode)) - 1;
    const double steps = index < curve.env_steps.size() ? curve.env_steps[index] : 0.0;
    models.push_back({episode, steps, 100 * t.Number(k, "success_rate")});
  }
  return models;
}

// Fig. 4b over seeds: the test success of the best model saved up to each episode (left) and
// up to each number of environment steps (right; a seed that took fewer steps than the others
// keeps its best to the end of the axis: its run had ended).
std::string Fig4b(const std::vector<SweepMember>& members, const fs::path& data,
                  const std::string& png) {
  const std::vector<Group> groups = Groups(members, IsTd3);
  std::ostringstream by_episode, by_steps;
  for (std::size_t g = 0; g < groups.size(); ++g) {
    std::vector<std::vector<TestedModel>> tested;
    double last_steps = 0.0;  // the longest seed's steps
    for (const SweepMember* run : groups[g].runs) {
      std::vector<TestedModel> models = TestedModels(*run);
      if (models.empty()) continue;
      const MovingAverages curve = TrainingCurve(run->dir, 1);
      last_steps = std::max(last_steps, curve.env_steps.empty() ? 0.0 : curve.env_steps.back());
      tested.push_back(std::move(models));
    }
    if (tested.empty()) continue;
    auto best_until = [](const std::vector<TestedModel>& models, double TestedModel::*axis,
                         double x) {
      double best = 0.0;  // no model saved yet
      for (const TestedModel& m : models)
        if (m.*axis <= x) best = std::max(best, m.success);
      return best;
    };
    std::vector<std::vector<std::pair<double, double>>> episodes, steps;
    const int max_episodes = groups[g].runs.front()->config.episodes;
    for (const std::vector<TestedModel>& models : tested) {
      std::vector<std::pair<double, double>> e, s;
      for (int x = 0; x <= max_episodes; x += 10)
        e.emplace_back(x, best_until(models, &TestedModel::episode, x));
      for (int k = 0; k <= 100; ++k) {  // 101 points, the last exactly at the longest seed's end
        const double x = last_steps * k / 100.0;
        s.emplace_back(x / 1000.0, best_until(models, &TestedModel::env_steps, x));
      }
      episodes.push_back(std::move(e));
      steps.push_back(std::move(s));
    }
    const std::string name = groups[g].name;
    const std::string episode_file = (data / (name + "_best_test_band.dat")).string();
    const std::string steps_file = (data / (name + "_best_test_steps_band.dat")).string();
    WriteFileAtomically(episode_file, BandData(episodes));
    WriteFileAtomically(steps_file, BandData(steps));
    by_episode << (by_episode.tellp() > 0 ? ", " : "plot ")
               << BandPlot(episode_file, Title(groups[g]), static_cast<int>(g));
    by_steps << (by_steps.tellp() > 0 ? ", " : "plot ")
             << BandPlot(steps_file, Title(groups[g]), static_cast<int>(g));
  }
  if (by_episode.tellp() == 0) return "";
  return "set output " + GnuplotQuoted(png) +
         "\nset multiplot layout 1,2 title 'Test success of the best model saved so far, mean "
         "and min-max band over seeds (Fig. 4b)'\nset ylabel 'test200 success (%)'\n"
         "set yrange [0:100]\nset key below\nset xlabel 'episode'\n" +
         by_episode.str() +
         "\nset xlabel 'environment steps (thousands; 1000 steps = 50 s of robot time)'\n" +
         by_steps.str() + "\nunset multiplot\nset key outside right\nset yrange [*:*]\n";
}

// Fig. 5 over seeds: CCDFs of the best models' final distances, every seed's goals pooled.
std::string Fig5(const std::vector<SweepMember>& members, const fs::path& data,
                 const std::string& png) {
  const std::vector<Group> groups = Groups(members, IsTd3);
  std::ostringstream lin, ang;
  for (std::size_t g = 0; g < groups.size(); ++g) {
    std::vector<double> l, a;
    for (const SweepMember* run : groups[g].runs) {
      const fs::path ccdf = run->dir / "test" / "best_ccdf.csv";
      if (!fs::exists(ccdf)) continue;
      const CsvTable t = CsvTable::Read(ccdf.string());
      for (std::size_t k = 0; k < t.rows(); ++k) {
        l.push_back(t.Number(k, "lin_over_tol"));
        a.push_back(t.Number(k, "ang_over_tol"));
      }
    }
    if (l.empty()) continue;
    std::sort(l.begin(), l.end());
    std::sort(a.begin(), a.end());
    std::ostringstream rows;
    const double n = static_cast<double>(l.size());
    for (std::size_t k = 0; k < l.size(); ++k)
      rows << std::max(1e-3, l[k]) << " " << (n - k - 1) / n << " " << std::max(1e-3, a[k]) << " "
           << (n - k - 1) / n << "\n";
    const std::string file = (data / (groups[g].name + "_pooled_ccdf.dat")).string();
    WriteFileAtomically(file, rows.str());
    lin << ", " << GnuplotQuoted(file) << " using 1:2 with steps lw 2 lc " << g + 1 << " title "
        << GnuplotQuoted(Title(groups[g]));
    ang << ", " << GnuplotQuoted(file) << " using 3:4 with steps lw 2 lc " << g + 1 << " title "
        << GnuplotQuoted(Title(groups[g]));
  }
  if (lin.tellp() == 0) return "";
  return "set output " + GnuplotQuoted(png) +
         "\nset multiplot layout 1,2 title 'CCDF of the final distances of the best models, "
         "seeds pooled (Fig. 5)'\nset logscale x\nset xrange [1e-3:*]\nset yrange [0:1]\n"
         "set arrow 1 from 1, graph 0 to 1, graph 1 nohead dt 2 lw 2 lc rgb 'black'\n"
         "set xlabel 'final linear distance / tolerance'\nset ylabel 'P(X > x)'\n"
         "plot NaN notitle" +
         lin.str() + "\nset xlabel 'final angular distance / tolerance'\nplot NaN notitle" +
         ang.str() +
         "\nunset multiplot\nunset logscale x\nunset arrow 1\nset xrange [*:*]\nset yrange "
         "[*:*]\n";
}

}  // namespace

bool SweepMember::with_tools() const {
  return config.goals.difficulty_manager && config.noise.kind == NoiseKind::kEpisodic;
}
bool SweepMember::without_tools() const {
  return !config.goals.difficulty_manager && config.noise.kind != NoiseKind::kEpisodic;
}

bool IsSweepDirectory(const fs::path& dir) { return fs::exists(dir / "sweep.csv"); }

std::vector<SweepMember> FindSweepMembers(const std::vector<fs::path>& sweeps) {
  static const std::regex name_pattern("(.+)_s([0-9]+)");
  std::vector<SweepMember> members;
  for (const fs::path& sweep : sweeps) {
    std::vector<fs::path> dirs;
    for (const fs::directory_entry& e : fs::directory_iterator(sweep))
      if (e.is_directory() && fs::exists(e.path() / "episodes.csv")) dirs.push_back(e.path());
    std::sort(dirs.begin(), dirs.end());
    for (const fs::path& dir : dirs) {
      SweepMember m{dir, dir.filename().string(), 0, LoadRunConfig(dir.string())};
      std::smatch match;
      const std::string name = dir.filename().string();
      if (std::regex_match(name, match, name_pattern)) {
        m.group = match[1];
        m.seed = std::stoi(match[2]);
      }
      members.push_back(std::move(m));
    }
  }
  if (members.empty())
    throw ConfigError(sweeps.front().string() + ": no run directories (none holds episodes.csv)");
  // Group order: first seen; seeds ascending within a group.
  std::vector<std::string> order;
  for (const SweepMember& m : members)
    if (std::find(order.begin(), order.end(), m.group) == order.end()) order.push_back(m.group);
  std::stable_sort(members.begin(), members.end(), [&](const SweepMember& a, const SweepMember& b) {
    const auto ia = std::find(order.begin(), order.end(), a.group);
    const auto ib = std::find(order.begin(), order.end(), b.group);
    return ia != ib ? ia < ib : a.seed < b.seed;
  });
  return members;
}

std::vector<std::string> RenderSweepFigures(const std::vector<SweepMember>& members,
                                            const fs::path& out, int window) {
  const fs::path data = out / "data";
  fs::create_directories(data);
  std::string gp =
      "set terminal pngcairo size 1400,900 font ',11' noenhanced\nset grid\nset key outside "
      "right\n";
  std::vector<std::string> written;
  auto add = [&](const std::string& name, const std::string& script) {
    if (script.empty()) return;
    gp += script;
    written.push_back(name);
  };
  add("fig3_algorithms.png", Fig3(members, data, window, (out / "fig3_algorithms.png").string()));
  std::vector<std::pair<std::string, fs::path>> td3_runs;
  for (const SweepMember& m : members)
    if (IsTd3(m)) td3_runs.emplace_back(m.dir.filename().string(), m.dir);
  if (!td3_runs.empty())
    add("fig4a_evaluations.png",
        EvaluationsFigure(td3_runs, data, (out / "fig4a_evaluations.png").string()));
  add("fig4b_test_success.png", Fig4b(members, data, (out / "fig4b_test_success.png").string()));
  add("fig5_ccdf.png", Fig5(members, data, (out / "fig5_ccdf.png").string()));
  RenderWithGnuplot((out / "figures.gp").string(), gp, (out / "gnuplot.log").string());
  return written;
}

}  // namespace serl
