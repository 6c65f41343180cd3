#include "serl/figures/calibration_report.h"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "serl/figures/gnuplot.h"
#include "serl/io/config_error.h"

namespace serl {

CalibrationFit ParseCalibrationFit(const std::string& text) {
  CalibrationFit fit{false, false, false};
  std::istringstream in(text);
  std::string name;
  while (std::getline(in, name, ',')) {
    if (name == "radius") {
      fit.radius = true;
    } else if (name == "position") {
      fit.position = true;
    } else if (name == "steer_offset") {
      fit.steer_offset = true;
    } else {
      throw ConfigError(
          "--fit: expected a comma-separated list of radius, position, "
          "steer_offset, got '" +
          name + "'");
    }
  }
  if (!fit.radius && !fit.position && !fit.steer_offset)
    throw ConfigError("--fit: names no parameter");
  return fit;
}

std::string CalibrationReportText(const CalibrationReport& report, const std::string& robot_path,
                                  const std::vector<MotionLog>& logs, double fit_seconds) {
  std::ostringstream out;
  char line[256];
  out << "calibration of " << robot_path << " on " << logs.size() << " log(s):";
  for (const MotionLog& log : logs) {
    std::snprintf(line, sizeof line, " %s (%zu rows, %.1f s)", log.source.c_str(),
                  log.samples.size(), log.samples.back().t_s - log.samples.front().t_s);
    out << line;
  }
  std::snprintf(line, sizeof line,
                "\n%zu windows (%zu with all four wheels driving, %zu coasting wheel tracks); "
                "residual %s; fit in %.2f s\n\n",
                report.window_count, report.windows.size(), report.coasting_tracks.size(),
                std::string(ToString(report.residual)).c_str(), fit_seconds);
  out << line;
  std::snprintf(line, sizeof line, "%-26s %11s %11s %10s %6s\n", "parameter", "start", "calibrated",
                "± 1σ", "info");
  out << line;
  for (const CalibratedParameter& p : report.parameters) {
    if (!p.fitted) {
      std::snprintf(line, sizeof line, "%-26s %11.5f %11s\n", p.name.c_str(), p.start, "(kept)");
    } else {
      std::snprintf(line, sizeof line, "%-26s %11.5f %11.5f %10.5f %5.0f%%%s\n", p.name.c_str(),
                    p.start, p.calibrated, p.stddev, 100.0 * p.information,
                    p.excited ? "" : "  not excited");
    }
    out << line;
  }
  std::snprintf(line, sizeof line,
                "\nbody motion (K7) RMS per window of four driven wheels: position %.2f mm -> "
                "%.2f mm, heading %.2f mrad -> %.2f mrad\nthe logs determine %d of the %d fitted "
                "combinations (σ halved)\n",
                1e3 * report.before.position_m, 1e3 * report.after.position_m,
                1e3 * report.before.heading_rad, 1e3 * report.after.heading_rad,
                report.determined_combinations, report.fitted_combinations);
  out << line;
  if (!report.coasting_tracks.empty()) {
    std::snprintf(
        line, sizeof line,
        "coasting wheels' tracks (K9, coasting form): RMS %.2f mm -> %.2f mm per window\n",
        1e3 * report.coasting_before_m, 1e3 * report.coasting_after_m);
    out << line;
  }
  const char* verdict = report.explains_logs
                            ? "the model explains the logs"
                            : "the model does NOT explain the logs (warning below)";
  if (report.residual == CalibrationResidual::kCoast) {
    std::snprintf(line, sizeof line,
                  "fit quality: the logs' pose noise (%.2f mm per reading) explains %.2f mm per "
                  "coasting track (%.1fx allowed), a tyre's compliance %.2f mm (%.1f%% of the "
                  "tracks): %s\n",
                  1e3 * report.pose_noise.position_m, 1e3 * report.coasting_explained_m,
                  kUnexplainedFactor, 1e3 * report.coasting_compliance_m,
                  100.0 * kComplianceFraction, verdict);
  } else {
    std::snprintf(line, sizeof line,
                  "fit quality: the logs' pose noise (%.2f mm, %.2f mrad per reading) explains "
                  "%.2f mm, %.2f mrad per window: %s\n",
                  1e3 * report.pose_noise.position_m, 1e3 * report.pose_noise.heading_rad,
                  1e3 * report.explained.position_m, 1e3 * report.explained.heading_rad, verdict);
  }
  out << line;
  if (!report.global_summary.empty()) out << report.global_summary << "\n";
  out << report.solver_summary << "\n";
  for (const std::string& w : report.warnings) out << "warning: " << w << "\n";
  return out.str();
}

namespace {

// The plots' time axis: each log's times run on from where the one before ended, so that
// several logs sit side by side.
class PlotClock {
 public:
  double At(const std::string& source, double t_s) {
    if (source != source_) {
      offset_ = last_;
      source_ = source;
    }
    last_ = offset_ + t_s;
    return last_;
  }

