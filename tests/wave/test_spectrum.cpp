// Wave spectra and cos^2s spreading (lib/seastrip/wave/spectrum.hpp).
#include <gtest/gtest.h>

#include <boost/math/quadrature/gauss_kronrod.hpp>
#include <boost/math/special_functions/gamma.hpp>
#include <boost/math/tools/minima.hpp>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <utility>
#include <vector>

#include "seastrip/core/error.hpp"
#include "seastrip/wave/spectrum.hpp"

namespace seastrip {
namespace {

constexpr double kPi = std::numbers::pi;

// Independent of the library's own quadrature for the JONSWAP normalisation: a
// different rule (Gauss-Kronrod 31 points) on different pieces (split at the peak).
template <class F>
double integral(F f, double a, double b) {
  return boost::math::quadrature::gauss_kronrod<double, 31>::integrate(f, a, b, 15, 1e-12);
}

template <class S>
double moment_by_quadrature(const S& s, double peak, int n) {
  auto f = [&](double w) { return std::pow(w, n) * s(w); };
  return integral(f, 0.0, peak) + integral(f, peak, std::numeric_limits<double>::infinity());
}

// The grid a seakeeping run uses: 0.05 .. 5 rad/s, 400 points, finer at low
// frequency (quadratic spacing), i.e. deliberately non-uniform.
Eigen::ArrayXd seakeeping_grid() {
  const Eigen::ArrayXd t = Eigen::ArrayXd::LinSpaced(400, 0.0, 1.0);
  return 0.05 + 4.95 * (0.4 * t + 0.6 * t.square());
}

double trapezoid(const Eigen::ArrayXd& x, const Eigen::ArrayXd& y) {
  const Eigen::Index n = x.size();
  return 0.5 * ((x.tail(n - 1) - x.head(n - 1)) * (y.tail(n - 1) + y.head(n - 1))).sum();
}

std::vector<std::pair<const char*, WaveSpectrum>> all_spectra() {
  return {
      {"PM Hs 3 Tp 9", PiersonMoskowitz(3.0, 9.0)},
      {"JONSWAP Hs 4 Tp 10 gamma 3.3", Jonswap(4.0, 10.0)},
      {"JONSWAP Hs 2 Tp 7 gamma 7", Jonswap(2.0, 7.0, 7.0)},
      {"Bretschneider Hs 2.5 T1 7", Bretschneider::from_t1(2.5, 7.0)},
      {"Bretschneider Hs 2.5 Tz 6", Bretschneider::from_tz(2.5, 6.0)},
      {"Ochi-Hubble swell 1.5 m 14 s + sea 3 m 8 s",
       OchiHubble({1.5, 14.0, 3.0}, {3.0, 8.0, 1.2})},
      // Torsethaugen on both sides of Tpf = 6.6 Hs^(1/3), at Tpf itself, swell dominated at
      // 20 s and beyond the upper clamp Tu = 25 s. Wind seas with Tp of 5-6 s are left out
      // here: their omega^-4 tail puts ~1% of m0 above the grid's 5 rad/s (see
      // TorsethaugenTailAboveTheGridIsTheOmegaToTheMinus4Tail).
      {"Torsethaugen Hs 5 Tp 10 (wind)", Torsethaugen(5.0, 10.0)},
      {"Torsethaugen Hs 4 Tp 8 (wind)", Torsethaugen(4.0, 8.0)},
      {"Torsethaugen Hs 8 Tp 12 (wind)", Torsethaugen(8.0, 12.0)},
      {"Torsethaugen Hs 4 Tp = Tpf", Torsethaugen(4.0, Torsethaugen::fully_developed_period(4.0))},
      {"Torsethaugen Hs 3 Tp 16 (swell)", Torsethaugen(3.0, 16.0)},
      {"Torsethaugen Hs 2 Tp 20 (swell)", Torsethaugen(2.0, 20.0)},
      {"Torsethaugen Hs 10 Tp 15 (swell)", Torsethaugen(10.0, 15.0)},
      {"Torsethaugen Hs 4 Tp 30 (swell, eps_u clamped)", Torsethaugen(4.0, 30.0)},
  };
}

TEST(Spectrum, ZerothMomentIsHsSquaredOver16ByQuadrature) {
  // Analytic normalisation (PM, Bretschneider, Ochi-Hubble) or the constructor's
  // quadrature (JONSWAP), checked by another quadrature to 1e-9: far tighter than the
  // issue's 0.5% because nothing but rounding and quadrature error is left.
  for (const auto& [name, spectrum] : all_spectra()) {
    const double hs = significant_wave_height(spectrum);
    const double m0 = std::visit([](const auto& s) { return moment_by_quadrature(s, 0.7, 0); }, spectrum);
    EXPECT_NEAR(m0, hs * hs / 16.0, 1e-9 * hs * hs / 16.0) << name;
  }
}

TEST(Spectrum, ZerothMomentOnASeakeepingGridWithinHalfAPercent) {
  // docs/design.md#accuracy-targets: m0 = Hs^2/16 within 0.5% on a reasonable grid. What is lost is the tail
  // above 5 rad/s (~1.25 (omega_p/5)^4 of m0 for the omega^-5 tail, <= 1.3e-3 for
  // Tp = 6 s), the Ochi-Hubble swell's part below 0.05 rad/s (nil) and the trapezoid's
  // O(h^2) error at the peak.
  const Eigen::ArrayXd omega = seakeeping_grid();
  for (const auto& [name, spectrum] : all_spectra()) {
    const double hs = significant_wave_height(spectrum);
    const double m0 = trapezoid(omega, evaluate(spectrum, omega));
    EXPECT_NEAR(m0 / (hs * hs / 16.0), 1.0, 5e-3) << name;
  }
}

TEST(Spectrum, PeakIsAtTp) {
  // Brent's minimiser on -S over [0.5, 2] omega_p; it locates a smooth maximum to
  // ~sqrt(eps) relative, hence 1e-6.
  auto peak_of = [](const auto& s, double wp) {
    auto neg = [&](double w) { return -s(w); };
    return boost::math::tools::brent_find_minima(neg, 0.5 * wp, 2.0 * wp, 40).first;
  };
  const PiersonMoskowitz pm(3.0, 9.0);
  EXPECT_NEAR(peak_of(pm, pm.peak_frequency()), 2.0 * kPi / 9.0, 1e-6 * 2.0 * kPi / 9.0);
  for (double gamma : {1.0, 2.0, 3.3, 7.0}) {
    const Jonswap j(4.0, 10.0, gamma);
    EXPECT_NEAR(peak_of(j, j.peak_frequency()), 2.0 * kPi / 10.0, 1e-6 * 2.0 * kPi / 10.0) << gamma;
  }
  const auto b = Bretschneider::from_tz(2.5, 6.0);
  EXPECT_NEAR(peak_of(b, 2.0 * kPi / b.tp()), 2.0 * kPi / b.tp(), 1e-6 * 2.0 * kPi / b.tp());
  // One Ochi-Hubble component alone peaks at its modal frequency, for any lambda.
  for (double lambda : {0.5, 1.0, 3.0, 6.0}) {
    const OchiHubble oh({2.0, 12.0, lambda}, {0.0, 6.0, 1.0});
    EXPECT_NEAR(peak_of(oh, 2.0 * kPi / 12.0), 2.0 * kPi / 12.0, 1e-6 * 2.0 * kPi / 12.0) << lambda;
  }
}

TEST(Spectrum, JonswapWithGammaOneIsPiersonMoskowitz) {
  const PiersonMoskowitz pm(3.0, 9.0);
  const Jonswap j(3.0, 9.0, 1.0);
  // gamma^anything = 1, so the quadrature must return A = 1: to its tolerance 1e-12.
  EXPECT_NEAR(j.normalisation(), 1.0, 1e-11);
  for (double w = 0.1; w < 4.0; w += 0.05) EXPECT_NEAR(j(w), pm(w), 1e-11 * pm(w) + 1e-300) << w;
}

TEST(Spectrum, JonswapNormalisationAgreesWithDnvApproximation) {
  // DNV-RP-C205 3.5.5.3 gives A = 1 - 0.287 ln(gamma) as an approximation. Measured
  // here (sigma 0.07/0.09): exact/approx - 1 = +0.33% (gamma 1.5), +0.22% (2), -0.24% (3.3),
  // -0.0003% (5), +1.78% (7), +7.4% (10). So 0.5% up to gamma = 5 (a wrong sigma or
  // peak factor in the library would move A by several percent), and beyond that the
  // approximation visibly drifts, which is why the library integrates.
  for (double gamma : {1.5, 2.0, 3.3, 5.0}) {
    const Jonswap j(1.0, 10.0, gamma);
    EXPECT_NEAR(j.normalisation() / Jonswap::approximate_normalisation(gamma), 1.0, 5e-3) << gamma;
  }
  const Jonswap steep(1.0, 10.0, 7.0);
  EXPECT_GT(steep.normalisation() / Jonswap::approximate_normalisation(7.0) - 1.0, 0.01);
}

TEST(Spectrum, BretschneiderPeriodsAndIttcConstants) {
  // Periods by quadrature of the spectrum itself (1e-9: quadrature only).
  const auto b = Bretschneider::from_t1(2.0, 7.5);
  const double wp = 2.0 * kPi / b.tp();
  const double m0 = moment_by_quadrature(b, wp, 0);
  const double m1 = moment_by_quadrature(b, wp, 1);
  const double m2 = moment_by_quadrature(b, wp, 2);
  EXPECT_NEAR(2.0 * kPi * m0 / m1, 7.5, 1e-9 * 7.5);
  EXPECT_NEAR(2.0 * kPi * std::sqrt(m0 / m2), b.tz(), 1e-9 * b.tz());
  const auto z = Bretschneider::from_tz(2.0, b.tz());
  EXPECT_NEAR(z.t1(), 7.5, 1e-12 * 7.5);
  // ITTC (1978): A = 173 Hs^2 / T1^4, B = 691 / T1^4. The published constants are
  // rounded to three significant figures, hence 0.3%.
  const double t1 = b.t1();
  const double a_coeff = 0.3125 * std::pow(wp, 4) * std::pow(t1, 4);  // A T1^4 / Hs^2
  const double b_coeff = 1.25 * std::pow(wp, 4) * std::pow(t1, 4);    // B T1^4
  EXPECT_NEAR(a_coeff / 173.0, 1.0, 3e-3);
  EXPECT_NEAR(b_coeff / 691.0, 1.0, 3e-3);
  EXPECT_NEAR(Bretschneider::t1_over_tp(), 0.772, 1e-3);
  EXPECT_NEAR(Bretschneider::tz_over_tp(), 0.710, 1e-3);
}

TEST(Spectrum, OchiHubbleWithLambdaOneIsPiersonMoskowitz) {
  const PiersonMoskowitz pm(3.0, 9.0);
  const OchiHubble oh({3.0, 9.0, 1.0}, {0.0, 5.0, 1.0});
  EXPECT_DOUBLE_EQ(oh.hs(), 3.0);
  for (double w = 0.2; w < 4.0; w += 0.1) EXPECT_NEAR(oh(w), pm(w), 1e-12 * pm(w)) << w;
}

TEST(Spectrum, EvaluateOnAnArrayMatchesPointValues) {
  const Eigen::ArrayXd omega = seakeeping_grid();
  const WaveSpectrum s = Jonswap(3.0, 8.0, 2.0);
  const Eigen::ArrayXd values = evaluate(s, omega);
  const Jonswap& j = std::get<Jonswap>(s);
  for (Eigen::Index i = 0; i < omega.size(); ++i) EXPECT_EQ(values[i], j(omega[i]));
  EXPECT_EQ(evaluate(s, Eigen::ArrayXd::Zero(1))[0], 0.0);
}

TEST(Spectrum, RejectsNonsense) {
  EXPECT_THROW(PiersonMoskowitz(3.0, 0.0), Error);
  EXPECT_THROW(Jonswap(3.0, 9.0, 0.5), Error);
  EXPECT_THROW(OchiHubble({1.0, 10.0, 0.0}, {1.0, 5.0, 1.0}), Error);
  EXPECT_THROW(CosineSpreading(0.0, 0.0), Error);
  EXPECT_THROW(Torsethaugen(-1.0, 10.0), Error);
  EXPECT_THROW(Torsethaugen(3.0, 0.0), Error);
}

// ---- Torsethaugen -------------------------------------------------------------------

TEST(Torsethaugen, PartitionMatchesThePublishedFormulas) {
  // Torsethaugen & Haver (2004), ISOPE 2004-JSC-193, Table 1, evaluated by the tests of
  // 4Subsea's waveresponse-python (class Torsethaugen); quoted there to 10 digits, so 2e-10.
  // Tpf = 6.6 Hs^(1/3), Tl = 2 sqrt(Hs).
  EXPECT_NEAR(Torsethaugen::fully_developed_period(1.0), 6.6, 1e-12);
  EXPECT_NEAR(Torsethaugen::fully_developed_period(8.0), 13.2, 1e-12);
  EXPECT_NEAR(Torsethaugen::lower_period(1.0), 2.0, 1e-12);
  EXPECT_NEAR(Torsethaugen::lower_period(4.0), 4.0, 1e-12);
  EXPECT_NEAR(Torsethaugen::lower_period(9.0), 6.0, 1e-12);
  EXPECT_NEAR(Torsethaugen(8.0, 10.0).tpf(), 13.2, 1e-12);
  struct Case {
    double hs, tp;
    bool wind;
    double eps;  // eps_l or eps_u; NaN where the source gives only r
    double r;    // rw or rs; NaN where the source gives only eps
  };
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const Case cases[] = {
      {1.0, 5.0, true, 0.3478260869, 0.8849065436},
      {2.0, 5.0, true, 0.6042368556, 0.7696424130},
      {6.0, 10.0, true, 0.2809404141, 0.9187812581},
      {1.0, 1.0, true, nan, 0.7054946916},  // Tp < Tl = 2: eps_l held at 1
      {1.0, 10.0, false, 0.1847826086, 0.8737129595},
      {5.0, 15.0, false, 0.2708265828, 0.7770615582},
      {10.0, 15.0, false, 0.0724191191, 0.9773571191},
      {10.0, 26.0, false, nan, 0.6000059781},  // Tp > Tu = 25: eps_u held at 1
  };
  for (const Case& c : cases) {
    const Torsethaugen t(c.hs, c.tp);
    EXPECT_EQ(t.wind_dominated(), c.wind) << c.hs << " " << c.tp;
    if (!std::isnan(c.eps)) {
      EXPECT_NEAR(t.epsilon(), c.eps, 2e-10) << c.hs << " " << c.tp;
    }
    EXPECT_NEAR(t.primary_ratio(), c.r, 2e-10) << c.hs << " " << c.tp;
    // The parts carry the same split: H1 = r Hs, H2 = Hs sqrt(1 - r^2), so H1^2 + H2^2 = Hs^2.
    EXPECT_NEAR(t.primary().hs, c.r * c.hs, 2e-10 * c.hs);
    EXPECT_NEAR(t.secondary().hs, c.hs * std::sqrt(1.0 - c.r * c.r), 1e-9 * c.hs);
    EXPECT_EQ(t.primary().tp, c.tp);
    EXPECT_EQ(t.secondary().gamma, 1.0);
    EXPECT_EQ(&t.wind_sea(), c.wind ? &t.primary() : &t.secondary());
  }
  EXPECT_NEAR(Torsethaugen(1.0, 1.0).epsilon(), 1.0, 0.0);
  EXPECT_NEAR(Torsethaugen(10.0, 26.0).epsilon(), 1.0, 0.0);
  // Secondary periods (Table 1): swell at Tpf + 2 s; wind sea at 6.6 H2^(1/3).
  const Torsethaugen wind(6.0, 10.0);
  EXPECT_NEAR(wind.swell().tp, Torsethaugen::fully_developed_period(6.0) + 2.0, 1e-12);
  const Torsethaugen swell(5.0, 15.0);
  EXPECT_NEAR(swell.wind_sea().tp, 6.6 * std::cbrt(swell.wind_sea().hs), 1e-12);
  // Peak enhancement, Table 1, with g = 9.81: wind 35 (2 pi H1/(g Tp^2))^(6/7);
  // swell 35 (2 pi Hs/(g Tpf^2))^(6/7) (1 + 6 eps_u).
  const double g = 9.81;
  EXPECT_NEAR(wind.primary().gamma,
              35.0 * std::pow(2.0 * kPi * wind.primary().hs / (g * 100.0), 6.0 / 7.0), 1e-12);
  EXPECT_NEAR(swell.primary().gamma,
              35.0 * std::pow(2.0 * kPi * 5.0 / (g * std::pow(swell.tpf(), 2)), 6.0 / 7.0) *
                  (1.0 + 6.0 * swell.epsilon()),
              1e-12);
}

TEST(Torsethaugen, GammaBelowOneIsClampedAndTheModelsLimitsAreWarned) {
  // Hs 1 at Tp = Tpf = 6.6 s: 35 (2 pi / (9.81 6.6^2))^(6/7) = 0.94 < 1.
  const Torsethaugen low(1.0, 6.6);
  EXPECT_EQ(low.primary().gamma, 1.0);
  EXPECT_EQ(low.normalisation(), 1.0);
  EXPECT_TRUE(low.warnings().empty());
  EXPECT_TRUE(Torsethaugen(5.0, 10.0).warnings().empty());
  EXPECT_EQ(Torsethaugen(1.0, 1.0).warnings().size(), 1U);   // Tp < Tl
  EXPECT_EQ(Torsethaugen(4.0, 30.0).warnings().size(), 1U);  // Tp > Tu
  // A calm sea is zero everywhere, not NaN.
  const Torsethaugen calm(0.0, 8.0);
  EXPECT_EQ(calm(0.8), 0.0);
  EXPECT_EQ(significant_wave_height(WaveSpectrum(calm)), 0.0);
}

TEST(Torsethaugen, ZerothMomentOutsideTheGridCases) {
  // The cases all_spectra() leaves out (short wind seas, Tp below Tl, gamma of 12-18) by
  // quadrature to 1e-9, like the other spectra: exact normalisation leaves quadrature only.
  for (auto [hs, tp] : {std::pair{1.0, 5.0}, {4.0, 5.0}, {4.0, 6.0}, {1.0, 1.0}, {10.0, 26.0}, {0.5, 5.0}}) {
    const Torsethaugen t(hs, tp);
    EXPECT_NEAR(moment_by_quadrature(t, 2.0 * kPi / tp, 0), hs * hs / 16.0, 1e-9 * hs * hs / 16.0) << hs << " " << tp;
  }
}

TEST(Torsethaugen, PaperNormalisationLeavesM0OneToThreePercentHigh) {
  // The paper's G0 = 3.26 and A_gamma = (1 + 1.1 [ln gamma]^1.19)/gamma against the exact
  // ones this library uses. m0 with the paper's constants, relative to Hs^2/16, is
  //   (3.26 / G0) (A_paper / A_exact H1^2 + H2^2) / Hs^2,  G0 = 4 / Gamma(3/4) = 3.2642.
  // Measured: 1.0246 (Hs 5 Tp 10), 1.0234 (4, 8), 1.0295 (8, 12); the 0.1% of G0 and the
  // A_gamma fit's 3% near gamma = 2 are why the library normalises exactly. Checked to 5e-4
  // (the fourth digit quoted); a changed shape or sigma in the library would move A by more.
  const double g0 = 4.0 / std::tgamma(0.75);
  EXPECT_NEAR(g0, Torsethaugen::paper_g0, 5e-3);
  auto paper_m0_ratio = [g0](const Torsethaugen& t) {
    const double h1 = t.primary().hs, h2 = t.secondary().hs;
    const double a = Torsethaugen::paper_normalisation(t.primary().gamma) / t.normalisation();
    return Torsethaugen::paper_g0 / g0 * (a * h1 * h1 + h2 * h2) / (t.hs() * t.hs());
  };
  EXPECT_NEAR(paper_m0_ratio(Torsethaugen(5.0, 10.0)), 1.0246, 5e-4);
  EXPECT_NEAR(paper_m0_ratio(Torsethaugen(4.0, 8.0)), 1.0234, 5e-4);
  EXPECT_NEAR(paper_m0_ratio(Torsethaugen(8.0, 12.0)), 1.0295, 5e-4);
  // gamma = 1: both A are 1 and only G0's 0.13% is left.
  EXPECT_NEAR(paper_m0_ratio(Torsethaugen(1.0, 6.6)), Torsethaugen::paper_g0 / g0, 1e-12);
}

TEST(Torsethaugen, TailAboveTheGridIsTheOmegaToTheMinus4Tail) {
  // The paper's parts fall off as omega^-4, not omega^-5: above omega_c a part holds
  // P(3/4, (omega_p/omega_c)^4) ~ (G0/3) (omega_p/omega_c)^3 of its m0 (regularised incomplete
  // gamma; the peak factor is 1 that far out). For a 5 s wind sea that is 1.4% beyond the
  // seakeeping grid's 5 rad/s. Grid m0 plus that tail gives Hs^2/16 back to the trapezoid's
  // error at the peak: measured +3.0e-3 (Hs 4 Tp 5, gamma 3.7, where the grid has ~8 points
  // per sigma omega_p), +1.5e-3 (4, 6), +1.0e-3 (1, 5), <= 3e-4 for the others; so the
  // 0.5%. Without the tail the 5 s seas miss by 0.6-1.3%, beyond it.
  const Eigen::ArrayXd omega = seakeeping_grid();
  for (auto [hs, tp] : {std::pair{1.0, 5.0}, {4.0, 5.0}, {4.0, 6.0}, {5.0, 10.0}, {2.0, 20.0}}) {
    const Torsethaugen t(hs, tp);
    double tail = 0.0;
    for (const TorsethaugenPart* p : {&t.primary(), &t.secondary()}) {
      tail += p->hs * p->hs / 16.0 * boost::math::gamma_p(0.75, std::pow(2.0 * kPi / p->tp / 5.0, 4));
    }
    const double m0 = trapezoid(omega, evaluate(WaveSpectrum(t), omega));
    EXPECT_NEAR((m0 + tail) / (hs * hs / 16.0), 1.0, 5e-3) << hs << " " << tp;
  }
  const Torsethaugen short_sea(1.0, 5.0);
  EXPECT_GT(1.0 - trapezoid(omega, evaluate(WaveSpectrum(short_sea), omega)) / (1.0 / 16.0), 1e-2);
}

// Maximiser of s on [lo, hi] by Brent (to ~sqrt(eps) relative).
template <class S>
double maximum_on(const S& s, double lo, double hi) {
  auto neg = [&](double w) { return -s(w); };
  return boost::math::tools::brent_find_minima(neg, lo, hi, 40).first;
}

TEST(Torsethaugen, TotalPeaksAtTp) {
  // Each part peaks at its own omega_p exactly; the total's maximum moves by the other part's
  // slope there over the primary's curvature. Measured: -1.6e-3 (Hs 6 Tp 10, the swell part's
  // rising flank), +1.5e-5 (Hs 3 Tp 16), +4e-7 (Hs 10 Tp 26); so 3e-3 and 1e-4. An omega^-5
  // shape or a misplaced peak factor would put it off by several percent.
  const double w_wind = 2.0 * kPi / 10.0;
  EXPECT_NEAR(maximum_on(Torsethaugen(6.0, 10.0), 0.8 * w_wind, 1.25 * w_wind) / w_wind, 1.0, 3e-3);
  for (auto [hs, tp] : {std::pair{3.0, 16.0}, {10.0, 26.0}}) {
    const double wp = 2.0 * kPi / tp;
    EXPECT_NEAR(maximum_on(Torsethaugen(hs, tp), 0.8 * wp, 1.25 * wp) / wp, 1.0, 1e-4) << hs << " " << tp;
  }
}

TEST(Torsethaugen, MixedSeaHasBothPeaks) {
  // Wind dominated Hs 4 Tp 6 (swell part 2.67 m at 12.48 s) and swell dominated Hs 2 Tp 20
  // (wind sea 1.60 m at 7.72 s): a local maximum inside +-20% of each part's peak frequency,
  // i.e. higher than both ends of that bracket. Measured offsets from omega_pj: wind case
  // 2e-3 (sea) and 2e-4 (swell), swell case 1e-5 (swell) and 1.2% (the sea peak sits on the
  // swell's omega^-4 tail), hence 0.5% and 2%.
  struct Case {
    double hs, tp, tolerance_secondary;
  };
  for (const Case& c : {Case{4.0, 6.0, 5e-3}, Case{2.0, 20.0, 2e-2}}) {
    const Torsethaugen t(c.hs, c.tp);
    ASSERT_GT(t.secondary().hs, 0.5 * t.primary().hs);
    int k = 0;
    for (const TorsethaugenPart* p : {&t.primary(), &t.secondary()}) {
      const double wp = 2.0 * kPi / p->tp;
      const double lo = 0.8 * wp, hi = 1.2 * wp;
      const double w = maximum_on(t, lo, hi);
      EXPECT_GT(t(w), t(lo));
      EXPECT_GT(t(w), t(hi));
      EXPECT_NEAR(w / wp, 1.0, k++ == 0 ? 5e-3 : c.tolerance_secondary) << c.hs << " " << c.tp;
    }
  }
}

TEST(Torsethaugen, AtTpfItIsOneSinglePeakedPart) {
  // Tp = Tpf: eps = 0, r = 1, H2 = 0 on either side; what is left is one part with
  // gamma = 35 (2 pi Hs/(g Tpf^2))^(6/7) (both branches' formulas agree there). Written out
  // here independently and normalised by this file's own quadrature; 1e-9 is that
  // quadrature's accuracy.
  const double hs = 8.0;
  const double tpf = 6.6 * std::cbrt(hs);
  const Torsethaugen t(hs, tpf);
  EXPECT_EQ(t.secondary().hs, 0.0);
  const double gamma = 35.0 * std::pow(2.0 * kPi * hs / (9.81 * tpf * tpf), 6.0 / 7.0);
  ASSERT_GT(gamma, 1.5);
  EXPECT_NEAR(t.primary().gamma, gamma, 1e-12 * gamma);
  const double wp = 2.0 * kPi / tpf;
  auto shape = [&](double w) {
    const double r4 = std::pow(wp / w, 4);
    const double sigma = w <= wp ? 0.07 : 0.09;
    return r4 * std::exp(-r4) * std::pow(gamma, std::exp(-0.5 * std::pow((w - wp) / (sigma * wp), 2)));
  };
  const double area = integral(shape, 0.0, wp) + integral(shape, wp, std::numeric_limits<double>::infinity());
  for (double w = 0.2; w < 3.0; w += 0.05) {
    EXPECT_NEAR(t(w), hs * hs / 16.0 * shape(w) / area, 1e-9 * t(w)) << w;
  }
  EXPECT_NEAR(maximum_on(t, 0.8 * wp, 1.25 * wp) / wp, 1.0, 1e-6);
  // Approaching Tpf from either side the secondary vanishes like |Tp - Tpf| and the spectrum
  // converges to the one above: a jump in gamma or in the split between the wind and swell
  // branches would show here. H2/Hs ~ 1.5 eps_l (below) or 3 eps_u (above), eps ~ 1.1-1.8 dTp/Tpf.
  double previous = 1.0;
  for (double d : {1e-1, 1e-2, 1e-3, 1e-4}) {
    for (double side : {-1.0, 1.0}) {
      const Torsethaugen near(hs, tpf * (1.0 + side * d));
      EXPECT_LT(near.secondary().hs / hs, 6.0 * d) << d << " " << side;
      EXPECT_LT(near.secondary().hs / hs, previous);
      double worst = 0.0;
      for (double w = 0.2; w < 3.0; w += 0.01) worst = std::max(worst, std::abs(near(w) - t(w)));
      EXPECT_LT(worst / t(wp), 50.0 * d) << d << " " << side;
    }
    previous = Torsethaugen(hs, tpf * (1.0 + d)).secondary().hs / hs;
  }
}

// ---- spreading ----------------------------------------------------------------------

TEST(Spreading, IntegratesToOne) {
  // Gamma-function normalisation against quadrature, split at the peak; 1e-10 is
  // the quadrature's tolerance with margin (a wrong C(s) is off by O(1)).
  for (double s : {0.5, 1.0, 2.0, 4.5, 15.0, 75.0, 500.0, 5000.0}) {
    const CosineSpreading d(s, 0.3);
    const double total = integral(d, 0.3 - kPi, 0.3) + integral(d, 0.3, 0.3 + kPi);
    EXPECT_NEAR(total, 1.0, 1e-10) << s;
  }
  // Hand-worked: s = 1, D = cos^2(theta/2) / pi; s = 2, C = Gamma(3)/(2 sqrt(pi) Gamma(2.5)) = 4/(3 pi).
  EXPECT_NEAR(CosineSpreading(1.0, 0.0).normalisation(), 1.0 / kPi, 1e-15);
  EXPECT_NEAR(CosineSpreading(2.0, 0.0).normalisation(), 4.0 / (3.0 * kPi), 1e-15);
  // Periodic: the mean direction may be given outside [-pi, pi].
  EXPECT_NEAR(CosineSpreading(3.0, 0.2)(0.5), CosineSpreading(3.0, 0.2 + 2.0 * kPi)(0.5), 1e-14);
}

TEST(Spreading, WeightsSumToOneAndApproachTheMidpointRule) {
  // 24 headings round the circle: the bins cover it, so nothing is renormalised
  // (captured = 1 to quadrature accuracy), and for a broad spreading each weight is
  // D(theta_j) dtheta + O(dtheta^3) (midpoint rule on a bin of 15 deg).
  const Eigen::ArrayXd headings = Eigen::ArrayXd::LinSpaced(24, 0.0, 23.0 * kPi / 12.0);
  const CosineSpreading d(2.0, kPi);
  const DirectionalWeights w = direction_weights(d, headings);
  EXPECT_NEAR(w.weights.sum(), 1.0, 1e-14);
  EXPECT_NEAR(w.captured, 1.0, 1e-10);
  const double dtheta = kPi / 12.0;
  for (Eigen::Index j = 0; j < headings.size(); ++j) {
    // Midpoint error dtheta^3/24 |D''|: D = 4/(3 pi) cos^4(phi/2) has |D''| <= 4/(3 pi)
    // = 0.42 (at the peak), so <= 3.1e-4; 1e-3 is that with margin.
    EXPECT_NEAR(w.weights[j], d(headings[j]) * dtheta, 1e-3) << j;
  }
  // Half the circle (head to following seas on one side): weights sum to 1 after
  // renormalisation, and what was captured is the spreading's mass in those bins.
  const Eigen::ArrayXd half = Eigen::ArrayXd::LinSpaced(13, 0.0, kPi);
  const DirectionalWeights hw = direction_weights(CosineSpreading(1.0, kPi / 2.0), half);
  EXPECT_NEAR(hw.weights.sum(), 1.0, 1e-14);
  // Bins span [-7.5, 187.5] deg; D = cos^2((theta - pi/2)/2)/pi integrates there to
  // (theta + sin(theta - pi/2))/(2 pi) evaluated between the ends.
  auto primitive = [](double t) { return (t + std::sin(t - kPi / 2.0)) / (2.0 * kPi); };
  EXPECT_NEAR(hw.captured, primitive(kPi + kPi / 24.0) - primitive(-kPi / 24.0), 1e-10);
}

TEST(Spreading, NarrowSpreadingPutsAllWeightOnTheMeanHeading) {
  const Eigen::ArrayXd headings = Eigen::ArrayXd::LinSpaced(24, 0.0, 23.0 * kPi / 12.0);
  const double mean = 10.0 * kPi / 12.0;  // 150 deg, one of the headings
  double previous = 0.0;
  for (double s : {1.0, 10.0, 100.0, 1000.0, 1e4, 1e5}) {
    const DirectionalWeights w = direction_weights(CosineSpreading(s, mean), headings);
    EXPECT_GE(w.weights[10], previous) << s;  // saturates at 1 to rounding
    previous = w.weights[10];
  }
  // s = 1e5: D ~ exp(-s phi^2/4), mass beyond the bin edge 7.5 deg is erfc(20.7) ~ 0.
  EXPECT_NEAR(previous, 1.0, 1e-12);
  const DirectionalWeights one = long_crested(mean);
  EXPECT_EQ(one.weights.size(), 1);
  EXPECT_EQ(one.weights[0], 1.0);
  EXPECT_THROW(direction_weights(CosineSpreading(1.0, 0.0), Eigen::ArrayXd::Zero(2)), Error);
}

}  // namespace
}  // namespace seastrip
