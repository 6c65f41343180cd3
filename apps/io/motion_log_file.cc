#include "serl/io/motion_log_file.h"

#include <cmath>
#include <cstdio>
#include <vector>

#include "serl/io/config_error.h"
#include "serl/io/csv_table.h"

namespace serl {
namespace {

std::string WheelColumn(std::size_t wheel, const char* field) {
  return std::string(kWheelNames[wheel]) + "_" + field;
}

// The header, in the order MotionLogText writes it.
std::vector<std::string> Columns() {
  std::vector<std::string> columns{"time_s", "x_m", "y_m", "theta_rad"};
  for (std::size_t i = 0; i < kNumWheels; ++i) {
    for (const char* field : {"steer_cmd_rad", "spin_cmd_radps", "steer_rad", "spin_radps"})
      columns.push_back(WheelColumn(i, field));
  }
  return columns;
}

// Largest plausible magnitudes of a log's values: beyond them a cell is a unit or export error
// (and 1e300 would turn the fit's cost into inf), not a robot's motion.
constexpr double kMaxTime_s = 1e9;
constexpr double kMaxPosition_m = 1e5;
constexpr double kMaxAngle_rad = 1e5;       // unwrapped headings and steering angles
constexpr double kMaxSpinRate_radps = 1e4;  // ~95 000 rpm

double Finite(const CsvTable& table, std::size_t row, const std::string& column, double limit,
              const char* unit) {
  const double value = table.Number(row, column);
  if (!std::isfinite(value) || std::abs(value) > limit) {
    char bound[64];
    std::snprintf(bound, sizeof bound, "%g %s", limit, unit);
    throw ConfigError(table.path() + ":" + std::to_string(table.Line(row)) + ": " + column +
                      ": expected a finite number of magnitude at most " + bound + ", got '" +
                      table.Text(row, column) + "'");
  }
  return value;
}

}  // namespace

MotionLog LoadMotionLog(const std::string& path) {
  const CsvTable table = CsvTable::Read(path);
  for (const std::string& column : Columns()) {
    if (!table.HasColumn(column)) {
      throw ConfigError(path + ":1: missing column '" + column +
                        "' (docs/file-formats.md \"Calibration logs\" lists the columns)");
    }
  }
  if (table.rows() < static_cast<std::size_t>(kMinLogRows)) {
    throw ConfigError(path + ": " + std::to_string(table.rows()) +
                      " rows; a calibration log needs at least " + std::to_string(kMinLogRows));
  }
  MotionLog log;
  log.source = path;
  log.samples.reserve(table.rows());
  for (std::size_t row = 0; row < table.rows(); ++row) {
    MotionSample s;
    s.t_s = Finite(table, row, "time_s", kMaxTime_s, "s");
    if (row > 0 && !(s.t_s > log.samples.back().t_s)) {
      char message[160];
      std::snprintf(message, sizeof message,
                    ":%d: time_s %.9g does not increase (the row before has %.9g)", table.Line(row),
                    s.t_s, log.samples.back().t_s);
      throw ConfigError(path + message);
    }
    s.pose = {Finite(table, row, "x_m", kMaxPosition_m, "m"),
              Finite(table, row, "y_m", kMaxPosition_m, "m"),
              Finite(table, row, "theta_rad", kMaxAngle_rad, "rad")};
    for (std::size_t i = 0; i < kNumWheels; ++i) {
      s.commanded[i] = {
          Finite(table, row, WheelColumn(i, "steer_cmd_rad"), kMaxAngle_rad, "rad"),
          Finite(table, row, WheelColumn(i, "spin_cmd_radps"), kMaxSpinRate_radps, "rad/s")};
      s.measured[i] = {
          Finite(table, row, WheelColumn(i, "steer_rad"), kMaxAngle_rad, "rad"),
          Finite(table, row, WheelColumn(i, "spin_radps"), kMaxSpinRate_radps, "rad/s")};
    }
    log.samples.push_back(s);
  }
  return log;
}

std::string MotionLogText(const MotionLog& log) {
  std::string text;
  for (const std::string& column : Columns()) text += (text.empty() ? "" : ",") + column;
  text += "\n";
  char cell[96];
  for (const MotionSample& s : log.samples) {
    std::snprintf(cell, sizeof cell, "%.10g,%.10g,%.10g,%.10g", s.t_s, s.pose.x_m, s.pose.y_m,
                  s.pose.theta_rad);
    text += cell;
    for (std::size_t i = 0; i < kNumWheels; ++i) {
      std::snprintf(cell, sizeof cell, ",%.10g,%.10g", s.commanded[i].steer_rad,
                    s.commanded[i].spin_rate_radps);
      text += cell;
      std::snprintf(cell, sizeof cell, ",%.10g,%.10g", s.measured[i].steer_rad,
                    s.measured[i].spin_rate_radps);
      text += cell;
    }
    text += "\n";
  }
  return text;
}

}  // namespace serl
