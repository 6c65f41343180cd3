#include "serl/figures/comparison_figures.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "serl/evaluation/statistics.h"
#include "serl/figures/gnuplot.h"
#include "serl/io/atomic_file.h"

namespace serl {

namespace fs = std::filesystem;

namespace {

// "value P(X > value)" lines; values floored at 1e-4 for the log axis.
std::string CcdfData(const std::vector<double>& values) {
  const Ccdf ccdf = EmpiricalCcdf(values);
  std::ostringstream out;
  for (std::size_t k = 0; k < ccdf.value.size(); ++k)
    out << std::max(ccdf.value[k], 1e-4) << " " << ccdf.exceedance[k] << "\n";
  return out.str();
}

}  // namespace

std::string ComparisonFigures(const std::vector<ComparisonRow>& rows,
                              const std::vector<std::string>& names,
                              const std::vector<std::string>& scenarios,
                              const std::vector<Pose2>& goals, int plot_goals,
                              const fs::path& out) {
  const fs::path data = out / "data";
  fs::create_directories(data);
  std::ostringstream gp;
  gp << "set terminal pngcairo size 1200,800 font ',11' noenhanced\nset grid\n";
  // CCDFs of the first scenario's final errors, tolerance lines at 0.05.
  gp << "set output " << GnuplotQuoted((out / "ccdf.png").string()) << "\n"
     << "set multiplot layout 1,2 title 'final errors, " << scenarios[0]
     << " (CCDF; dashed: tolerance)'\nset logscale x\nset yrange [0:1]\n"
     << "set arrow 1 from 0.05, graph 0 to 0.05, graph 1 nohead dt 2 lw 2\n";
  for (int panel = 0; panel < 2; ++panel) {
    gp << "set xlabel '"
       << (panel == 0 ? "final linear distance (m)" : "final angular distance (rad)")
       << "'\nset ylabel 'P(X > x)'\nplot ";
    for (std::size_t c = 0; c < names.size(); ++c) {
      const ComparisonRow& r = rows[c * scenarios.size()];
      const std::string file =
          (data / (names[c] + (panel == 0 ? "_lin.dat" : "_ang.dat"))).string();
      WriteFileAtomically(file, CcdfData(panel == 0 ? r.final_lin_m : r.final_ang_rad));
      gp << (c ? ", " : "") << GnuplotQuoted(file) << " using 1:2 with steps lw 2 title "
         << GnuplotQuoted(names[c]);
    }
    gp << "\n";
  }
  gp << "unset multiplot\nunset logscale x\nunset arrow 1\nset yrange [*:*]\n";
  // Trajectories of the first goals, first scenario.
  const int shown = std::min<int>(plot_goals, static_cast<int>(goals.size()));
  gp << "set output " << GnuplotQuoted((out / "trajectories.png").string()) << "\n"
     << "set multiplot layout " << (shown + 2) / 3 << ",3 title 'paths to the same goals, "
     << scenarios[0]
     << " (goal: point and heading)'\nset size ratio -1\nunset xlabel\nunset ylabel\n";
  for (int g = 0; g < shown; ++g) {
    gp << "set title 'goal " << g << "'\nplot ";
    for (std::size_t c = 0; c < names.size(); ++c) {
      const std::string file = (data / (names[c] + "_path" + std::to_string(g) + ".dat")).string();
      std::ostringstream path;
      for (const Pose2& p : rows[c * scenarios.size()].trajectories[g])
        path << p.x_m << " " << p.y_m << "\n";
      WriteFileAtomically(file, path.str());
      gp << GnuplotQuoted(file) << " using 1:2 with lines lw 2 title " << GnuplotQuoted(names[c])
         << ", ";
    }
    const Pose2& goal = goals[g];
    gp << "'-' using 1:2:3:4 with vectors lw 2 lc rgb 'black' title 'goal'\n"
       << goal.x_m << " " << goal.y_m << " " << 0.3 * std::cos(goal.theta_rad) << " "
       << 0.3 * std::sin(goal.theta_rad) << "\ne\n";
  }
  gp << "unset multiplot\nset size noratio\nunset title\n";
  // Success per scenario, one bar per controller.
  const std::string bars = (data / "success.dat").string();
  std::ostringstream table;
  table << "scenario";
  for (const std::string& n : names) table << " " << n;
  table << "\n";
  for (std::size_t s = 0; s < scenarios.size(); ++s) {
    table << scenarios[s];
    for (std::size_t c = 0; c < names.size(); ++c)
      table << " " << 100.0 * rows[c * scenarios.size() + s].success_rate;
    table << "\n";
  }
  WriteFileAtomically(bars, table.str());
  gp << "set output " << GnuplotQuoted((out / "success.png").string()) << "\n"
     << "set title 'success per scenario (%)'\nset style data histograms\n"
     << "set style histogram clustered gap 1\nset style fill solid 0.8 border -1\n"
     << "set yrange [0:105]\nset key outside right\nplot ";
  for (std::size_t c = 0; c < names.size(); ++c) {
    gp << (c ? ", " : "") << GnuplotQuoted(bars) << " using " << c + 2 << (c == 0 ? ":xtic(1)" : "")
       << " title " << GnuplotQuoted(names[c]);
  }
  gp << "\n";
  return gp.str();
}

}  // namespace serl
