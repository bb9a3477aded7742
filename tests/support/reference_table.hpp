#pragma once
// Reading the reference CSVs of tests/data (first line '#' = source, kept as
// the files came from the project's reference data; second line = column names). Shared by
// the validation tests of every module.

#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace seastrip::test {

struct Table {
  std::vector<std::string> columns;
  std::vector<std::vector<std::string>> rows;

  std::size_t column(const std::string& name) const {
    for (std::size_t i = 0; i < columns.size(); ++i)
      if (columns[i] == name) return i;
    throw std::runtime_error("no column " + name);
  }
  double number(std::size_t row, const std::string& name) const { return std::stod(rows[row][column(name)]); }
  // Every cell of a row as a number (for tables that are all numbers).
  std::vector<double> numbers(std::size_t row) const {
    std::vector<double> v;
    for (const auto& cell : rows[row]) v.push_back(std::stod(cell));
    return v;
  }
};

inline std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string cell;
  while (std::getline(ss, cell, ',')) out.push_back(cell);
  return out;
}

inline Table read_table(const std::string& file) {
  const std::string path = std::string(SEASTRIP_SOURCE_DIR) + "/tests/data/" + file;
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open " + path);
  Table t;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (t.columns.empty())
      t.columns = split(line);
    else
      t.rows.push_back(split(line));
  }
  return t;
}

}  // namespace seastrip::test
