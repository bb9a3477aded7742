#include "seastrip/presentation/text_table.hpp"

#include <algorithm>

namespace seastrip::presentation {

std::string TextTable::str() const {
  std::vector<std::size_t> width(header_.size(), 0);
  auto measure = [&](const std::vector<std::string>& row) {
    for (std::size_t i = 0; i < row.size() && i < width.size(); ++i) width[i] = std::max(width[i], row[i].size());
  };
  measure(header_);
  for (const auto& r : rows_) measure(r);
  std::string out;
  auto emit = [&](const std::vector<std::string>& row) {
    for (std::size_t i = 0; i < width.size(); ++i) {
      const std::string cell = i < row.size() ? row[i] : "";
      if (i > 0) out += "  ";
      // First column (labels) left-aligned, numbers right-aligned.
      if (i == 0) {
        out += cell;
        out.append(width[i] - cell.size(), ' ');
      } else {
        out.append(width[i] - cell.size(), ' ');
        out += cell;
      }
    }
    while (!out.empty() && out.back() == ' ') out.pop_back();
    out += '\n';
  };
  emit(header_);
  std::size_t total = 0;
  for (std::size_t w : width) total += w;
  out.append(total + 2 * (width.size() - 1), '-');
  out.push_back('\n');
  for (const auto& r : rows_) emit(r);
  return out;
}

std::string TextTable::csv() const {
  auto quote = [](const std::string& s) {
    if (s.find_first_of(",\"\n") == std::string::npos) return s;
    std::string q = "\"";
    for (char c : s) {
      if (c == '"') q.push_back('"');
      q.push_back(c);
    }
    q.push_back('"');
    return q;
  };
  std::string out;
  auto emit = [&](const std::vector<std::string>& row) {
    for (std::size_t i = 0; i < row.size(); ++i) {
      if (i > 0) out.push_back(',');
      out += quote(row[i]);
    }
    out += '\n';
  };
  emit(header_);
  for (const auto& r : rows_) emit(r);
  return out;
}

}  // namespace seastrip::presentation
