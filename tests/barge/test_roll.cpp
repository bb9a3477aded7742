// Barge roll (seed §3.6, derived in barge.cpp after Journee & Massie 2001 and
// Faltinsen 1990). Round barge: L = 100, B = 20, D = 5, KG = 6, r = 7,
// rho = 1000, g = 10, so z_G = KG - D = 1 m above the waterline.
#include <gtest/gtest.h>

#include <boost/math/quadrature/gauss_kronrod.hpp>
#include <cmath>
#include <complex>
#include <numbers>

#include "round_barge.hpp"
#include "seastrip/barge/barge.hpp"
#include "seastrip/core/error.hpp"

namespace seastrip {
namespace {

using std::numbers::pi;

using test::round_barge;
using test::round_environment;

Barge with_roll_added(const RollAddedInertia& a) {
  BargeOptions o;
  o.heave_added_mass = HeaveAddedMassModel::half_circle;
  o.roll_added_inertia = a;
  return Barge(round_barge(), o, round_environment());
}

TEST(BargeRoll, HydrostaticsAndStiffness) {
  // KB = D/2 = 2.5, BM = B^2/(12 D) = 400/60 = 6.6666667, GM = 2.5 + 6.6666667 - 6 = 3.1666667 m
  // C44 = rho g V GM = 1000 * 10 * 10000 * 3.1666667 = 3.1666667e8 N m/rad
  // I44 = M r^2 = 1e7 * 49 = 4.9e8 kg m^2
  const Barge b = with_roll_added(RollAddedInertia::half_circle());
  EXPECT_DOUBLE_EQ(b.kb(), 2.5);
  EXPECT_NEAR(b.bm(), 6.6666667, 1e-7);
  EXPECT_NEAR(b.gm(), 3.1666667, 1e-7);
  EXPECT_NEAR(b.roll_stiffness(), 316666666.667, 1e-2);
  EXPECT_DOUBLE_EQ(b.roll_inertia(), 4.9e8);
}

TEST(BargeRoll, AddedInertiaModels) {
  // Half circle: a44(O) = a24(O) = 0, A44(G) = L z_G^2 rho pi B^2/8 = 100 * 1 * 1000 pi 400/8
  //   = 5e6 pi = 1.5707963e7 kg m^2.
  EXPECT_NEAR(with_roll_added(RollAddedInertia::half_circle()).roll_added_inertia(), 5e6 * pi, 1e-6);
  // Coefficient 0.2 on I44: 0.2 * 4.9e8 = 9.8e7.
  EXPECT_NEAR(with_roll_added(RollAddedInertia::from_coefficient(0.2)).roll_added_inertia(), 9.8e7, 1e-6);
  // Sectional (e.g. Lewis) a44(O) = 1000, a24(O) = -200, a22 = 3000 per metre:
  //   A44(G) = 100 (1000 + 2 * 1 * (-200) + 1^2 * 3000) = 100 * 3600 = 3.6e5.
  EXPECT_NEAR(with_roll_added(RollAddedInertia::from_section(1000, -200, 3000)).roll_added_inertia(), 3.6e5, 1e-9);
  EXPECT_DOUBLE_EQ(with_roll_added(RollAddedInertia::from_total(42.0)).roll_added_inertia(), 42.0);
  // With G at the waterline the half circle adds nothing: the reference-point dependence.
  BargeParticulars p = round_barge();
  p.kg = p.draft;
  BargeOptions o;
  EXPECT_DOUBLE_EQ(Barge(p, o, round_environment()).roll_added_inertia(), 0.0);
}

TEST(BargeRoll, NaturalPeriod) {
  // No added inertia:  T = 2 pi sqrt(4.9e8 / 3.1666667e8) = 2 pi sqrt(1.5473684) = 7.8158593 s
  //   (= 2 pi r / sqrt(g GM) = 2 pi 7 / sqrt(31.666667) = 43.982297 / 5.6273143)
  // Half circle: T = 2 pi sqrt((4.9e8 + 1.5707963e7)/3.1666667e8) = 7.9401478 s
  // 0.2 I44:     T = 2 pi sqrt(5.88e8 / 3.1666667e8) = 8.5618449 s
  EXPECT_NEAR(with_roll_added(RollAddedInertia::from_coefficient(0.0)).roll_natural_period(), 7.8158593, 1e-7);
  EXPECT_NEAR(with_roll_added(RollAddedInertia::half_circle()).roll_natural_period(), 7.9401478, 1e-7);
  EXPECT_NEAR(with_roll_added(RollAddedInertia::from_coefficient(0.2)).roll_natural_period(), 8.5618449, 1e-7);
}

TEST(BargeRoll, FroudeKrylovMomentBeamSeasByHand) {
  // k = 0.01 (w^2 = 0.1), beam seas: u = k B/2 = 0.1, kD = 0.05.
  //   sin u = 0.0998334,  D^2 P(2,kD)/(kD)^2 = 25 * 0.4836417 = 12.091043
  //   e^{-kD} k b^3 j1(u)/u = 0.9512294 * 10 * 0.3330001 = 3.167595
  //   M_O = 2 rho g (0.0998334 * 12.091043 - 3.167595) = 2e4 (1.207090 - 3.167595) = -39210.10
  //   F_y = 2 rho g sin(u) D (1 - e^{-kD})/(kD) = 2e4 * 0.0998334 * 5 * 0.9754115 = 9737.87
  //   M_G = (M_O + z_G F_y) L = (-39210.10 + 9737.87) * 100 = -2.947223e6, times i
  // (a quarter period ahead of the crest: it follows the wave slope -i k zeta_a).
  const Barge b = with_roll_added(RollAddedInertia::half_circle());
  const std::complex<double> m = b.roll_exciting_moment(std::sqrt(0.1), pi / 2.0);
  EXPECT_NEAR(m.real(), 0.0, 1e-9);
  EXPECT_NEAR(m.imag(), -2.947223e6, 1.0);
  // Head and following seas do not roll a symmetric barge.
  EXPECT_NEAR(std::abs(b.roll_exciting_moment(0.6, 0.0)), 0.0, 1e-6);
  EXPECT_NEAR(std::abs(b.roll_exciting_moment(0.6, pi)), 0.0, 1e-3);
  // Waves from the other side reverse the moment.
  EXPECT_NEAR(b.roll_exciting_moment(0.6, -pi / 2.0).imag(), -b.roll_exciting_moment(0.6, pi / 2.0).imag(), 1e-6);
}

TEST(BargeRoll, LongWaveLimitIsStiffnessTimesWaveSlope) {
  // M_G -> C44 * (-i k sin(b) zeta_a) as k -> 0 (barge.cpp). At w = 1e-3 (k = 1e-7)
  // the corrections are O(k B) ~ 1e-6.
  const Barge b = with_roll_added(RollAddedInertia::half_circle());
  const double w = 1e-3, k = w * w / 10.0;
  for (double beta : {pi / 2.0, 0.5, 2.0}) {
    const std::complex<double> slope(0.0, -k * std::sin(beta));
    const std::complex<double> ratio = b.roll_exciting_moment(w, beta) / (b.roll_stiffness() * slope);
    EXPECT_NEAR(ratio.real(), 1.0, 1e-5) << "beta " << beta;
    EXPECT_NEAR(ratio.imag(), 0.0, 1e-12);
  }
  // The breadth/draft reduction: at k = 0.01 the moment is 93% of the quasi-static one.
  EXPECT_NEAR(std::abs(b.roll_exciting_moment(std::sqrt(0.1), pi / 2.0)) / (b.roll_stiffness() * 0.01),
              2.947223e6 / 3.1666667e6, 1e-6);
}

TEST(BargeRoll, MomentAgreesWithPressureQuadratureAtAnyHeading) {
  // Independent check of the derivation: integrate -p n x (r - r_G) over the
  // bottom and both sides with p = rho g e^{kz} e^{-ik(x cos b + y sin b)}.
  const Barge b = with_roll_added(RollAddedInertia::half_circle());
  const double w = 0.8, beta = 1.1, k = w * w / 10.0;
  const double rho_g = 1e4, L = 100, half_b = 10, D = 5, zg = 1;
  using boost::math::quadrature::gauss_kronrod;
  using gk = gauss_kronrod<double, 31>;
  const auto phase = [&](double x, double y) {
    return std::polar(1.0, -k * (x * std::cos(beta) + y * std::sin(beta)));
  };
  // Moment about G (x component): bottom y p; port side (z - zG) p; starboard -(z - zG) p.
  const auto integrate_complex = [&](auto f2, double x0, double x1, double y0, double y1) {
    const auto part = [&](bool imag) {
      return gk::integrate([&](double x) {
        return gk::integrate([&](double s) { const auto v = f2(x, s); return imag ? v.imag() : v.real(); },
                             y0, y1, 6, 1e-13);
      }, x0, x1, 8, 1e-13);
    };
    return std::complex<double>(part(false), part(true));
  };
  const auto bottom = [&](double x, double y) { return y * rho_g * std::exp(-k * D) * phase(x, y); };
  const auto sides = [&](double x, double z) {
    return (z - zg) * rho_g * std::exp(k * z) * (phase(x, half_b) - phase(x, -half_b));
  };
  const std::complex<double> expected = integrate_complex(bottom, -L / 2, L / 2, -half_b, half_b) +
                                        integrate_complex(sides, -L / 2, L / 2, -D, 0.0);
  const std::complex<double> got = b.roll_exciting_moment(w, beta);
  EXPECT_NEAR(got.real(), expected.real(), 1e-7 * std::abs(expected));
  EXPECT_NEAR(got.imag(), expected.imag(), 1e-7 * std::abs(expected));
}

TEST(BargeRoll, ResponseByHand) {
  // Beam seas, k = 0.01, zeta_a = 1, zeta = 0.1, half-circle A44:
  //   m = 4.9e8 + 1.5707963e7 = 5.0570796e8, c = 3.1666667e8, w_n = 0.7913184
  //   b = 0.2 sqrt(m c) = 0.2 * 4.0017603e8 = 8.0035206e7
  //   c - m w^2 = 3.1666667e8 - 5.0570796e7 = 2.6609587e8,  b w = 2.5309354e7
  //   |phi| = 2.947223e6 / sqrt(2.6609587e8^2 + 2.5309354e7^2) = 2.947223e6 / 2.6729679e8 = 0.0110260 rad
  //   lag eps = atan(2.5309354e7 / 2.6609587e8) = 0.0948284; phase on the crest = -pi/2 - eps = -1.6656247
  //   r = 0.3162278 / 0.7913184 = 0.3996214
  const Barge b = with_roll_added(RollAddedInertia::half_circle());
  RegularWave w;
  w.omega = std::sqrt(0.1);
  w.heading = pi / 2.0;
  const BargeResponse r = b.respond(w, DampingSpec::ratio(0.1), DampingSpec::ratio(0.1));
  EXPECT_NEAR(r.roll.amplitude, 0.0110260, 1e-7);
  EXPECT_NEAR(r.roll.phase_lag, 0.0948284, 1e-7);
  EXPECT_NEAR(r.roll.phase, -1.6656247, 1e-7);
  EXPECT_NEAR(r.roll.frequency_ratio, 0.3996214, 1e-7);
}

TEST(BargeRoll, NegativeGmIsReportedAndRefused) {
  BargeParticulars p = round_barge();
  p.kg = 20.0;  // GM = 2.5 + 6.67 - 20 < 0
  const Barge b(p, {}, round_environment());
  EXPECT_FALSE(b.warnings().empty());
  EXPECT_TRUE(std::isnan(b.roll_natural_period()));
  RegularWave w;
  w.omega = 0.5;
  const BargeResponse r = b.respond(w, DampingSpec::ratio(0.1), DampingSpec::ratio(0.05));
  EXPECT_FALSE(r.validity.roll_stable);
  EXPECT_FALSE(r.validity.ok());
  EXPECT_TRUE(std::isnan(r.roll.amplitude));
  EXPECT_FALSE(r.validity.warnings.empty());
  EXPECT_GT(r.heave.amplitude, 0.0);
  EXPECT_THROW(b.roll_oscillator(DampingSpec::ratio(0.05), 0.5), Error);
  // Heave is unaffected.
  EXPECT_GT(b.heave_natural_period(), 0.0);
}

}  // namespace
}  // namespace seastrip
