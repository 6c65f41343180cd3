#include "serl/io/motion_log_file.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <vector>

#include "serl/io/config_error.h"
#include "serl/io/csv_table.h"
#include "serl/kinematics/pose2.h"

namespace serl {
namespace {

std::string WheelColumn(std::size_t wheel, const char* field) {
  return std::string(kWheelNames[wheel]) + "_" + field;
}

// The header, in the order MotionLogText writes it.
std::vector<std::string> Columns() {
  std::vector<std::string> columns{"time_s", "x_m", "y_m", "theta_rad"};
  for (std::size_t i = 0; i < kNumWheels; ++i) {
    for (const char* field :
         {"steer_cmd_rad", "spin_cmd_radps", "coast_cmd", "steer_rad", "spin_radps"})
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
// Between two rows the pose may not move faster than any ground robot does: a jump beyond
// these is a glitch of the pose sensor or a wrong column, which a fit would otherwise absorb
// (or hide inside a window) without a word.
constexpr double kMaxPoseSpeed_mps = 50.0;
constexpr double kMaxPoseYawRate_radps = 20.0;  // over 3 turns a second

bool IsCommandColumn(const std::string& column) { return column.find("_cmd") != std::string::npos; }

// Reads serl's columns from a table through a column map: each cell in the file's unit times
// the map's factor, checked in serl's unit; messages name the file's column.
class LogReader {
 public:
  LogReader(const CsvTable& table, const LogColumnMap& map) : table_(table), map_(map) {
    for (const std::string& column : Columns()) {
      const std::string source = Source(column).column;
      if (table.HasColumn(source)) continue;
      if (IsCommandColumn(column) && !map.sources.contains(column)) continue;
      throw ConfigError(table.path() + ":1: missing column '" + source + "'" +
                        (source == column ? "" : " (--columns maps " + column + " to it)") +
                        " (docs/file-formats.md \"Calibration logs\" lists the columns)");
    }
  }

  // A command column's 0 or 1 in `row` (false where the file lacks it).
  bool Flag(std::size_t row, const std::string& column) const {
    const LogColumnMap::Source source = Source(column);
    if (!table_.HasColumn(source.column)) return false;
    const std::string& text = table_.Text(row, source.column);
    if (text != "0" && text != "1")
      throw ConfigError(table_.path() + ":" + std::to_string(table_.Line(row)) + ": " +
                        source.column + ": expected 0 or 1, got '" + text + "'");
    return text == "1";
  }

  // The value of serl's `column` in `row`: zero for an absent command column.
  double Finite(std::size_t row, const std::string& column, double limit, const char* unit) const {
    const LogColumnMap::Source source = Source(column);
    if (!table_.HasColumn(source.column)) return 0.0;
    const double value = source.factor * table_.Number(row, source.column);
    if (!std::isfinite(value) || std::abs(value) > limit) {
      char bound[64];
      std::snprintf(bound, sizeof bound, "%g %s", limit, unit);
      throw ConfigError(table_.path() + ":" + std::to_string(table_.Line(row)) + ": " +
                        source.column + ": expected a finite number of magnitude at most " + bound +
                        (source.factor == 1.0 ? "" : " after the factor of --columns") + ", got '" +
                        table_.Text(row, source.column) + "'");
    }
    return value;
  }

 private:
  LogColumnMap::Source Source(const std::string& column) const {
    const auto it = map_.sources.find(column);
    return it == map_.sources.end() ? LogColumnMap::Source{column, 1.0} : it->second;
  }

  const CsvTable& table_;
  const LogColumnMap& map_;
};

void RequirePlausibleStep(const MotionSample& before, const MotionSample& after,
                          const std::string& path, int line) {
  const double dt = after.t_s - before.t_s;
  const double speed =
      std::hypot(after.pose.x_m - before.pose.x_m, after.pose.y_m - before.pose.y_m) / dt;
  // Headings may be logged wrapped or unwrapped: the turn is the short way round.
  const double yaw_rate = std::abs(WrapAngle(after.pose.theta_rad - before.pose.theta_rad)) / dt;
  if (speed <= kMaxPoseSpeed_mps && yaw_rate <= kMaxPoseYawRate_radps) return;
  char message[200];
  std::snprintf(message, sizeof message,
                ":%d: the pose jumps %.6g m and %.6g rad in %.6g s (%.3g m/s, %.3g rad/s; no "
                "robot moves faster than %g m/s or turns faster than %g rad/s)",
                line, speed * dt, yaw_rate * dt, dt, speed, yaw_rate, kMaxPoseSpeed_mps,
                kMaxPoseYawRate_radps);
  throw ConfigError(path + message);
}

}  // namespace

LogColumnMap ParseLogColumnMap(const std::string& text, const std::string& option) {
  LogColumnMap map;
  const std::vector<std::string> known = Columns();
  std::istringstream entries(text);
  for (std::string entry; std::getline(entries, entry, ',');) {
    const std::size_t equals = entry.find('=');
    if (equals == std::string::npos || equals == 0 || equals + 1 == entry.size())
      throw ConfigError(option + ": expected serl_column=their_column[*factor], got '" + entry +
                        "'");
    const std::string name = entry.substr(0, equals);
    LogColumnMap::Source source{entry.substr(equals + 1), 1.0};
    if (const std::size_t star = source.column.find('*'); star != std::string::npos) {
      const std::string factor = source.column.substr(star + 1);
      char* end = nullptr;
      source.factor = std::strtod(factor.c_str(), &end);
      if (factor.empty() || *end != '\0' || !std::isfinite(source.factor) || source.factor == 0.0)
        throw ConfigError(option + ": " + name +
                          ": expected a finite non-zero factor after '*', got '" + factor + "'");
      source.column.resize(star);
    }
    if (source.factor != 1.0 && name.ends_with("coast_cmd"))
      throw ConfigError(option + ": " + name + " is a 0/1 flag and takes no factor");
    if (std::find(known.begin(), known.end(), name) == known.end())
      throw ConfigError(option + ": '" + name +
                        "' is not a calibration log column (docs/file-formats.md \"Calibration "
                        "logs\")");
    if (!map.sources.emplace(name, source).second)
      throw ConfigError(option + ": " + name + " is mapped twice");
  }
  return map;
}

MotionLog LoadMotionLog(const std::string& path, const LogColumnMap& columns) {
  const CsvTable table = CsvTable::Read(path);
  const LogReader reader(table, columns);
  if (table.rows() < static_cast<std::size_t>(kMinLogRows)) {
    throw ConfigError(path + ": " + std::to_string(table.rows()) +
                      " rows; a calibration log needs at least " + std::to_string(kMinLogRows));
  }
  MotionLog log;
  log.source = path;
  log.samples.reserve(table.rows());
  for (std::size_t row = 0; row < table.rows(); ++row) {
    MotionSample s;
    s.t_s = reader.Finite(row, "time_s", kMaxTime_s, "s");
    if (row > 0 && !(s.t_s > log.samples.back().t_s)) {
      char message[160];
      std::snprintf(message, sizeof message,
                    ":%d: time_s %.9g does not increase (the row before has %.9g)", table.Line(row),
                    s.t_s, log.samples.back().t_s);
      throw ConfigError(path + message);
    }
    s.pose = {reader.Finite(row, "x_m", kMaxPosition_m, "m"),
              reader.Finite(row, "y_m", kMaxPosition_m, "m"),
              reader.Finite(row, "theta_rad", kMaxAngle_rad, "rad")};
    if (row > 0) RequirePlausibleStep(log.samples.back(), s, path, table.Line(row));
    for (std::size_t i = 0; i < kNumWheels; ++i) {
      s.commanded[i] = {
          reader.Finite(row, WheelColumn(i, "steer_cmd_rad"), kMaxAngle_rad, "rad"),
          reader.Finite(row, WheelColumn(i, "spin_cmd_radps"), kMaxSpinRate_radps, "rad/s"),
          reader.Flag(row, WheelColumn(i, "coast_cmd"))};
      s.measured[i] = {
          reader.Finite(row, WheelColumn(i, "steer_rad"), kMaxAngle_rad, "rad"),
          reader.Finite(row, WheelColumn(i, "spin_radps"), kMaxSpinRate_radps, "rad/s")};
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
      std::snprintf(cell, sizeof cell, ",%.10g,%.10g,%d", s.commanded[i].steer_rad,
                    s.commanded[i].spin_rate_radps, s.commanded[i].coasting ? 1 : 0);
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
