// A numeric CSV table with a header row, as written by `wheeltwin run`.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace wheeltwin::render {

/// A CSV table of numbers: the header's column names and the rows, row-major. Cells that are
/// not numbers (e.g. a status word) are stored as NaN.
struct CsvTable {
  std::vector<std::string> columns;
  std::vector<double> values;  ///< rows() x columns() numbers, row-major.

  std::size_t cols() const { return columns.size(); }
  std::size_t rows() const { return columns.empty() ? 0 : values.size() / columns.size(); }
  /// Index of a column, or -1 when absent.
  int find(const std::string& name) const;
  double at(std::size_t row, std::size_t col) const { return values[row * cols() + col]; }
};

/// Reads a CSV file with a header row. Returns false and sets `error` (naming the file and
/// line) when the file cannot be read, has no header, or a row has the wrong cell count.
bool read_csv(const std::filesystem::path& path, CsvTable& out, std::string& error);

/// Reads the cells of column `column` of a CSV file as text, one per data row (e.g. a batch
/// table's status words). False with an error naming the file when it cannot be read or the
/// column is absent.
bool read_csv_text_column(const std::filesystem::path& path, const std::string& column,
                          std::vector<std::string>& out, std::string& error);

/// Index of the last row whose column 0 (time) is <= t, and the fraction towards the next
/// row in [0, 1]; column 0 must be non-decreasing. Clamps outside the table's time range.
void locate_time(const CsvTable& table, double t, std::size_t& row, double& frac);

/// Linear interpolation of column `col` at (row, frac) from locate_time().
double interpolate(const CsvTable& table, std::size_t col, std::size_t row, double frac);

}  // namespace wheeltwin::render
