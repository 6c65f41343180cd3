#pragma once

#include <map>
#include <string>
#include <vector>

namespace serl {

// Cells joined by commas, without a line end: a header or a row of a CSV file.
std::string CsvRow(const std::vector<std::string>& cells);

// A CSV file with a header row, read whole: cells as text, looked up by column name. Errors
// (missing file or column, a row of the wrong width) name the file and the line.
class CsvTable {
 public:
  static CsvTable Read(const std::string& path);
  // The same from text, `path` naming it in errors.
  static CsvTable Parse(const std::string& text, const std::string& path);

  std::size_t rows() const { return cells_.size(); }
  const std::string& path() const { return path_; }
  // The file's line number of a row (blank lines are skipped, so rows and lines differ).
  int Line(std::size_t row) const { return lines_.at(row); }
  const std::string& Text(std::size_t row, const std::string& column) const;
  double Number(std::size_t row, const std::string& column) const;
  // The same, refusing NaN and infinities ("expected a finite number", naming line and column).
  double FiniteNumber(std::size_t row, const std::string& column) const;
  // The same, refusing values beyond ±bound too ("expected a number within ±bound (why)").
  double NumberWithin(std::size_t row, const std::string& column, double bound,
                      const std::string& why) const;
  // The header's column names, in the file's order.
  const std::vector<std::string>& header() const { return header_; }
  bool HasColumn(const std::string& column) const { return columns_.contains(column); }

 private:
  std::string path_;
  std::vector<std::string> header_;
  std::map<std::string, std::size_t> columns_;
  std::vector<std::vector<std::string>> cells_;
  std::vector<int> lines_;
};

}  // namespace serl
