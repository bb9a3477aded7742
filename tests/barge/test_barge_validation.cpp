// The barge closed form against independent numbers (label `validation`).
#include <gtest/gtest.h>

#include "reference_table.hpp"

#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "seastrip/barge/added_mass.hpp"
#include "seastrip/barge/barge.hpp"

namespace seastrip {
namespace {

// Rows of a reference CSV: '#' source line and the header skipped.
// Rows of a reference CSV as numbers.
std::vector<std::vector<double>> read_csv(const std::string& name) {
  const test::Table t = test::read_table(name);
  std::vector<std::vector<double>> rows;
  for (std::size_t i = 0; i < t.rows.size(); ++i) rows.push_back(t.numbers(i));
  return rows;
}

TEST(BargeValidation, DnvTableAgreesWithTheIndependentPanelComputation) {
  // tests/data/rectangle_infinite_fluid_added_mass_CA.csv (copied from
  // the project's reference data with its source line): DNV-RP-H103 Table A-1
  // 'Rectangle' as recalled, and a 1600-panel constant-source computation.
  // The file states the two agree within 0.6%; the library's constexpr table
  // must do the same (a typo in it would not). Tolerance 0.6% for that reason.
  const auto rows = read_csv("rectangle_infinite_fluid_added_mass_CA.csv");
  ASSERT_EQ(rows.size(), 7u);
  for (const auto& r : rows) {
    const double ca = dnv_rectangle_added_mass_coefficient(r[0]).value;
    EXPECT_NEAR(ca, r[1], 1e-12) << "a/b " << r[0];          // the DNV column itself
    EXPECT_NEAR(ca / r[2], 1.0, 0.006) << "a/b " << r[0];    // the panel column
  }
}

TEST(BargeValidation, RadiatedWaveDampingMatchesUrsellsSemicircle) {
  // Seed eq. 3.39, b33 = rho g^2 A^2 / w^3, against Ursell's (1949) multipole
  // solution for the heaving semicircle: tests/data/semicircle_heave_ursell_multipole_computed.csv
  // gives b33 and the radiated-wave ratio A independently (converged ~1e-5).
  // In its units, b33_nd = b33 / (rho pi R^2/2) sqrt(R/g) = 2 A^2 / (pi KR^{3/2}).
  // The wave ratio is printed to 5 decimals (0.01933 at KR = 0.01, i.e. 2.6e-4
  // relative, doubled by the square): tolerance 1e-3 relative.
  const auto rows = read_csv("semicircle_heave_ursell_multipole_computed.csv");
  ASSERT_GT(rows.size(), 20u);
  const double R = 5.0;
  const Environment env{1025.0, 9.81};
  BargeParticulars p;
  p.length = 1.0;  // one metre of section: damping per unit length
  p.breadth = 2.0 * R;
  p.draft = R;
  p.kg = R;
  p.roll_gyration = R;
  const Barge barge(p, {}, env);
  for (const auto& r : rows) {
    const double kr = r[0], b33_nd = r[3], wave_ratio = r[4];
    const double omega = std::sqrt(kr * env.g / R);
    const double b33 = barge.heave_oscillator(DampingSpec::radiated_wave(wave_ratio), omega).damping();
    const double nd = b33 / (env.rho * std::numbers::pi * R * R / 2.0) * std::sqrt(R / env.g);
    EXPECT_NEAR(nd / b33_nd, 1.0, 1e-3) << "KR " << kr;
  }
}

}  // namespace
}  // namespace seastrip
