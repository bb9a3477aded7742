// Output files: written atomically (a failure leaves nothing behind, an
// existing file is replaced whole), CSV quoting and SVG escaping.
#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <string>

#include "seastrip/core/error.hpp"
#include "seastrip/io/staged_files.hpp"
#include "seastrip/presentation/svg.hpp"
#include "seastrip/presentation/text_table.hpp"
#include "seastrip/io/mesh_files.hpp"
#include "seastrip/io/offset_files.hpp"
#include "seastrip/io/text_input.hpp"
#include "temp_dir.hpp"

namespace seastrip::io {
namespace {
using namespace seastrip::presentation;  // NOLINT

using testing::TempDir;

std::size_t entries(const std::filesystem::path& dir) {
  std::size_t n = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir)) ++n;
  return n;
}

TEST(AtomicFile, WritesAndLeavesNoTemporary) {
  TempDir dir;
  write_file_atomically(dir / "out.json", "{\"a\": 1}\n");
  EXPECT_EQ(testing::slurp(dir / "out.json"), "{\"a\": 1}\n");
  EXPECT_EQ(entries(dir.path()), 1u);
}

TEST(AtomicFile, ExistingFileIsReplacedWhole) {
  TempDir dir;
  const auto path = dir.write("out.txt", std::string(10000, 'x'));
  write_file_atomically(path, "short\n");
  // Not "short\nxxxx...": the old content is gone, not overwritten in place.
  EXPECT_EQ(testing::slurp(path), "short\n");
  EXPECT_EQ(entries(dir.path()), 1u);
  write_file_atomically(path, "");
  EXPECT_EQ(std::filesystem::file_size(path), 0u);
}

TEST(AtomicFile, MissingDirectoryThrowsAndLeavesNothing) {
  TempDir dir;
  const auto path = dir / "no" / "such" / "dir" / "out.json";
  try {
    write_file_atomically(path, "data");
    FAIL() << "wrote into a missing directory";
  } catch (const InputError& e) {
    EXPECT_EQ(e.source(), path.string());
    EXPECT_NE(std::string(e.what()).find("does not exist"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "no"));
  EXPECT_EQ(entries(dir.path()), 0u);
}

TEST(AtomicFile, TargetIsADirectory) {
  TempDir dir;
  std::filesystem::create_directory(dir / "sub");
  EXPECT_THROW(write_file_atomically(dir / "sub", "data"), InputError);
  EXPECT_TRUE(std::filesystem::is_directory(dir / "sub"));
  EXPECT_EQ(entries(dir.path()), 1u);
}

TEST(AtomicFile, UnwritableDirectoryThrowsAndLeavesNothing) {
  if (geteuid() == 0)
    GTEST_SKIP() << "running as root (as in CI): permission bits do not stop root from writing, so a "
                    "read-only directory cannot be made";
  TempDir dir;
  std::filesystem::create_directory(dir / "ro");
  const auto existing = dir.write("ro/keep.txt", "old content\n");
  ASSERT_EQ(chmod((dir / "ro").c_str(), 0555), 0);
  EXPECT_THROW(write_file_atomically(dir / "ro" / "new.txt", "data"), InputError);
  EXPECT_THROW(write_file_atomically(existing, "new content\n"), InputError);
  chmod((dir / "ro").c_str(), 0755);
  EXPECT_EQ(testing::slurp(existing), "old content\n");
  EXPECT_EQ(entries(dir / "ro"), 1u);
}

TEST(TextTable, AlignedTextAndQuotedCsv) {
  TextTable t({"quantity", "value"});
  t.add_row({"volume [m3]", "10000"});
  t.add_row({"a, b", "say \"hi\""});
  EXPECT_EQ(t.str(),
            "quantity        value\n"
            "---------------------\n"
            "volume [m3]     10000\n"
            "a, b         say \"hi\"\n");
  EXPECT_EQ(t.csv(), "quantity,value\nvolume [m3],10000\n\"a, b\",\"say \"\"hi\"\"\"\n");
}

TEST(Svg, EscapesTextAndDrawsPolylines) {
  EXPECT_EQ(xml_escape("a<b & \"c\">"), "a&lt;b &amp; &quot;c&quot;&gt;");
  SvgCanvas c(200, 100, 0, 1, 0, 1, true);
  c.polyline({{0, 0}, {1, 1}}, {});
  c.text({0.5, 0.5}, "B & T <m>");
  const std::string svg = c.str();
  EXPECT_EQ(svg.rfind("<?xml", 0), 0u);
  EXPECT_NE(svg.find("<polyline"), std::string::npos);
  EXPECT_NE(svg.find("B &amp; T &lt;m&gt;"), std::string::npos);
  EXPECT_EQ(svg.find("B & T"), std::string::npos);
  EXPECT_NE(svg.find("</svg>"), std::string::npos);
}

}  // namespace
}  // namespace seastrip::io
