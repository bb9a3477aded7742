// Wave spectra and cos^2s spreading (lib/seastrip/wave/spectrum.hpp).
#include <gtest/gtest.h>

#include <boost/math/quadrature/gauss_kronrod.hpp>
#include <boost/math/tools/minima.hpp>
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
  // Issue 6: m0 = Hs^2/16 within 0.5% on a reasonable grid. What is lost is the tail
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
