#include "wheeltwin/render/csv_table.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>

namespace wheeltwin::render {

namespace {

// splits one CSV line on commas outside double quotes ("" inside quotes is a quote),
// trimming spaces and a trailing carriage return
void split_line(const std::string& line, std::vector<std::string>& cells) {
  cells.clear();
  std::string cell;
  bool quoted = false;
  const auto push = [&] {
    const auto first = cell.find_first_not_of(" \t\r");
    const auto last = cell.find_last_not_of(" \t\r");
    cells.push_back(first == std::string::npos ? std::string()
                                               : cell.substr(first, last - first + 1));
    cell.clear();
  };
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (c == '"') {
      if (quoted && i + 1 < line.size() && line[i + 1] == '"') {
        cell += '"';
        ++i;
      } else {
        quoted = !quoted;
      }
    } else if (c == ',' && !quoted) {
      push();
    } else {
      cell += c;
    }
  }
  push();
}

}  // namespace

int CsvTable::find(const std::string& name) const {
  const auto it = std::find(columns.begin(), columns.end(), name);
  return it == columns.end() ? -1 : static_cast<int>(it - columns.begin());
}

bool read_csv(const std::filesystem::path& path, CsvTable& out, std::string& error) {
  std::ifstream in(path);
  if (!in) {
    error = path.string() + ": cannot be opened";
    return false;
  }
  out = CsvTable{};
  std::string line;
  if (!std::getline(in, line) || line.find_first_not_of(" \t\r") == std::string::npos) {
    error = path.string() + ": no header row";
    return false;
  }
  split_line(line, out.columns);

  // rows: numbers, NaN for cells that are not numbers
  std::vector<std::string> cells;
  std::size_t line_no = 1;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    split_line(line, cells);
    if (cells.size() != out.columns.size()) {
      error = path.string() + ":" + std::to_string(line_no) + ": " + std::to_string(cells.size()) +
              " cells, header has " + std::to_string(out.columns.size());
      return false;
    }
    for (const auto& cell : cells) {
      char* end = nullptr;
      const double v = std::strtod(cell.c_str(), &end);
      const bool numeric = !cell.empty() && end == cell.c_str() + cell.size();
      out.values.push_back(numeric ? v : std::numeric_limits<double>::quiet_NaN());
    }
  }
  return true;
}

void locate_time(const CsvTable& table, double t, std::size_t& row, double& frac) {
  const std::size_t n = table.rows();
  row = 0;
  frac = 0.0;
  if (n < 2 || t <= table.at(0, 0)) return;
  if (t >= table.at(n - 1, 0)) {
    row = n - 1;
    return;
  }
  // binary search for the last row with time <= t
  std::size_t lo = 0;
  std::size_t hi = n - 1;
  while (hi - lo > 1) {
    const std::size_t mid = (lo + hi) / 2;
    if (table.at(mid, 0) <= t) {
      lo = mid;
    } else {
      hi = mid;
    }
  }
  row = lo;
  const double dt = table.at(hi, 0) - table.at(lo, 0);
  frac = dt > 0.0 ? std::clamp((t - table.at(lo, 0)) / dt, 0.0, 1.0) : 0.0;
}

double interpolate(const CsvTable& table, std::size_t col, std::size_t row, double frac) {
  const double a = table.at(row, col);
  if (frac <= 0.0 || row + 1 >= table.rows()) return a;
  return a + frac * (table.at(row + 1, col) - a);
}

bool read_csv_text_column(const std::filesystem::path& path, const std::string& column,
                          std::vector<std::string>& out, std::string& error) {
  out.clear();
  std::ifstream in(path);
  std::string line;
  std::vector<std::string> cells;
  if (!in || !std::getline(in, line)) {
    error = path.string() + ": cannot be opened or has no header row";
    return false;
  }
  split_line(line, cells);
  const auto it = std::find(cells.begin(), cells.end(), column);
  if (it == cells.end()) {
    error = path.string() + ": missing column " + column;
    return false;
  }
  const std::size_t col = static_cast<std::size_t>(it - cells.begin());
  while (std::getline(in, line)) {
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    split_line(line, cells);
    out.push_back(col < cells.size() ? cells[col] : std::string());
  }
  return true;
}

}  // namespace wheeltwin::render
