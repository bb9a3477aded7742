// Frank close-fit (close_fit.hpp) against published numbers.
//
// Validation data (copied to tests/data with their source lines):
//  - semicircle_heave_ursell_multipole_computed.csv: Ursell (1949) multipole
//    solution, converged to ~1e-5;
//  - semicircle_sway_vugts1968_digitized.csv: Vugts (1968) theory curve, digitized
//    from plots (1-3% reading error);
//  - rectangle_infinite_fluid_added_mass_CA.csv: DNV-RP-H103 Table A-1 rectangle.

#include <gtest/gtest.h>

#include "reference_table.hpp"

#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include "seastrip/section/lewis.hpp"
#include "section_shapes.hpp"

namespace {

using namespace closefit_test;

// Rows of a reference CSV as text cells.
std::vector<std::vector<std::string>> read_csv(const std::string& name) { return test::read_table(name).rows; }

// a33 and b33 of a semicircle of radius 1 against the multipole reference for
// 0.05 <= KR <= 3, each within `bound` (relative); returns the worst error.
double ursell_heave_error(const CloseFit& cf, const Section& semicircle_section, double bound) {
  const double R = 1.0, A = 0.5 * pi * R * R;
  const auto panels = cf.prepare(semicircle_section);
  double worst = 0.0;
  for (const auto& row : read_csv("semicircle_heave_ursell_multipole_computed.csv")) {
    const double KR = std::stod(row[0]);
    if (KR < 0.05 || KR > 3.0) continue;
    const double omega = std::sqrt(KR * env.g / R);
    const auto c = cf.solve(panels, omega, env)->coefficients();
    const double a33 = c.a33 / (env.rho * A);
    const double b33 = c.b33 / (env.rho * A) * std::sqrt(R / env.g);
    const double ea = std::abs(a33 / std::stod(row[2]) - 1.0), eb = std::abs(b33 / std::stod(row[3]) - 1.0);
    worst = std::max({worst, ea, eb});
    EXPECT_LT(ea, bound) << "KR " << KR << " a33 " << a33 << " vs " << row[2];
    EXPECT_LT(eb, bound) << "KR " << KR << " b33 " << b33 << " vs " << row[3];
  }
  return worst;
}

TEST(CloseFitValidation, SemicircleHeaveAgainstUrsellMultipoles) {
  // 1%: docs/design.md#accuracy-targets; 64 panels on the half reach < 0.5% everywhere
  // (the reference itself is converged to 1e-5, so all of it is ours).
  const double worst = ursell_heave_error(close_fit(64), semicircle(1.0), 0.01);
  RecordProperty("worst_relative_error", std::to_string(worst));
}

TEST(CloseFitValidation, SemicircleHeaveAgainstUrsellMultipolesAtTheDefaults) {
  // The default options (CloseFitOptions{}: 32 panels, raised with the frequency
  // to 120 per wavelength up to 64) on the semicircle as `seastrip section
  // --semicircle` makes it (64 points on the half): within 0.5% of Ursell for
  // 0.05 <= KR <= 3, where 32 fixed panels gave 1.6% in b33 at KR = 3.
  const double worst = ursell_heave_error(CloseFit{}, semicircle(1.0, 64), 0.005);
  RecordProperty("worst_relative_error", std::to_string(worst));
}

TEST(CloseFitValidation, LidKeepsHeaveAccurateEitherSideOfTheIrregularFrequency) {
  // Why the lid is on at every frequency, not only near the interior problem's
  // eigenvalues (docs/performance.md, "The lid below the first irregular
  // frequency"): the semicircle's first symmetric irregular frequency is at
  // KR = 1.819 (where the lid-free a33 jumps, at 32, 64 and 128 panels alike;
  // above the bound 1.713 of the 2R x R rectangle around it), and the lid-free
  // solve is already off 10% either side of it, at the reference's KR = 1.6
  // and 2.0 (b33 0.76% and 1.3% at the defaults), where the lid's stays within
  // the 0.5% of the test above (0.30%, 0.28%). Further down the lid-free a33
  // is the further from Ursell from KR 0.3 to 1.4, and the two differ by up to
  // 3e-3 (a22 at KR 1): a lid switched off below some bound would buy 22% of a
  // solve (bench_closefit, WithoutLid) with a jump of that size in every
  // coefficient curve, which the encounter grid interpolates across.
  const double R = 1.0, A = 0.5 * pi * R * R;
  const Section s = semicircle(R, 64);
  CloseFitOptions lid_free_options;
  lid_free_options.suppress_irregular_frequencies = false;
  const CloseFit with_lid{}, lid_free(lid_free_options);
  const auto with_lid_panels = with_lid.prepare(s), lid_free_panels = lid_free.prepare(s);
  int rows = 0;
  for (const auto& row : read_csv("semicircle_heave_ursell_multipole_computed.csv")) {
    const double KR = std::stod(row[0]);
    if (!(std::abs(KR - 1.6) < 1e-9 || std::abs(KR - 2.0) < 1e-9)) continue;
    ++rows;
    const double omega = std::sqrt(KR * env.g / R);
    auto b33_error = [&](const CloseFit& cf, const auto& panels) {
      const double b33 = cf.solve(panels, omega, env)->coefficients().b33 / (env.rho * A) * std::sqrt(R / env.g);
      return std::abs(b33 / std::stod(row[3]) - 1.0);
    };
    EXPECT_LT(b33_error(with_lid, with_lid_panels), 0.005) << "KR " << KR;
    EXPECT_GT(b33_error(lid_free, lid_free_panels), 0.007) << "KR " << KR;
  }
  EXPECT_EQ(rows, 2);
}

TEST(CloseFitValidation, SemicircleSwayAgainstVugts) {
  // Vugts' theory curve, digitized: 1-3% reading error. A reading error is a
  // distance on the plot, so the tolerance is 3% of the value with a floor of
  // 0.03 in the plotted non-dimensional units (2-3% of the axes' full scale,
  // ~1.3 for a22 and ~0.9 for b22), where the curves run near zero.
  const double R = 1.0, A = 0.5 * pi * R * R;
  const CloseFit cf = close_fit(64);
  const auto panels = cf.prepare(semicircle(R));
  int checked = 0;
  for (const auto& row : read_csv("semicircle_sway_vugts1968_digitized.csv")) {
    if (row[1] != "theory" || (row[0] != "a22" && row[0] != "b22")) continue;
    const double omega_nd = std::stod(row[2]);
    const double KR = omega_nd * omega_nd;
    if (KR < 0.05 || KR > 3.0) continue;
    const double omega = omega_nd * std::sqrt(env.g / R);
    const auto c = cf.solve(panels, omega, env)->coefficients();
    const double value = row[0] == "a22" ? c.a22 / (env.rho * A) : c.b22 / (env.rho * A) * std::sqrt(R / env.g);
    const double ref = std::stod(row[3]);
    EXPECT_LT(std::abs(value - ref), std::max(0.03 * std::abs(ref), 0.03)) << row[0] << " at " << omega_nd;
    ++checked;
  }
  EXPECT_GT(checked, 20);
}

TEST(CloseFitValidation, RectangleHighFrequencyHeaveAgainstDnv) {
  // At omega -> inf the free surface is phi = 0, so the half-immersed section is
  // half of its double body, a B x 2T rectangle in unbounded fluid moving across
  // its B side: a33(inf) = C_A rho pi (B/2)^2 / 2 with a/b = B/(2T) (DNV-RP-H103
  // Table A-1, DNV's C_A as recalled in the CSV, agreeing with its independent
  // panel column within 0.6%). 1%: docs/design.md#accuracy-targets; corners clustered.
  const auto rows = read_csv("rectangle_infinite_fluid_added_mass_CA.csv");
  std::map<double, double> ca;
  for (const auto& row : rows) ca[std::stod(row[0])] = std::stod(row[1]);
  for (auto [B, T] : {std::pair{2.0, 1.0}, std::pair{4.0, 1.0}, std::pair{2.0, 2.0}}) {
    const double a_over_b = B / (2.0 * T);
    ASSERT_TRUE(ca.count(a_over_b)) << a_over_b;
    const auto c = close_fit(64).infinite_frequency(rectangle(B, T), env);
    const double expected = 0.5 * ca[a_over_b] * env.rho * pi * 0.25 * B * B;
    EXPECT_NEAR(c.a33 / expected, 1.0, 0.01) << "B/T " << B / T;
  }
}

// Lewis' error on rectangles, reported: the infinite-frequency heave added mass
// C_A = a33(inf) / (rho pi (B/2)^2 / 2) of a B x T rectangle by Lewis' closed form
// (the Lewis form of the same B, T and sigma = 1, which has no corners: it rounds
// the bilges off and so always comes out low) and by close-fit (128 panels), against
// DNV-RP-H103 Table A-1 (a/b = B/2T, CSV above, values as recalled; its independent
// panel column beside it). Printed as a table for the README.
//  - close-fit: within 1% of both columns for every row (the 1% of docs/design.md#accuracy-targets; measured
//    worst at B/T = 0.2, where the deep thin section's corners converge slowest:
//    -0.36% against the panel column, -0.88% against DNV's recalled 2.23);
//  - Lewis: its error against the panel column is pinned to the measured value to
//    0.2 percentage points (a closed form: a change is a change of the formula),
//    and it must stay an underestimate.
TEST(CloseFitValidation, RectangleLewisErrorAgainstDnv) {
  // B/T and Lewis' measured error [%] against the panel column.
  const std::map<double, double> lewis_error{{20.0, -7.5}, {10.0, -8.9}, {4.0, -7.8}, {2.0, -5.3},
                                             {1.0, -5.4},  {0.4, -11.9}, {0.2, -19.1}};
  const auto rows = read_csv("rectangle_infinite_fluid_added_mass_CA.csv");
  const LewisSectionModel lewis;
  const CloseFit cf = close_fit(128);
  std::string table = "  B/T   C_A DNV  C_A panel  Lewis   (err)   close-fit (err)\n";
  for (const auto& row : rows) {
    const double a_over_b = std::stod(row[0]), dnv = std::stod(row[1]), panel = std::stod(row[2]);
    const double T = 1.0, B = 2.0 * a_over_b * T;
    const Section s = rectangle(B, T);
    const double unit = 0.5 * env.rho * pi * 0.25 * B * B;
    const double ca_lewis = lewis.infinite_frequency(s, env).a33 / unit;
    const double ca_cf = cf.infinite_frequency(s, env).a33 / unit;
    const double e_lewis = 100.0 * (ca_lewis / panel - 1.0), e_cf = 100.0 * (ca_cf / panel - 1.0);
    char line[160];
    std::snprintf(line, sizeof line, "%5.1f   %5.2f    %6.4f    %6.4f  (%+5.1f%%)  %6.4f (%+5.2f%%)\n", B / T, dnv, panel,
                  ca_lewis, e_lewis, ca_cf, e_cf);
    table += line;
    SCOPED_TRACE(line);
    EXPECT_NEAR(ca_cf / panel, 1.0, 0.01);
    EXPECT_NEAR(ca_cf / dnv, 1.0, 0.01);
    ASSERT_TRUE(lewis_error.count(B / T)) << B / T;
    EXPECT_NEAR(e_lewis, lewis_error.at(B / T), 0.2);
    EXPECT_LT(ca_lewis, ca_cf);
  }
  std::printf("%s", table.c_str());
  RecordProperty("rectangle_table", table);
}

}  // namespace
