#include "serl/figures/run_figures.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <sstream>

#include "serl/figures/gnuplot.h"
#include "serl/io/atomic_file.h"
#include "serl/io/csv_table.h"

namespace serl {

namespace fs = std::filesystem;

MovingAverages TrainingCurve(const fs::path& run, int window) {
  const CsvTable t = CsvTable::Read((run / "episodes.csv").string());
  MovingAverages curve;
  std::deque<double> success, returns;
  double sum_s = 0, sum_r = 0;
  for (std::size_t k = 0; k < t.rows(); ++k) {
    success.push_back(t.Text(k, "label") == "S" ? 100.0 : 0.0);
    returns.push_back(t.Number(k, "return"));
    sum_s += success.back();
    sum_r += returns.back();
    if (static_cast<int>(success.size()) > window) {
      sum_s -= success.front();
      sum_r -= returns.front();
      success.pop_front();
      returns.pop_front();
    }
    curve.episode.push_back(t.Number(k, "episode"));
    curve.env_steps.push_back(t.Number(k, "env_steps"));
    curve.success.push_back(sum_s / success.size());
    curve.ret.push_back(sum_r / returns.size());
  }
  return curve;
}

std::string EvaluationsFigure(const std::vector<std::pair<std::string, fs::path>>& runs,
                              const fs::path& data, const std::string& png) {
  std::ostringstream points, ytics;
  for (std::size_t r = 0; r < runs.size(); ++r) {
    const CsvTable t = CsvTable::Read((runs[r].second / "evaluations.csv").string());
    for (std::size_t k = 0; k < t.rows(); ++k) {
      const std::string& o = t.Text(k, "outcome");
      points << t.Text(k, "episode") << " " << r << " "
             << (o == "S"   ? 0
                 : o == "F" ? 1
                            : 2)
             << "\n";
    }
    ytics << (r ? ", " : "") << GnuplotQuoted(runs[r].first) << " " << r;
  }
  const std::string file = (data / "evaluations.dat").string();
  WriteFileAtomically(file, points.str() + "\n");
  std::ostringstream gp;
  gp << "set output " << GnuplotQuoted(png) << "\n"
     << "set title 'Evaluations (Fig. 4a)'\nset xlabel 'episode'\nset ylabel ''\n"
     << "set ytics (" << ytics.str() << ")\nset yrange [-0.5:" << runs.size() - 0.5 << "]\n"
     << "set palette defined (0 '#2ca02c', 1 '#ff7f0e', 2 '#d62728')\nset cbrange [0:2]\n"
     << "unset colorbox\n"
     << "plot " << GnuplotQuoted(file) << " using 1:2:3 with points pt 7 ps 1.5 palette notitle, "
     << "NaN with points pt 7 lc rgb '#2ca02c' title 'passed', "
     << "NaN with points pt 7 lc rgb '#ff7f0e' title 'failed', "
     << "NaN with points pt 7 lc rgb '#d62728' title 'aborted (SF)'\n"
     << "unset ytics\nset ytics\nset yrange [*:*]\nunset title\n";
  return gp.str();
}

namespace {

std::string Name(const fs::path& run) { return run.filename().string(); }

// "episode success return env_steps" lines of the run's moving averages.
std::string LearningCurveData(const fs::path& run, int window) {
  const MovingAverages curve = TrainingCurve(run, window);
  std::ostringstream out;
  for (std::size_t k = 0; k < curve.episode.size(); ++k)
    out << curve.episode[k] << " " << curve.success[k] << " " << curve.ret[k] << " "
        << curve.env_steps[k] << "\n";
  return out.str();
}

// The terminal every page but the taller ones uses.
constexpr char kTerminal[] = "set terminal pngcairo size 1200,800 font ',11' noenhanced\n";

// Learning curve: success and return against episodes, success against environment steps,
// one line per run.
std::string LearningCurveFigure(const std::vector<fs::path>& dirs, const fs::path& data,
                                const std::string& png, int window) {
  std::ostringstream success, returns, by_steps;
  for (std::size_t r = 0; r < dirs.size(); ++r) {
    const std::string file = (data / (Name(dirs[r]) + "_curve.dat")).string();
    WriteFileAtomically(file, LearningCurveData(dirs[r], window));
    success << (r ? ", " : "plot ") << GnuplotQuoted(file) << " using 1:2 with lines lw 2 title "
            << GnuplotQuoted(Name(dirs[r]));
    returns << (r ? ", " : "plot ") << GnuplotQuoted(file) << " using 1:3 with lines lw 2 title "
            << GnuplotQuoted(Name(dirs[r]));
    by_steps << (r ? ", " : "plot ") << GnuplotQuoted(file)
             << " using ($4/1000):2 with lines lw 2 title " << GnuplotQuoted(Name(dirs[r]));
  }
  std::ostringstream gp;
  gp << "set terminal pngcairo size 1200,1100 font ',11' noenhanced\n"
     << "set output " << GnuplotQuoted(png) << "\n"
     << "set multiplot layout 3,1 title 'Training (moving average over " << window
     << " episodes)'\n"
     << "set ylabel 'success (%)'\nset yrange [0:100]\nset xlabel 'episode'\n"
     << success.str() << "\n"
     << "set ylabel 'return'\nset yrange [*:*]\n"
     << returns.str() << "\n"
     << "set ylabel 'success (%)'\nset yrange [0:100]\n"
     << "set xlabel 'environment steps (thousands; 1000 steps = 50 s of robot time)'\n"
     << by_steps.str() << "\nunset multiplot\nunset xlabel\nset yrange [*:*]\n"
     << kTerminal;
  return gp.str();
}

// Fig. 4b: test success of every saved model; nothing for runs without tests.csv.
std::string TestSuccessFigure(const std::vector<fs::path>& dirs, const fs::path& data,
                              const std::string& png) {
  std::ostringstream plot;
  for (std::size_t r = 0; r < dirs.size(); ++r) {
    const fs::path tests = fs::path(dirs[r]) / "tests.csv";
    if (!fs::exists(tests)) continue;
    const CsvTable t = CsvTable::Read(tests.string());
    std::ostringstream rows;
    for (std::size_t k = 0; k < t.rows(); ++k)
      rows << t.Text(k, "episode") << " " << 100 * t.Number(k, "success_rate") << "\n";
    const std::string file = (data / (Name(dirs[r]) + "_tests.dat")).string();
    WriteFileAtomically(file, rows.str());
    plot << (plot.tellp() > 0 ? ", " : "plot ") << GnuplotQuoted(file)
         << " using 1:2 with linespoints pt 7 lw 2 title " << GnuplotQuoted(Name(dirs[r]));
  }
  if (plot.tellp() == 0) return "";
  std::ostringstream gp;
  gp << "set output " << GnuplotQuoted(png) << "\n"
     << "set title 'Test success of the saved models (Fig. 4b)'\nset xlabel 'episode'\n"
     << "set ylabel 'test200 success (%)'\nset yrange [0:100]\n"
     << plot.str() << "\nset yrange [*:*]\nunset title\n";
  return gp.str();
}

// Fig. 5: CCDFs of the best models' final distances over the tolerances.
std::string CcdfFigure(const std::vector<fs::path>& dirs, const fs::path& data,
                       const std::string& png) {
  std::ostringstream lin, ang;
  for (std::size_t r = 0; r < dirs.size(); ++r) {
    const fs::path ccdf = fs::path(dirs[r]) / "test" / "best_ccdf.csv";
    if (!fs::exists(ccdf)) continue;
    const CsvTable t = CsvTable::Read(ccdf.string());
    std::ostringstream rows;
    for (std::size_t k = 0; k < t.rows(); ++k)
      rows << std::max(1e-3, t.Number(k, "lin_over_tol")) << " " << t.Number(k, "ccdf_lin") << " "
           << std::max(1e-3, t.Number(k, "ang_over_tol")) << " " << t.Number(k, "ccdf_ang") << "\n";
    const std::string file = (data / (Name(dirs[r]) + "_ccdf.dat")).string();
    WriteFileAtomically(file, rows.str());
    lin << ", " << GnuplotQuoted(file) << " using 1:2 with steps lw 2 title "
        << GnuplotQuoted(Name(dirs[r]));
    ang << ", " << GnuplotQuoted(file) << " using 3:4 with steps lw 2 title "
        << GnuplotQuoted(Name(dirs[r]));
  }
  if (lin.tellp() == 0) return "";
  std::ostringstream gp;
  gp << "set output " << GnuplotQuoted(png) << "\n"
     << "set multiplot layout 1,2 title 'CCDF of the final distances of the best models "
        "(Fig. 5)'\nset logscale x\nset xrange [1e-3:*]\nset yrange [0:1]\n"
     << "set arrow 1 from 1, graph 0 to 1, graph 1 nohead dt 2 lw 2 lc rgb 'black'\n"
     << "set xlabel 'final linear distance / tolerance'\nset ylabel 'P(X > x)'\n"
     << "plot NaN notitle" << lin.str() << "\n"
     << "set xlabel 'final angular distance / tolerance'\n"
     << "plot NaN notitle" << ang.str() << "\n"
     << "unset multiplot\nunset logscale x\nunset arrow 1\nset xrange [*:*]\nset yrange "
        "[*:*]\n";
  return gp.str();
}

// The run's best model on its first 16 test goals: paths, heading arrows every second, the
// goals in red; nothing for a run not tested yet.
std::string TrajectoriesFigure(const fs::path& run, const fs::path& data, const std::string& png) {
  const fs::path traj = run / "test" / "best_trajectories.csv";
  const fs::path goals = run / "test" / "best.csv";
  if (!fs::exists(traj) || !fs::exists(goals)) return "";
  const CsvTable t = CsvTable::Read(traj.string());
  const CsvTable g = CsvTable::Read(goals.string());
  std::ostringstream gp;
  gp << "set output " << GnuplotQuoted(png) << "\n"
     << "set terminal pngcairo size 1600,1600 font ',9' noenhanced\n"
     << "set multiplot layout 4,4 title "
     << GnuplotQuoted(Name(run) +
                      ": best model, test goals 0-15 (path, heading every 1 s, goal in red)")
     << "\n"
     << "set size ratio -1\nunset key\nunset xlabel\nunset ylabel\n";
  for (int goal = 0; goal < 16 && goal < static_cast<int>(g.rows()); ++goal) {
    std::ostringstream path, arrows;
    for (std::size_t k = 0; k < t.rows(); ++k) {
      if (std::stoi(t.Text(k, "goal")) != goal) continue;
      const double x = t.Number(k, "x"), y = t.Number(k, "y"), th = t.Number(k, "theta");
      path << x << " " << y << "\n";
      if (std::stoi(t.Text(k, "step")) % 20 == 0)
        arrows << x << " " << y << " " << 0.25 * std::cos(th) << " " << 0.25 * std::sin(th) << "\n";
    }
    const double gx = g.Number(goal, "goal_x"), gy = g.Number(goal, "goal_y"),
                 gth = g.Number(goal, "goal_theta");
    const std::string stem = (data / ("traj_" + std::to_string(goal))).string();
    WriteFileAtomically(stem + "_path.dat", path.str());
    WriteFileAtomically(stem + "_arrows.dat", arrows.str());
    gp << "set title 'goal " << goal << ": " << g.Text(goal, "label") << "'\n"
       << "set arrow 2 from " << gx << "," << gy << " rto " << 0.4 * std::cos(gth) << ","
       << 0.4 * std::sin(gth) << " lw 3 lc rgb '#d62728'\n"
       << "plot " << GnuplotQuoted(stem + "_path.dat")
       << " using 1:2 with lines lw 2 lc rgb '#1f77b4', " << GnuplotQuoted(stem + "_arrows.dat")
       << " using 1:2:3:4 with vectors lc rgb '#444444', "
       << "'-' using 1:2 with points pt 7 ps 1.5 lc rgb '#d62728'\n"
       << gx << " " << gy << "\ne\n";
  }
  gp << "unset multiplot\nunset arrow 2\n";
  return gp.str();
}

}  // namespace

void RenderRunFigures(const std::vector<fs::path>& dirs, const std::string& out, int window) {
  fs::create_directories(out);
  const fs::path data = fs::path(out) / "data";
  fs::create_directories(data);
  std::vector<std::pair<std::string, fs::path>> named;
  for (const fs::path& dir : dirs) named.emplace_back(Name(dir), dir);
  const std::string gp = std::string(kTerminal) + "set grid\nset key outside right\n" +
                         LearningCurveFigure(dirs, data, out + "/learning_curve.png", window) +
                         EvaluationsFigure(named, data, out + "/fig4a_evaluations.png") +
                         TestSuccessFigure(dirs, data, out + "/fig4b_test_success.png") +
                         CcdfFigure(dirs, data, out + "/fig5_ccdf.png") +
                         TrajectoriesFigure(dirs[0], data, out + "/trajectories.png");
  RenderWithGnuplot((fs::path(out) / "figures.gp").string(), gp, out + "/gnuplot.log");
}

}  // namespace serl
