// Ursell-Tasai radiation coefficients of Lewis forms (lewis.cpp).
#include <gtest/gtest.h>

#include <boost/math/quadrature/gauss_kronrod.hpp>
#include <cmath>
#include <numbers>

#include "seastrip/section/lewis.hpp"
#include "reference_table.hpp"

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
// (Ursell 1949 method, 40-60 multipoles, converged to ~1e-5). docs/design.md#accuracy-targets asks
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


// Lewis forms across the (H0, sigma) plane and the frequency range of ships
// (K M_s up to ~5).
struct Case {
  double h0, sigma;
};
const Case lewis_cases[] = {{0.5, 0.7}, {1.0, 0.6}, {1.5, 0.9}, {2.5, 0.98}, {4.0, 0.8}};

double mode_scale(double a, double b, double omega) { return std::max(std::abs(a), std::abs(b) / omega); }

// Energy: the damping equals the energy the radiated waves carry away,
// b = rho g^2 A^2 / omega^3 (Newman 1977 sec. 6.18; the seed's eq. 3.39), with A
// taken from the far-field wave term while b comes from the near-field pressure
// integral: two independent routes through the solution. Reciprocity
// a24 = a42, b24 = b42 (Newman 1977 sec. 4.13). Tolerance 3e-4 of the mode's
// size: the truncation leaves ~1e-5 (tolerance 5e-6 on the change), and the
// far-field amplitude, a single coefficient, converges a little more slowly.
TEST(UrsellTasai, LewisEnergyAndReciprocity) {
  const Environment env;
  for (const Case& cs : lewis_cases) {
    const LewisForm f = fit_lewis_form(2.0 * cs.h0 * 4.0, 4.0, cs.sigma);
    for (double KMs : {0.05, 0.3, 1.0, 2.0, 4.0}) {
      const double omega = std::sqrt(KMs * env.g / f.scale);
      const LewisRadiation r = solve_ursell_tasai(f, omega, env);
      const SectionCoefficients& c = r.coefficients;
      SCOPED_TRACE(testing::Message() << "H0 " << cs.h0 << " sigma " << cs.sigma << " K Ms " << KMs);
      const double e = env.rho * env.g * env.g / (omega * omega * omega);
      const double s2 = mode_scale(c.a22, c.b22, omega) * omega, s3 = mode_scale(c.a33, c.b33, omega) * omega;
      const double s4 = mode_scale(c.a44, c.b44, omega) * omega;
      EXPECT_NEAR(c.b22, e * r.sway_wave_ratio * r.sway_wave_ratio, 3e-4 * s2);
      EXPECT_NEAR(c.b33, e * r.heave_wave_ratio * r.heave_wave_ratio, 3e-4 * s3);
      EXPECT_NEAR(c.b44, e * r.roll_wave_ratio * r.roll_wave_ratio, 3e-4 * s4);
      const double s24 = std::sqrt(mode_scale(c.a22, c.b22, omega) * mode_scale(c.a44, c.b44, omega));
      EXPECT_NEAR(c.a24, r.a42, 3e-4 * s24);
      EXPECT_NEAR(c.b24, r.b42, 3e-4 * s24 * omega);
      EXPECT_TRUE(r.converged) << r.last_change;
      EXPECT_GT(c.b22, 0.0);
      EXPECT_GT(c.b33, 0.0);
      EXPECT_GE(c.b44, 0.0);
    }
  }
}

// Extreme forms (B/T = 20, a barge; B/T = 0.3, a keel-like section): a zero
// of dQ/dvarsigma lies close to the unit circle (|varsigma| ~ 0.89 for H0 = 10),
// the series converges slowly and the solver takes its second pass (up to 70
// multipoles). Energy within 1e-3 of the mode's size (measured 1e-4 .. 5e-5).
TEST(UrsellTasai, ExtremeFormsStayConsistent) {
  const Environment env;
  for (double h0 : {10.0, 0.15}) {
    const LewisForm f = fit_lewis_form(2.0 * h0 * 2.0, 2.0, 0.9);
    for (double KMs : {0.05, 0.5, 2.0}) {
      const double omega = std::sqrt(KMs * env.g / f.scale);
      const LewisRadiation r = solve_ursell_tasai(f, omega, env);
      const SectionCoefficients& c = r.coefficients;
      const double e = env.rho * env.g * env.g / (omega * omega * omega);
      SCOPED_TRACE(testing::Message() << "H0 " << h0 << " K Ms " << KMs);
      EXPECT_GT(r.multipoles, 40);
      EXPECT_NEAR(c.b22, e * r.sway_wave_ratio * r.sway_wave_ratio, 1e-3 * mode_scale(c.a22, c.b22, omega) * omega);
      EXPECT_NEAR(c.b33, e * r.heave_wave_ratio * r.heave_wave_ratio, 1e-3 * mode_scale(c.a33, c.b33, omega) * omega);
    }
  }
}

