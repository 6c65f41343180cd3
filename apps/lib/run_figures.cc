#include "serl/apps/run_figures.h"

#include <deque>
#include <sstream>

#include "serl/apps/atomic_file.h"
#include "serl/apps/csv_table.h"
#include "serl/apps/gnuplot.h"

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

}  // namespace serl