 private:
  std::string source_;
  double offset_{0.0}, last_{0.0};
};

}  // namespace

std::string ResidualCsv(const CalibrationReport& report) {
  std::string text = "source,t_s,t_plot_s,before_m,before_rad,after_m,after_rad\n";
  PlotClock clock;
  char line[512];
  for (const WindowError& e : report.windows) {
    std::snprintf(line, sizeof line, "%s,%.4f,%.4f,%.6g,%.6g,%.6g,%.6g\n", e.source.c_str(), e.t_s,
                  clock.At(e.source, e.t_s), e.before_m, e.before_rad, e.after_m, e.after_rad);
    text += line;
  }
  return text;
}

namespace {

// The opening of the report's plots: a PNG of width × height from a CSV, with a grid.
std::string CsvPlotPreamble(const std::string& png_path, int width, int height) {
  return "set terminal pngcairo size " + std::to_string(width) + "," + std::to_string(height) +
         " font ',11' noenhanced\nset output " + GnuplotQuoted(png_path) +
         "\nset datafile separator ','\nset grid\n";
}

}  // namespace

std::string ResidualPlotScript(const std::string& csv_path, const std::string& png_path) {
  const std::string data = GnuplotQuoted(csv_path);
  std::ostringstream gp;
  gp << CsvPlotPreamble(png_path, 1200, 800) << "set key top right\n"
     << "set multiplot layout 2,1 title 'calibration residuals per window (eq. K7)'\n"
     << "set ylabel 'position error (mm)'\n"
     << "plot " << data << " using 3:($4*1000) every ::1 with impulses lw 2 lc rgb '#bbbbbb' "
     << "title 'before (start robot file)', " << data
     << " using 3:($6*1000) every ::1 with points pt 7 ps 0.6 lc rgb '#1f77b4' title 'after'\n"
     << "set ylabel 'heading error (mrad)'\nset xlabel 'time (s)'\n"
     << "plot " << data << " using 3:($5*1000) every ::1 with impulses lw 2 lc rgb '#bbbbbb' "
     << "title 'before (start robot file)', " << data
     << " using 3:($7*1000) every ::1 with points pt 7 ps 0.6 lc rgb '#d62728' title 'after'\n"
     << "unset multiplot\n";
  return gp.str();
}

std::string CoastingCsv(const CalibrationReport& report) {
  std::string text = "source,t_s,t_plot_s,wheel,before_m,after_m\n";
  PlotClock clock;
  char line[512];
  for (const CoastingTrackError& e : report.coasting_tracks) {
    std::snprintf(line, sizeof line, "%s,%.4f,%.4f,%s,%.6g,%.6g\n", e.source.c_str(), e.t_s,
                  clock.At(e.source, e.t_s), std::string(kWheelNames[e.wheel]).c_str(), e.before_m,
                  e.after_m);
    text += line;
  }
  return text;
}

std::string CoastingPlotScript(const std::string& csv_path, const std::string& png_path) {
  const std::string data = GnuplotQuoted(csv_path);
  std::ostringstream gp;
  gp << CsvPlotPreamble(png_path, 1200, 500) << "set key below horizontal\n"
     << "set title 'coasting wheels: error along the wheel per window (eq. K9, coasting form)'\n"
     << "set ylabel 'error along the wheel (mm)'\nset xlabel 'time (s)'\n"
     << "plot " << data << " using 3:($5*1000) every ::1 with impulses lw 2 lc rgb '#bbbbbb' "
     << "title 'before (start robot file)'";
  constexpr const char* kColours[kNumWheels] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728"};
  for (std::size_t i = 0; i < kNumWheels; ++i) {
    gp << ", " << data << " using 3:(strcol(4) eq '" << kWheelNames[i]
       << "' ? $6*1000 : 1/0) every ::1 with points pt 7 ps 0.6 lc rgb '" << kColours[i]
       << "' title 'after, " << kWheelNames[i] << "'";
  }
  gp << "\n";
  return gp.str();
}

std::string ValidationText(const MotionLog& held_out, const OdometryDrift& start,
                           const OdometryDrift& calibrated) {
  char text[700];
  auto ratio = [](double before, double after) { return after > 0.0 ? before / after : 0.0; };
  std::snprintf(
      text, sizeof text,
      "what calibration bought: odometry (K3, K5) open-loop over %s (held out, %.1f s)\n"
      "  final drift  %8.1f mm %7.1f mrad  (start file)  ->  %8.1f mm %7.1f mrad  (calibrated): "
      "%.1fx less\n"
      "  RMS drift    %8.1f mm %7.1f mrad  (start file)  ->  %8.1f mm %7.1f mrad  (calibrated): "
      "%.1fx less\n\n",
      held_out.source.c_str(), held_out.samples.back().t_s - held_out.samples.front().t_s,
      1e3 * start.final_m, 1e3 * start.final_rad, 1e3 * calibrated.final_m,
      1e3 * calibrated.final_rad, ratio(start.final_m, calibrated.final_m), 1e3 * start.rms_m,
      1e3 * start.rms_rad, 1e3 * calibrated.rms_m, 1e3 * calibrated.rms_rad,
      ratio(start.rms_m, calibrated.rms_m));
  return text;
}

std::string ValidationCsv(const MotionLog& held_out, const OdometryDrift& start,
                          const OdometryDrift& calibrated) {
  std::string text =
      "t_s,measured_x_m,measured_y_m,start_x_m,start_y_m,calibrated_x_m,"
      "calibrated_y_m\n";
  char line[256];
  for (std::size_t k = 0; k < held_out.samples.size(); ++k) {
    const Pose2& m = held_out.samples[k].pose;
    std::snprintf(line, sizeof line, "%.4f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f\n",
                  held_out.samples[k].t_s, m.x_m, m.y_m, start.path[k].x_m, start.path[k].y_m,
                  calibrated.path[k].x_m, calibrated.path[k].y_m);
    text += line;
  }
  return text;
}

std::string ValidationPlotScript(const std::string& csv_path, const std::string& png_path) {
  const std::string data = GnuplotQuoted(csv_path);
  std::ostringstream gp;
  gp << CsvPlotPreamble(png_path, 900, 900) << "set key top left\nset size ratio -1\n"
     << "set title 'odometry over the held-out log: measured, start file, calibrated'\n"
     << "set xlabel 'x (m)'\nset ylabel 'y (m)'\n"
     << "plot " << data << " using 2:3 every ::1 with lines lw 3 lc rgb '#222222' "
     << "title 'measured', " << data
     << " using 4:5 every ::1 with lines lw 2 lc rgb '#d62728' title 'odometry, start file', "
     << data << " using 6:7 every ::1 with lines lw 2 lc rgb '#1f77b4' "
     << "title 'odometry, calibrated'\n";
  return gp.str();
}

}  // namespace serl
