#include "seastrip/io/scatter_file.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <fmt/format.h>
#include <fstream>
#include <sstream>
#include <vector>

#include "seastrip/core/error.hpp"
#include "seastrip/io/text_input.hpp"

namespace seastrip::io {
namespace {

std::string trim(const std::string& s) {
  const auto a = s.find_first_not_of(" \t\r");
  if (a == std::string::npos) return {};
  return s.substr(a, s.find_last_not_of(" \t\r") - a + 1);
}

// Splits on commas; no quoting (a scatter diagram holds numbers only, and the
// label cell is free text without commas).
std::vector<std::string> fields(const std::string& line) {
  std::vector<std::string> out;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, ',')) out.push_back(trim(cell));
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

}  // namespace

ScatterDiagram parse_scatter(const std::string& text, const std::string& source) {
  auto where = [](std::size_t line, std::size_t column) { return fmt::format("line {}, column {}", line, column); };
  auto number = [&](const std::string& cell, std::size_t line, std::size_t column, const char* what) {
    double v = 0.0;
    const char* end = cell.data() + cell.size();
    const auto [ptr, ec] = std::from_chars(cell.data(), end, v);
    if (cell.empty() || ec != std::errc() || ptr != end || !std::isfinite(v))
      throw InputError(source, where(line, column),
                       fmt::format("expected {}, got '{}'", what, cell));
    return v;
  };

  ScatterDiagram sc;
  std::vector<std::vector<double>> rows;
  std::istringstream in(text);
  std::string raw;
  std::size_t line_no = 0, header_line = 0;
  bool have_header = false;
  while (std::getline(in, raw)) {
    ++line_no;
    const std::string line = trim(raw.substr(0, raw.find('#')));
    if (line.empty()) continue;
    const std::vector<std::string> cells = fields(line);
    if (!have_header) {
      if (cells.size() < 2)
        throw InputError(source, where(line_no, 2),
                         "expected the header row: a label cell, then the periods [s] separated by commas");
      // The label says which period the columns hold; a wrong guess would shift
      // every sea state by the Tz/Tp ratio (about 0.78), so it is not assumed.
      std::string label = cells[0];
      std::transform(label.begin(), label.end(), label.begin(), [](unsigned char ch) { return std::tolower(ch); });
      const bool says_tp = label.find("tp") != std::string::npos;
      const bool says_tz = label.find("tz") != std::string::npos;
      if (says_tp == says_tz)
        throw InputError(source, where(line_no, 1),
                         fmt::format("expected the label cell to name the period of the columns, 'Hs\\Tp' (peak) "
                                     "or 'Hs\\Tz' (zero-crossing), got '{}'", cells[0]));
      std::vector<double>& periods = says_tp ? sc.tp : sc.tz;
      const char* name = says_tp ? "Tp" : "Tz";
      const std::string what =
          fmt::format("a {} period {} [s] (a number)", says_tp ? "peak" : "zero-crossing", name);
      for (std::size_t c = 1; c < cells.size(); ++c) {
        const double t = number(cells[c], line_no, c + 1, what.c_str());
        if (!(t > 0.0))
          throw InputError(source, where(line_no, c + 1), fmt::format("expected {} > 0, got {}", name, t));
        if (!periods.empty() && !(t > periods.back()))
          throw InputError(source, where(line_no, c + 1),
                           fmt::format("expected {} increasing along the row, got {} after {}", name, t, periods.back()));
        periods.push_back(t);
      }
      have_header = true;
      header_line = line_no;
      continue;
    }
    // The column named is the first missing cell, or the first one too many.
    const std::size_t periods = std::max(sc.tp.size(), sc.tz.size());
    if (cells.size() != periods + 1)
      throw InputError(source, where(line_no, cells.size() < periods + 1 ? cells.size() + 1 : periods + 2),
                       fmt::format("expected {} cells (Hs and one per period of line {}), got {}", periods + 1,
                                   header_line, cells.size()));
    const double hs = number(cells[0], line_no, 1, "a significant wave height Hs [m] (a number)");
    if (!(hs > 0.0)) throw InputError(source, where(line_no, 1), fmt::format("expected Hs > 0, got {}", hs));
    if (!sc.hs.empty() && !(hs > sc.hs.back()))
      throw InputError(source, where(line_no, 1),
                       fmt::format("expected Hs increasing down the column, got {} after {}", hs, sc.hs.back()));
    sc.hs.push_back(hs);
    std::vector<double> row;
    for (std::size_t c = 1; c < cells.size(); ++c) {
      const double p = cells[c].empty() ? 0.0 : number(cells[c], line_no, c + 1, "a probability or count (a number >= 0)");
      if (p < 0.0)
        throw InputError(source, where(line_no, c + 1), fmt::format("expected a probability or count >= 0, got {}", p));
      row.push_back(p);
    }
    rows.push_back(std::move(row));
  }
  if (!have_header)
    throw InputError(source, "", "no scatter diagram: expected a header row 'Hs\\Tp, Tp1, Tp2, ...' (or Hs\\Tz) and rows 'Hs, p1, p2, ...'");
  if (rows.empty())
    throw InputError(source, fmt::format("line {}", line_no), "no rows after the header: expected rows 'Hs, p1, p2, ...'");
  const std::size_t periods = std::max(sc.tp.size(), sc.tz.size());
  sc.probability.resize(static_cast<Eigen::Index>(rows.size()), static_cast<Eigen::Index>(periods));
  for (std::size_t i = 0; i < rows.size(); ++i)
    for (std::size_t j = 0; j < periods; ++j)
      sc.probability(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = rows[i][j];
  const double total = sc.probability.sum();
  if (!(total > 0.0)) throw InputError(source, "", "every probability is zero: expected at least one sea state");
  sc.probability /= total;
  return sc;
}

ScatterDiagram read_scatter_file(const std::filesystem::path& path) {
  return parse_scatter(read_text_file(path, "scatter diagram"), path.string());
}

}  // namespace seastrip::io
