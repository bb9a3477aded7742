// A case's hull made ready (workflow/prepared_case.hpp) with the datum of its
// draft and KG (`loading.datum`), and the messages that point to the cause of
// a bad offset table; a hull built here with a dome below its baseline.
#include <gtest/gtest.h>

#include <fmt/format.h>
#include <limits>
#include <map>
#include <random>
#include <regex>
#include <set>
#include <string>
#include <vector>

#include "seastrip/core/error.hpp"
#include "seastrip/workflow/case_file.hpp"
#include "seastrip/workflow/prepared_case.hpp"
#include "seastrip/workflow/run.hpp"
#include "seastrip/workflow/validity.hpp"
#include "temp_dir.hpp"

namespace seastrip::workflow {
namespace {

using testing::TempDir;

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

// A 100 x 10 x 8 m box (stations at x = 0, 30, 70, 100) whose stations at
// x = 40 and 60 carry a 2 x 2 m dome below the baseline.
std::string domed_box(bool reversed_last = false) {
  std::string t = "seastrip-offsets 1\n";
  const std::string plain = "0 0\n0 5\n8 5\n", domed = "-2 0\n-2 1\n0 1\n0 5\n8 5\n";
  for (const char* x : {"0", "30"}) t += std::string("station ") + x + "\n" + plain;
  for (const char* x : {"40", "60"}) t += std::string("station ") + x + "\n" + domed;
  t += "station 70\n" + plain;
  t += "station 100\n" + (reversed_last ? std::string("8 5\n0 5\n0 0\n") : plain);
  return t;
}

TEST(PreparedCase, BaselineDatumFloatsTheDomedHullAtItsDesignDraft) {
  const TempDir dir;
  dir.write("domed.offsets", domed_box());
  const auto base = dir.write("base.yaml", "hull: {offsets: domed.offsets}\n"
                                           "loading: {datum: baseline, draft: 6.0, kg: 4.0}\n");
  const auto low = dir.write("low.yaml", "hull: {offsets: domed.offsets}\nloading: {draft: 6.0, kg: 4.0}\n");
  const PreparedCase b = prepare_case(read_case_file(base));
  const PreparedCase l = prepare_case(read_case_file(low));
  // 100 x 10 x 6 plus the dome (80 m^3 between x = 40 and 60, a pyramid of
  // 40/3 m^3 to each plain neighbour) against 100 x 10 x 4 plus the dome.
  const double dome = 80.0 + 2.0 * 40.0 / 3.0;
  EXPECT_NEAR(b.from_mesh.volume, 6000.0 + dome, 1e-6);
  EXPECT_NEAR(l.from_mesh.volume, 4000.0 + dome, 1e-6);
  EXPECT_NEAR(b.from_mesh.kg, 4.0, 1e-12);
  EXPECT_NEAR(b.from_mesh.centre_of_gravity.z(), -2.0, 1e-12);  // 4 m above the baseline, 6 m below the waterline
  EXPECT_NEAR(l.from_mesh.centre_of_gravity.z(), -2.0, 1e-12);  // 4 m above the dome's bottom, at 4 m draft
  // Both say what the dome does to the draft, and where it is.
  auto has = [](const PreparedCase& pc, const std::string& part) {
    for (const auto& w : pc.warnings)
      if (contains(w, part)) return true;
    return false;
  };
  EXPECT_TRUE(has(b, "2 m below its baseline")) << ::testing::PrintToString(b.warnings);
  EXPECT_TRUE(has(l, "give loading.datum: baseline")) << ::testing::PrintToString(l.warnings);
  EXPECT_TRUE(has(l, "between x = 40 and 60 m")) << ::testing::PrintToString(l.warnings);
}

TEST(PreparedCase, DatumKeyIsChecked) {
  const TempDir dir;
  const auto path = dir.write("c.yaml", "hull: {offsets: x.offsets}\nloading: {datum: keel, draft: 6.0, kg: 4.0}\n");
  const InputError e = testing::expect_input_error([&] { read_case_file(path); });
  EXPECT_TRUE(contains(e.what(), "loading.datum")) << e.what();
  EXPECT_TRUE(contains(e.what(), "lowest_point, baseline")) << e.what();
}

TEST(PreparedCase, AStationGivenDeckToKeelSaysThePointsSeemReversed) {
  const TempDir dir;
  dir.write("domed.offsets", domed_box(true));
  const auto path = dir.write("c.yaml", "hull: {offsets: domed.offsets}\nloading: {draft: 6.0, kg: 4.0}\n");
  const InputError e = testing::expect_input_error([&] { prepare_case(read_case_file(path)); });
  EXPECT_TRUE(contains(e.what(), "domed.offsets")) << e.what();
  EXPECT_TRUE(contains(e.what(), "station 6 (x = 100 m)")) << e.what();
  EXPECT_TRUE(contains(e.what(), "seem reversed")) << e.what();
}

TEST(Warnings, RepeatsPerFrequencyCollapseWithTheirCountAndRange) {
  const std::vector<std::string> in{
      "a radius of gyration is missing",
      "strip 3 at x = -80.5 m: Ursell-Tasai: multipole series not converged at omega = 1.2 rad/s (K M_s = 3.1) with 70 "
      "multipoles; last relative change 2e-05",
      "strip 3 at x = -80.5 m: Lewis form: sigma = 0.4000 is below the least area coefficient",
      "strip 4 at x = -76.1 m: Ursell-Tasai: multipole series not converged at omega = 2.5 rad/s (K M_s = 6.3) with 70 "
      "multipoles; last relative change 3.1e-05",
      "strip 9 at x = -50 m: Ursell-Tasai: multipole series not converged at omega = 0.9 rad/s (K M_s = 1.9) with 70 "
      "multipoles; last relative change 1e-05",
      "strip 4 at x = -76.1 m: Lewis form: sigma = 0.4100 is below the least area coefficient",
      "close-fit: a section at omega = 1 rad/s is odd",  // one of its kind: kept as it is
  };
  const std::vector<std::string> out = collapse_repeated_warnings(in);
  ASSERT_EQ(out.size(), 5u) << ::testing::PrintToString(out);
  EXPECT_EQ(out[0], in[0]);
  EXPECT_EQ(out[1], in[1] + " [and 2 more like it: 3 in all, at omega = 0.9 to 2.5 rad/s, at 3 strips between x = -80.5 "
                            "and -50 m]");
  EXPECT_EQ(out[2], in[2]);  // not per frequency: every strip's own
  EXPECT_EQ(out[3], in[5]);
  EXPECT_EQ(out[4], in[6]);
  // Nothing to collapse: unchanged.
  const std::vector<std::string> plain{in[0], in[2], in[1]};
  EXPECT_EQ(collapse_repeated_warnings(plain), plain);
}

// What the collapse reads from a warning, with std::regex for the three patterns
// as it was first written (the library now scans them by hand, for speed): the
// reference the hand scan must reproduce exactly, character for character.
ScannedWarning scan_by_regex(const std::string& w) {
  static const std::regex omega_re(R"(omega = ([-+]?[0-9.]+(?:[eE][-+]?[0-9]+)?))");
  static const std::regex strip_re(R"(^strip ([0-9]+) at x = ([-+]?[0-9.]+(?:[eE][-+]?[0-9]+)?) m: )");
  static const std::regex number_re(R"([-+]?[0-9]+(?:\.[0-9]*)?(?:[eE][-+]?[0-9]+)?)");
  ScannedWarning out;
  std::smatch omega, strip;
  if (!std::regex_search(w, omega, omega_re)) return out;
  out.omega = omega[1].str();
  std::string body = w;
  if (std::regex_search(w, strip, strip_re)) {
    out.strip = strip[1].str();
    out.x = strip[2].str();
    body = strip.suffix().str();
  }
  out.family = std::regex_replace(body, number_re, "#");
  return out;
}

TEST(Warnings, CollapseScansNumbersAsTheRegexDid) {
  // Warnings put together at random from the pieces where a hand scan of the
  // patterns could part from the regex: signs without digits, "1.", ".5",
  // "1.2.3", exponents with and without digits ("1e", "1e+", "7E+09"), a
  // number glued to a word, "omega = " without a number before one with it, a
  // strip prefix broken in each of its parts, bytes beyond ASCII.
  const std::vector<std::string> numbers{"1",  "12.5", "-0.75", "+3",   "1.",  ".5",    "1.2.3", "2e-05", "1e",
                                         "1e+", "7E+09", "-",   "+.e5", "0.0", "-1.5e-3", "3.1e+2x", "9e9e9"};
  const std::vector<std::string> words{"close-fit: section under-resolved at ", "omega = ", "omega =", " rad/s", ": ",
                                       "N", " panels", "x", "e", "E", "\xce\xbb/120", " (K M_s = ", ")", "omega = -",
                                       "; last relative change ", " with ", "strip "};
  const std::vector<std::string> prefixes{"",
                                          "strip {} at x = {} m: ",
                                          "strip {} at x = {}m: ",
                                          "strip  at x = {} m: ",
                                          "strip {} at x= {} m: ",
                                          " strip {} at x = {} m: "};
  std::mt19937 rng(20261218);
  auto pick = [&](const std::vector<std::string>& v) { return v[std::uniform_int_distribution<std::size_t>(0, v.size() - 1)(rng)]; };
  std::vector<std::string> warnings;
  for (int n = 0; n < 3000; ++n) {
    std::string w = fmt::format(fmt::runtime(pick(prefixes)), std::uniform_int_distribution<int>(1, 40)(rng), pick(numbers));
    // Few shapes of sentence, so that families form and the counts and ranges are compared too.
    const int shape = std::uniform_int_distribution<int>(0, 5)(rng);
    if (shape < 3) {
      w += fmt::format("close-fit: section under-resolved at omega = {} rad/s: {} panels", pick(numbers), pick(numbers));
    } else {
      for (int k = std::uniform_int_distribution<int>(1, 8)(rng); k > 0; --k) w += pick(words) + pick(numbers);
    }
    warnings.push_back(std::move(w));
  }
  // Every field of every warning as the regex reads it; and the collapse of
  // them all forms families (the numbers picked include some stod cannot read,
  // "-" and "+.e5", which the collapse throws on: those are left out of it).
  std::vector<std::string> readable;
  for (const std::string& w : warnings) {
    const ScannedWarning expected = scan_by_regex(w);
    const ScannedWarning scanned = scan_warning(w);
    EXPECT_EQ(scanned.omega, expected.omega) << w;
    EXPECT_EQ(scanned.strip, expected.strip) << w;
    EXPECT_EQ(scanned.x, expected.x) << w;
    EXPECT_EQ(scanned.family, expected.family) << w;
    try {
      collapse_repeated_warnings({w});
      readable.push_back(w);
    } catch (const std::exception&) {
    }
  }
  ASSERT_GT(readable.size(), 2000u);
  ASSERT_LT(collapse_repeated_warnings(readable).size(), readable.size());  // some families collapsed
}

TEST(Validity, FlagsNameTheLowEncounterFrequencyAndTheShortWaves) {
  // The 100 x 20 x 5 m box in 10 strips (10 m each) at 5 m/s. The floor of
  // |omega_e| is 0.2 sqrt(g / 100 m) = 0.0626 rad/s.
  const TempDir dir;
  const std::string box = std::string(SEASTRIP_SOURCE_DIR) + "/hulls/box-100x20x5/box.stl";
  const auto path = dir.write("c.yaml", "hull: {mesh: " + box + "}\nloading: {draft: 5.0, kg: 5.0, gyration: {roll: 7, "
                                        "pitch: 25, yaw: 25}}\nanalysis: {method: halfcircle, strips: 10, omega: [0.3, "
                                        "2.0, 2.75], headings_deg: [180, 45, 0], speeds: [0.0, 5.0]}\n");
  const CaseRun run = run_case(path);
  const ValidityFlags v = validity_flags(run);
  ASSERT_EQ(v.size(), 2u);
  ASSERT_EQ(v[0].size(), 3u);
  ASSERT_EQ(v[0][0].size(), 3u);
  using Flags = std::vector<std::string>;
  // Long waves (lambda 685 m) at rest: nothing.
  EXPECT_EQ(v[0][0][0], Flags{});
  // omega 2 rad/s: lambda 15.4 m < 3 strips, at every speed and heading.
  EXPECT_EQ(v[0][0][1], Flags{"wave_shorter_than_3_strips"});
  // Following seas at 5 m/s, omega 2: omega_e = 2 - 4 x 5 / 9.81 = -0.039.
  EXPECT_EQ(v[1][2][1], (Flags{"encounter_frequency_below_limit", "wave_shorter_than_3_strips"}));
  // 45 deg at 5 m/s, omega 2.75: omega_e = 2.75 - 7.5625 x 5 cos 45 / 9.81 = 0.024, oblique.
  EXPECT_EQ(v[1][1][2], (Flags{"encounter_frequency_below_limit", "horizontal_modes_without_restoring",
                               "wave_shorter_than_3_strips"}));
  // Head seas at speed: omega_e grows, only the short wave.
  EXPECT_EQ(v[1][0][2], Flags{"wave_shorter_than_3_strips"});
}

}  // namespace
}  // namespace seastrip::workflow
