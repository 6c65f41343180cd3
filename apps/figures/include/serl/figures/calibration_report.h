#pragma once

#include <string>
#include <vector>

#include "serl/kinematics/calibration.h"
#include "serl/kinematics/odometry_drift.h"

namespace serl {

// "radius,position,steer_offset" (any non-empty subset) → CalibrationFit; ConfigError naming
// --fit otherwise.
CalibrationFit ParseCalibrationFit(const std::string& text);

// The printed and saved report: per parameter start → calibrated ± 1σ and the share of its
// prior variance the logs removed, residual RMS before and after, the solver lines, warnings.
std::string CalibrationReportText(const CalibrationReport& report, const std::string& robot_path,
                                  const std::vector<MotionLog>& logs, double fit_seconds);

// Per window: source,t_s,t_plot_s,before_m,before_rad,after_m,after_rad; t_plot_s runs on
// across logs so that several logs sit side by side in the plot.
std::string ResidualCsv(const CalibrationReport& report);

// A gnuplot script drawing the residuals of `csv_path` before and after over time into
// `png_path`: position error (mm) above, heading error (mrad) below.
std::string ResidualPlotScript(const std::string& csv_path, const std::string& png_path);

// Per coasting track (K9, coasting form): source,t_s,t_plot_s,wheel,before_m,after_m.
std::string CoastingCsv(const CalibrationReport& report);

// A gnuplot script drawing the coasting tracks' errors of `csv_path` before and after over time
// (mm, one colour per wheel after the fit) into `png_path`.
std::string CoastingPlotScript(const std::string& csv_path, const std::string& png_path);

// What calibration bought, the report's first lines: odometry drift over the held-out log
// `held_out` with the start robot file and with the calibrated one (final and RMS).
std::string ValidationText(const MotionLog& held_out, const OdometryDrift& start,
                           const OdometryDrift& calibrated);

// Per row of the held-out log: t_s, the measured x, y and the two odometries' x, y.
std::string ValidationCsv(const MotionLog& held_out, const OdometryDrift& start,
                          const OdometryDrift& calibrated);

// A gnuplot script drawing those three paths on equal axes into `png_path`.
std::string ValidationPlotScript(const std::string& csv_path, const std::string& png_path);

}  // namespace serl
