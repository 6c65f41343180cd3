#include "serl/io/csv_table.h"

#include <cmath>
#include <sstream>

#include "serl/io/atomic_file.h"
#include "serl/io/config_error.h"

namespace serl {
namespace {

std::vector<std::string> Split(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, ',')) cells.push_back(cell);
  if (!line.empty() && line.back() == ',') cells.emplace_back();
  return cells;
}

}  // namespace

std::string CsvRow(const std::vector<std::string>& cells) {
  std::string row;
  for (const std::string& cell : cells) row += (row.empty() ? "" : ",") + cell;
  return row;
}

CsvTable CsvTable::Read(const std::string& path) { return Parse(ReadFile(path), path); }

CsvTable CsvTable::Parse(const std::string& text, const std::string& path) {
  CsvTable table;
  table.path_ = path;
  std::istringstream in(text);
  std::string line;
  // Lines end in \n or \r\n (files exported on Windows): the \r is not part of the last cell.
  auto next_line = [&in, &line] {
    if (!std::getline(in, line)) return false;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    return true;
  };
  if (!next_line()) throw ConfigError(path + ": empty, expected a header row");
  const std::vector<std::string> header = Split(line);
  table.header_ = header;
  for (std::size_t k = 0; k < header.size(); ++k) table.columns_[header[k]] = k;
  for (int number = 2; next_line(); ++number) {
    if (line.empty()) continue;
    std::vector<std::string> cells = Split(line);
    if (cells.size() != header.size()) {
      throw ConfigError(path + ":" + std::to_string(number) + ": " + std::to_string(cells.size()) +
                        " cells, the header has " + std::to_string(header.size()));
    }
    table.cells_.push_back(std::move(cells));
    table.lines_.push_back(number);
  }
  return table;
}

const std::string& CsvTable::Text(std::size_t row, const std::string& column) const {
  const auto it = columns_.find(column);
  if (it == columns_.end()) throw ConfigError(path_ + ": has no column '" + column + "'");
  return cells_.at(row)[it->second];
}

double CsvTable::Number(std::size_t row, const std::string& column) const {
  const std::string& text = Text(row, column);
  try {
    std::size_t used = 0;
    const double value = std::stod(text, &used);
    if (used == text.size()) return value;
  } catch (const std::exception&) {
  }
  throw ConfigError(path_ + ":" + std::to_string(Line(row)) + ": " + column +
                    ": expected a number, got '" + text + "'");
}

double CsvTable::FiniteNumber(std::size_t row, const std::string& column) const {
  const double value = Number(row, column);
  if (std::isfinite(value)) return value;
  throw ConfigError(path_ + ":" + std::to_string(Line(row)) + ": " + column +
                    ": expected a finite number, got '" + Text(row, column) + "'");
}

double CsvTable::NumberWithin(std::size_t row, const std::string& column, double bound,
                              const std::string& why) const {
  const double value = FiniteNumber(row, column);
  if (std::abs(value) <= bound) return value;
  std::ostringstream message;
  message << path_ << ":" << Line(row) << ": " << column << ": expected a number within ±" << bound
          << " (" << why << "), got '" << Text(row, column) << "'";
  throw ConfigError(message.str());
}

}  // namespace serl
