// Scatter diagrams as CSV: what is read, and that every fault names the file,
// the line and the column and says what was expected.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

#include "temp_dir.hpp"
#include "seastrip/core/error.hpp"
#include "seastrip/io/scatter_file.hpp"

namespace seastrip::io {
namespace {

using seastrip::testing::expect_input_error;

TEST(ScatterFile, CountsNormalisedCommentsAndEmptyCells) {
  const ScatterDiagram sc = parse_scatter(
      "# a comment line\n"
      "Hs\\Tp, 6, 8, 10   # periods\n"
      "\n"
      "1.5, 10, 20, \n"
      "2.5, , 30, 40\n",
      "s.csv");
  ASSERT_EQ(sc.hs, (std::vector<double>{1.5, 2.5}));
  ASSERT_EQ(sc.tp, (std::vector<double>{6, 8, 10}));
  ASSERT_EQ(sc.probability.rows(), 2);
  ASSERT_EQ(sc.probability.cols(), 3);
  EXPECT_DOUBLE_EQ(sc.probability(0, 0), 0.1);
  EXPECT_DOUBLE_EQ(sc.probability(0, 2), 0.0);  // empty cell
  EXPECT_DOUBLE_EQ(sc.probability(1, 0), 0.0);
  EXPECT_DOUBLE_EQ(sc.probability(1, 2), 0.4);
  EXPECT_DOUBLE_EQ(sc.probability.sum(), 1.0);
  EXPECT_NO_THROW(check_scatter(sc));
}

TEST(ScatterFile, ZeroCrossingPeriodDiagram) {
  const ScatterDiagram sc = parse_scatter("hs\\tz, 5.5, 6.5\n1, 1, 3\n", "tz.csv");  // the label in any case
  EXPECT_TRUE(sc.tp.empty());
  ASSERT_EQ(sc.tz, (std::vector<double>{5.5, 6.5}));
  EXPECT_DOUBLE_EQ(sc.probability(0, 1), 0.75);
}

// The shipped IACS Rec. 34 North Atlantic diagram against the sums its source
// prints beside it (a transcription check: a mistyped cell of 0.1 or more
// moves a row sum past the rounding of the printed integer sums, +-0.5 plus
// +-0.05 per cell from the cells' own one-decimal rounding).
TEST(ScatterFile, ShippedNorthAtlanticDiagramMatchesItsPrintedSums) {
  const std::string path = std::string(SEASTRIP_SOURCE_DIR) + "/hulls/north-sea-barge/scatter-north-atlantic.csv";
  const ScatterDiagram sc = read_scatter_file(path);
  ASSERT_EQ(sc.hs.size(), 17u);
  ASSERT_EQ(sc.tz.size(), 18u);
  EXPECT_DOUBLE_EQ(sc.hs.front(), 0.5);
  EXPECT_DOUBLE_EQ(sc.tz.back(), 18.5);
  std::ifstream in(path);
  std::vector<double> counts, printed_row_sums, printed_column_sums;
  std::string line;
  while (std::getline(in, line)) {
    if (const auto at = line.find("# sum "); at != std::string::npos) {
      printed_row_sums.push_back(std::stod(line.substr(at + 6)));
      std::istringstream cells(line.substr(0, at));
      std::string cell;
      std::getline(cells, cell, ',');  // Hs
      double row = 0.0;
      while (std::getline(cells, cell, ',')) row += std::stod(cell);
      counts.push_back(row);
    } else if (const auto c = line.find("# column sums: "); c != std::string::npos) {
      std::istringstream sums(line.substr(c + 15));
      double v = 0.0;
      while (sums >> v) printed_column_sums.push_back(v);
    }
  }
  ASSERT_EQ(printed_row_sums.size(), 17u);
  ASSERT_EQ(printed_column_sums.size(), 18u);
  const double tolerance = 0.5 + 18 * 0.05;
  double total = 0.0;
  for (std::size_t i = 0; i < counts.size(); ++i) {
    EXPECT_NEAR(counts[i], printed_row_sums[i], tolerance) << "Hs " << sc.hs[i];
    total += counts[i];
  }
  EXPECT_NEAR(total, 100000.0, 0.5);
  // Columns from the normalised probabilities, back in parts per 100 000.
  for (std::size_t j = 0; j < 18; ++j)
    EXPECT_NEAR(sc.probability.col(static_cast<Eigen::Index>(j)).sum() * total, printed_column_sums[j], 0.5 + 17 * 0.05)
        << "Tz " << sc.tz[j];
}

void expect_error(const std::string& text, const std::string& location, const std::string& phrase) {
  SCOPED_TRACE(text);
  const InputError e = expect_input_error([&] { parse_scatter(text, "bad.csv"); });
  EXPECT_EQ(e.source(), "bad.csv");
  EXPECT_EQ(e.location(), location);
  EXPECT_NE(e.message().find(phrase), std::string::npos) << e.message();
}

TEST(ScatterFile, ErrorsNameLineColumnAndWhatWasExpected) {
  expect_error("", "", "no scatter diagram");
  expect_error("# only a comment\nHs\\Tp, 6, 8\n", "line 2", "no rows");
  expect_error("Hs\\Tp\n1, 2\n", "line 1, column 2", "header row");
  expect_error("Hs/T, 6, 8\n1, 2, 3\n", "line 1, column 1", "name the period");
  expect_error("Tp or Tz, 6, 8\n1, 2, 3\n", "line 1, column 1", "name the period");
  expect_error("Hs\\Tz, 6, x\n1, 2, 3\n", "line 1, column 3", "expected a zero-crossing period Tz");
  expect_error("Hs\\Tz, 6, 6\n1, 2, 3\n", "line 1, column 3", "Tz increasing");
  expect_error("Hs\\Tp, 6, eight\n1, 2, 3\n", "line 1, column 3", "expected a peak period");
  expect_error("Hs\\Tp, 8, 6\n1, 2, 3\n", "line 1, column 3", "Tp increasing");
  expect_error("Hs\\Tp, 0, 6\n1, 2, 3\n", "line 1, column 2", "Tp > 0");
  expect_error("Hs\\Tp, 6, 8\n1, 2\n", "line 2, column 3", "expected 3 cells");
  expect_error("Hs\\Tp, 6, 8\n1, 2, 3, 4\n", "line 2, column 4", "expected 3 cells");
  expect_error("Hs\\Tp, 6, 8\n1, 2, 3\n\n# gap\nx, 2, 3\n", "line 5, column 1", "expected a significant wave height");
  expect_error("Hs\\Tp, 6, 8\n2, 2, 3\n1, 2, 3\n", "line 3, column 1", "Hs increasing");
  expect_error("Hs\\Tp, 6, 8\n1, 2, -3\n", "line 2, column 3", ">= 0");
  expect_error("Hs\\Tp, 6, 8\n1, 2, 3x\n", "line 2, column 3", "a probability or count");
  expect_error("Hs\\Tp, 6, 8\n1, 0, 0\n", "", "every probability is zero");
}

TEST(ScatterFile, MissingFileAndDirectory) {
  const testing::TempDir dir;
  EXPECT_NE(expect_input_error([&] { read_scatter_file(dir / "none.csv"); }).message().find("no such"),
            std::string::npos);
  EXPECT_NE(expect_input_error([&] { read_scatter_file(dir.path()); }).message().find("directory"), std::string::npos);
}

}  // namespace
}  // namespace seastrip::io