// Damping vanishes for omega -> 0 (the body moves too slowly to make waves;
// sway and heave) and, for heave, omega -> inf (the pressure of short waves does
// not reach the bottom): below 2% of the mode's peak over 0.01 <= K M_s <= 40 at
// K M_s = 1e-6 and (heave) 40. Sway damping falls only as omega^-3 at high
// frequency (its wave ratio tends to the piston wavemaker's 2), not tested there.
TEST(UrsellTasai, LewisDampingVanishesAtBothEnds) {
  const Environment env;
  for (const Case& cs : lewis_cases) {
    const LewisForm f = fit_lewis_form(2.0 * cs.h0 * 4.0, 4.0, cs.sigma);
    auto at = [&](double KMs) { return solve_ursell_tasai(f, std::sqrt(KMs * env.g / f.scale), env).coefficients; };
    double peak22 = 0.0, peak33 = 0.0;
    for (double KMs = 0.01; KMs < 40.0; KMs *= 1.3) {
      const SectionCoefficients c = at(KMs);
      peak22 = std::max(peak22, c.b22);
      peak33 = std::max(peak33, c.b33);
    }
    SCOPED_TRACE(testing::Message() << "H0 " << cs.h0 << " sigma " << cs.sigma);
    EXPECT_LT(at(1e-6).b22, 0.02 * peak22);
    EXPECT_LT(at(1e-6).b33, 0.02 * peak33);
    EXPECT_LT(at(40.0).b33, 0.02 * peak33);
  }
}

// Kramers-Kronig: a(omega) - a(inf) = (2/pi) PV int_0^inf b(nu) / (nu^2 - omega^2) d nu
// (Ogilvie 1964; the causality of the impulse response), with a(inf) from the
// closed forms of lewis_infinite_frequency, so this checks those as well. The
// principal value is taken by subtracting b(omega): the remaining integrand is
// smooth and is integrated by Gauss-Kronrod on [0, omega] and [omega, N], plus
// b(omega) PV int_0^N d nu/(nu^2 - omega^2) = b(omega) ln((N - omega)/(N + omega))/(2 omega).
// Tail: N = 5 sqrt(g/M_s) (K M_s = 25), beyond which the heave and roll damping are
// < 1e-4 of their peak; sway damping decays slowly: its wave ratio tends to a
// constant (a Lewis form is wall-sided at the waterline: a piston wavemaker at
// high frequency), so b ~ b(N) (N/nu)^3 and the tail adds b(N)/(4N) (1 + 2/3 (omega/N)^2),
// here ~2.5e-3 of a22; we add it for every mode. Tolerance 1e-3 of |a(omega)|: the
// tail model and the ~1e-5 accuracy of b under the 1/(nu^2 - omega^2) weight.
TEST(UrsellTasai, KramersKronig) {
  const Environment env;
  const LewisForm f = fit_lewis_form(15.0, 5.0, 0.9);
  const SectionCoefficients inf = lewis_infinite_frequency(f, env);
  const double N = 5.0 * std::sqrt(env.g / f.scale);
  const double omega = std::sqrt(env.g / f.scale);  // K M_s = 1
  const SectionCoefficients c = solve_ursell_tasai(f, omega, env).coefficients;
  struct Mode {
    const char* name;
    double SectionCoefficients::*a;
    double SectionCoefficients::*b;
  };
  for (const Mode m : {Mode{"22", &SectionCoefficients::a22, &SectionCoefficients::b22},
                       Mode{"33", &SectionCoefficients::a33, &SectionCoefficients::b33},
                       Mode{"44", &SectionCoefficients::a44, &SectionCoefficients::b44},
                       Mode{"24", &SectionCoefficients::a24, &SectionCoefficients::b24}}) {
    const double bw = c.*(m.b);
    auto g = [&](double nu) { return (solve_ursell_tasai(f, nu, env).coefficients.*(m.b) - bw) / (nu * nu - omega * omega); };
    using GK = boost::math::quadrature::gauss_kronrod<double, 15>;
    const double I = GK::integrate(g, 0.0, omega, 4, 1e-6) + GK::integrate(g, omega, N, 6, 1e-6);
    const double bN = solve_ursell_tasai(f, N, env).coefficients.*(m.b);
    const double tail = bN / (4.0 * N) * (1.0 + 2.0 / 3.0 * omega * omega / (N * N));
    const double kk = 2.0 / pi * (I + bw * std::log((N - omega) / (N + omega)) / (2.0 * omega) + tail);
    EXPECT_NEAR(c.*(m.a) - inf.*(m.a), kk, 1e-3 * std::abs(c.*(m.a))) << m.name;
  }
}

// Convergence with the number of multipoles M (plain series, no
// extrapolation): the error falls as 1/M^2 (ratio e(M)/e(2M) ~ 4), which is
// what the Richardson step assumes; and the extrapolated value at M = 16 is
// better than the plain one at M = 40. Reference: the converged solver.
TEST(UrsellTasai, ConvergenceWithMultipoles) {
  const Environment env;
  const LewisForm f = fit_lewis_form(12.0, 4.0, 0.85);
  const double omega = std::sqrt(env.g / f.scale);
  UrsellTasaiOptions fine;
  fine.tolerance = 1e-7;
  fine.max_multipoles = 60;
  const SectionCoefficients ref = solve_ursell_tasai(f, omega, env, fine).coefficients;
  auto plain = [&](int m, bool extrapolate) {
    UrsellTasaiOptions o;
    o.min_multipoles = o.max_multipoles = m;
    o.extrapolate = extrapolate;
    return solve_ursell_tasai(f, omega, env, o).coefficients;
  };
  const double e10 = std::abs(plain(10, false).a33 - ref.a33), e20 = std::abs(plain(20, false).a33 - ref.a33);
  const double e40 = std::abs(plain(40, false).a33 - ref.a33);
  EXPECT_GT(e10 / e20, 3.0);
  EXPECT_LT(e10 / e20, 5.0);
  EXPECT_GT(e20 / e40, 3.0);
  EXPECT_LT(e20 / e40, 5.0);
  EXPECT_LT(std::abs(plain(16, true).a33 - ref.a33), e40);
  EXPECT_LT(std::abs(plain(16, true).b22 - ref.b22), std::abs(plain(40, false).b22 - ref.b22));
}

}  // namespace
}  // namespace seastrip
