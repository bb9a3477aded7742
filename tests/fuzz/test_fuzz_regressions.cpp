// The findings of the fuzz campaigns (README "Fuzzing"), one file each under
// tests/data/fuzz/<target>/, run through the same entry point as the
// libFuzzer harness of that target (fuzz/targets.hpp). Each input that once
// crashed, hung, leaked, returned NaN or gave an error without its file must
// now end in the clean error its sibling <input>.expected holds (a part of
// the message; the message must also begin with the input's name), or be
// accepted if the .expected file says "accepted".
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "targets.hpp"

namespace seastrip::fuzz {
namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string trimmed(std::string s) {
  while (!s.empty() && (s.back() == '\n' || s.back() == '\r' || s.back() == ' ')) s.pop_back();
  return s;
}

TEST(FuzzRegressions, EveryFindingEndsInItsCleanError) {
  const fs::path root = fs::path(SEASTRIP_TEST_DATA) / "fuzz";
  int inputs = 0;
  for (const std::string& target : target_names()) {
    const fs::path dir = root / target;
    if (!fs::is_directory(dir)) continue;
    for (const auto& entry : fs::directory_iterator(dir)) {
      const fs::path input = entry.path();
      if (input.extension() == ".expected") continue;
      SCOPED_TRACE(input.string());
      const fs::path expected_file = input.string() + ".expected";
      ASSERT_TRUE(fs::exists(expected_file)) << "no " << expected_file.filename() << " beside the input";
      const std::string expected = trimmed(slurp(expected_file));
      const std::string source = input.filename().string();
      std::string message;
      try {
        message = run_target(target, slurp(input), source);
      } catch (const ContractViolation& e) {
        ADD_FAILURE() << "broken contract: " << e.what();
        continue;
      }
      ++inputs;
      if (expected == "accepted") {
        EXPECT_EQ(message, "") << "refused: " << message;
      } else {
        EXPECT_EQ(message.rfind(source + ":", 0), 0u) << message;
        EXPECT_NE(message.find(expected), std::string::npos) << "got: " << message << "\nexpected a part: " << expected;
      }
    }
  }
  EXPECT_GT(inputs, 0) << "no regression inputs under " << root;
}

}  // namespace
}  // namespace seastrip::fuzz
