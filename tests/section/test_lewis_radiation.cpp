// Ursell-Tasai radiation coefficients of Lewis forms (lewis.cpp).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "seastrip/section/lewis.hpp"
#include "test_lewis_support.hpp"

namespace seastrip {
namespace {

constexpr double pi = std::numbers::pi;

// Semicircle R = 5 m: omega from KR = omega^2 R / g.
struct Semicircle {
  double R = 5.0;
  Environment env;
  LewisForm form = semicircle_form(5.0);
  double omega(double KR) const { return std::sqrt(KR * env.g / R); }
  double mass() const { return env.rho * pi * R * R / 2.0; }  // rho A
  double b_scale() const { return mass() / std::sqrt(R / env.g); }
};

// Validation: tests/data/semicircle_heave_ursell_multipole_computed.csv
// (Ursell 1949 method, 40-60 multipoles, converged to ~1e-5). The brief asks
// for 1% over 0.05 <= KR <= 3; the computed reference is good to 1e-5, so we
// hold a tighter 2e-4 (relative to the larger of a33_nd, b33_nd at that KR,
// since b33 is small at both ends) and 1% on the wave ratio below 0.05.
TEST(UrsellTasai, SemicircleHeaveMatchesUrsell) {
  const Semicircle s;
  const test::Table t = test::read_table("semicircle_heave_ursell_multipole_computed.csv");
  int checked = 0;
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    const double KR = t.number(i, "KR");
    const LewisRadiation r = solve_ursell_tasai(s.form, s.omega(KR), s.env);
    const double a = r.coefficients.a33 / s.mass(), b = r.coefficients.b33 / s.b_scale();
    const double a_ref = t.number(i, "a33_nd"), b_ref = t.number(i, "b33_nd");
    const double scale = std::max(std::abs(a_ref), std::abs(b_ref));
    SCOPED_TRACE(testing::Message() << "KR = " << KR);
    if (KR >= 0.05 && KR <= 3.0) {
      EXPECT_TRUE(r.converged) << r.last_change;
      EXPECT_NEAR(a, a_ref, 2e-4 * scale);
      EXPECT_NEAR(b, b_ref, 2e-4 * scale);
      EXPECT_NEAR(r.heave_wave_ratio, t.number(i, "wave_ratio"), 2e-4);
      ++checked;
    } else {
      EXPECT_NEAR(a, a_ref, 1e-2 * scale);
      EXPECT_NEAR(b, b_ref, 1e-2 * scale);
    }
  }
  EXPECT_GE(checked, 18);
}

// Validation: tests/data/semicircle_sway_vugts1968_digitized.csv, Vugts'
// (1968) potential-theory curves read off his plots (1-3% reading error, the
// CSV header). Tolerance: 3% of the curve's peak (a22 ~1.3, b22 ~0.76), since
// the reading error is in the plot's units, not relative to small values.
TEST(UrsellTasai, SemicircleSwayMatchesVugts) {
  const Semicircle s;
  const test::Table t = test::read_table("semicircle_sway_vugts1968_digitized.csv");
  int checked = 0;
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    if (t.rows[i][1] != "theory") continue;
    const double w = std::stod(t.rows[i][2]);
    if (w < 0.1) continue;  // omega -> 0 tested separately below
    const double value = std::stod(t.rows[i][3]);
    const double omega = w * std::sqrt(s.env.g / s.R);
    const LewisRadiation r = solve_ursell_tasai(s.form, omega, s.env);
    SCOPED_TRACE(testing::Message() << t.rows[i][0] << " omega_nd = " << w);
    if (t.rows[i][0] == "a22") {
      EXPECT_NEAR(r.coefficients.a22 / s.mass(), value, 0.03 * 1.3);
      ++checked;
    } else if (t.rows[i][0] == "b22") {
      EXPECT_NEAR(r.coefficients.b22 / s.b_scale(), value, 0.03 * 0.76);
      ++checked;
    } else if (t.rows[i][0] == "wave_ratio") {
      EXPECT_NEAR(r.sway_wave_ratio, value, 0.03 * 1.7);
      ++checked;
    }
  }
  EXPECT_GE(checked, 80);
}

// Exact limits (Ursell 1949; reference README): heave a33(inf) = rho pi R^2/2,
// sway a22(0) = rho pi R^2/2 (rigid lid); a circle rolling about its centre
// moves no water. The approach to the limits is slow (a33 - a33(inf) ~ 1/KR,
// a22(0) with a K log K correction), hence the extrapolation distances.
TEST(UrsellTasai, SemicircleLimits) {
  const Semicircle s;
  {
    const LewisRadiation r = solve_ursell_tasai(s.form, s.omega(200.0), s.env);
    EXPECT_NEAR(r.coefficients.a33 / s.mass(), 1.0, 0.02);
    EXPECT_LT(r.coefficients.b33 / s.b_scale(), 1e-3);
  }
  {
    const LewisRadiation r = solve_ursell_tasai(s.form, s.omega(1e-4), s.env);
    EXPECT_NEAR(r.coefficients.a22 / s.mass(), 1.0, 1e-3);
    EXPECT_LT(r.coefficients.b22 / s.b_scale(), 1e-6);
  }
  for (double KR : {0.1, 1.0, 3.0}) {
    const LewisRadiation r = solve_ursell_tasai(s.form, s.omega(KR), s.env);
    EXPECT_NEAR(r.coefficients.a44, 0.0, 1e-10 * s.mass() * s.R * s.R);
    EXPECT_NEAR(r.coefficients.b44, 0.0, 1e-10 * s.mass() * s.R * s.R);
    EXPECT_NEAR(r.coefficients.a24, 0.0, 1e-10 * s.mass() * s.R);
    EXPECT_NEAR(r.coefficients.b24, 0.0, 1e-10 * s.mass() * s.R);
  }
}

}  // namespace
}  // namespace seastrip
