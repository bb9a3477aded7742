#pragma once
// Plain-text tables for people: a header row, right-aligned columns, and the
// same rows as CSV for `--format csv`.

#include <string>
#include <vector>

namespace seastrip::presentation {

class TextTable {
 public:
  explicit TextTable(std::vector<std::string> header) : header_(std::move(header)) {}
  void add_row(std::vector<std::string> cells) { rows_.push_back(std::move(cells)); }
  std::string str() const;  // aligned, two spaces between columns
  std::string csv() const;  // RFC 4180 quoting where needed
  const std::vector<std::string>& header() const noexcept { return header_; }
  const std::vector<std::vector<std::string>>& rows() const noexcept { return rows_; }
 private:
  std::vector<std::string> header_;
  std::vector<std::vector<std::string>> rows_;
};

}  // namespace seastrip::presentation
