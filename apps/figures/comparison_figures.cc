#include "serl/figures/comparison_figures.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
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

// The chassis outline at `pose` as a closed polyline, for "with lines".
std::string Footprint(const Pose2& pose, const RobotParams& robot) {
  const double hl = robot.chassis.length_m / 2, hw = robot.chassis.width_m / 2;
  const double corners[5][2] = {{hl, hw}, {-hl, hw}, {-hl, -hw}, {hl, -hw}, {hl, hw}};
  std::ostringstream out;
  const double c = std::cos(pose.theta_rad), s = std::sin(pose.theta_rad);
  for (const auto& k : corners)
    out << pose.x_m + c * k[0] - s * k[1] << " " << pose.y_m + s * k[0] + c * k[1] << "\n";
  return out.str();
}

// Paths to the first goals (first scenario), one panel per goal on equal square axes that hold
// every path, the footprint at the start and at the goal; heading arrows of one length (a
// half the chassis length, at least 0.15 m) at the goal and every second along the paths.
std::string TrajectoryPage(const std::vector<ComparisonRow>& rows,
                           const std::vector<std::string>& names,
                           const std::vector<std::string>& scenarios,
                           const std::vector<Pose2>& goals, int plot_goals,
                           const RobotParams& robot, const fs::path& out) {
  const fs::path data = out / "data";
  const int shown = std::min<int>(plot_goals, static_cast<int>(goals.size()));
  const int columns = std::min(shown, 3), lines = (shown + columns - 1) / columns;
  const double arrow = std::max(0.15, 0.5 * robot.chassis.length_m);
  const double reach = 0.5 * std::hypot(robot.chassis.length_m, robot.chassis.width_m) + arrow;
  static const char* kColours[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e",
                                   "#8c564b", "#e377c2", "#17becf", "#bcbd22", "#7f7f7f"};
  std::ostringstream gp;
  gp << "set terminal pngcairo size " << 520 * columns << "," << 520 * lines + 60
     << " font ',10' noenhanced\nset output " << GnuplotQuoted((out / "trajectories.png").string())
     << "\nset multiplot layout " << lines << "," << columns << " title 'paths to the same goals, "
     << scenarios[0] << " (robot outline at start and goal, heading arrows every 1 s)'\n"
     << "set size ratio -1\nset key box opaque\nset xlabel 'x (m)'\nset ylabel 'y (m)'\n";
  for (int g = 0; g < shown; ++g) {
    const Pose2& goal = goals[g];
    double lo_x = std::min(0.0, goal.x_m), hi_x = std::max(0.0, goal.x_m);
    double lo_y = std::min(0.0, goal.y_m), hi_y = std::max(0.0, goal.y_m);
    const std::string stem = (data / ("goal" + std::to_string(g))).string();
    std::ostringstream plot;
    for (std::size_t c = 0; c < names.size(); ++c) {
      std::ostringstream path, arrows;
      const std::vector<Pose2>& trajectory = rows[c * scenarios.size()].trajectories[g];
      for (std::size_t k = 0; k < trajectory.size(); ++k) {
        const Pose2& p = trajectory[k];
        lo_x = std::min(lo_x, p.x_m), hi_x = std::max(hi_x, p.x_m);
        lo_y = std::min(lo_y, p.y_m), hi_y = std::max(hi_y, p.y_m);
        path << p.x_m << " " << p.y_m << "\n";
        if (k > 0 && k % 20 == 0)  // every second at 20 Hz
          arrows << p.x_m << " " << p.y_m << " " << arrow * std::cos(p.theta_rad) << " "
                 << arrow * std::sin(p.theta_rad) << "\n";
      }
      const std::string colour = kColours[c % std::size(kColours)];
      const std::string file = stem + "_" + names[c];
      WriteFileAtomically(file + "_path.dat", path.str());
      WriteFileAtomically(file + "_arrows.dat", arrows.str() + "\n");
      plot << GnuplotQuoted(file + "_path.dat") << " using 1:2 with lines lw 2 lc rgb '" << colour
           << "' title " << GnuplotQuoted(names[c]) << ", " << GnuplotQuoted(file + "_arrows.dat")
           << " using 1:2:3:4 with vectors lw 1.5 lc rgb '" << colour << "' notitle, ";
    }
    WriteFileAtomically(stem + "_start.dat", Footprint(Pose2{}, robot));
    WriteFileAtomically(stem + "_goal.dat", Footprint(goal, robot));
    // Square axes around everything, with the robot's size and an arrow to spare.
    const double span = std::max(hi_x - lo_x, hi_y - lo_y) + 2 * reach;
    const double cx = (lo_x + hi_x) / 2, cy = (lo_y + hi_y) / 2;
    const double tic = span > 6 ? 1.0 : (span > 3 ? 0.5 : (span > 1.5 ? 0.25 : 0.1));
    // The paths run from the start to the goal, along one diagonal of the square axes; the key
    // goes into a top corner of the other diagonal, where it hides none of them.
    gp << "set key top " << (goal.x_m * goal.y_m >= 0.0 ? "left" : "right") << "\n";
    gp << "set title 'goal " << g << " (" << std::fixed << std::setprecision(2) << goal.x_m << ", "
       << goal.y_m << ", " << goal.theta_rad << " rad)'\n"
       << std::defaultfloat << std::setprecision(6) << "set xrange [" << cx - span / 2 << ":"
       << cx + span / 2 << "]\nset yrange [" << cy - span / 2 << ":" << cy + span / 2
       << "]\nset xtics " << tic << "\nset ytics " << tic << "\nplot " << plot.str()
       << GnuplotQuoted(stem + "_start.dat") << " using 1:2 with lines lw 1.5 lc rgb 'gray40' "
       << "title 'start', " << GnuplotQuoted(stem + "_goal.dat")
       << " using 1:2 with lines lw 1.5 dt 2 lc rgb 'black' title 'goal', '-' using 1:2:3:4 "
          "with vectors lw 2.5 lc rgb 'black' notitle\n"
       << goal.x_m << " " << goal.y_m << " " << arrow * std::cos(goal.theta_rad) << " "
       << arrow * std::sin(goal.theta_rad) << "\ne\n";
  }
  gp << "unset multiplot\nset size noratio\nunset title\nset xrange [*:*]\nset yrange [*:*]\n"
     << "set xtics autofreq\nset ytics autofreq\nunset xlabel\nunset ylabel\n"
     << "set terminal pngcairo size 1200,800 font ',11' noenhanced\n";
  return gp.str();
}

}  // namespace

std::string ComparisonFigures(const std::vector<ComparisonRow>& rows,
                              const std::vector<std::string>& names,
                              const std::vector<std::string>& scenarios,
                              const std::vector<Pose2>& goals, int plot_goals,
                              const RobotParams& robot, const fs::path& out) {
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
  gp << TrajectoryPage(rows, names, scenarios, goals, plot_goals, robot, out);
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
