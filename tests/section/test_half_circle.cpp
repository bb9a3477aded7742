// The seed report's half-circle method (half_circle.hpp), against hand-worked
// values of its formulas.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <numbers>

#include "seastrip/core/error.hpp"
#include "seastrip/section/half_circle.hpp"

namespace seastrip {
namespace {

constexpr double pi = std::numbers::pi;
using cd = std::complex<double>;

// Hand-worked, B = 10 m, T = 4 m, omega = 0.8 rad/s, rho = 1025, g = 9.81:
//   k = 0.64 / 9.81 = 0.0652396 1/m
//   a33 = rho pi B^2 / 8 = 1025 pi 100 / 8 = 40251.656 kg/m          (eq. 3.32)
//   FK3 = rho g B e^{-kT} = 100552.5 * 0.770313 = 77456.909 N/m      (eq. 3.47, head seas)
//   FD3 = -a33 k g e^{-kT/2} = -40251.656 * 0.64 * 0.877675 = -22609.834 N/m (eq. 3.51)
TEST(HalfCircle, HeaveMatchesTheSeedFormulas) {
  const Environment env;
  const HalfCircleSectionModel model;
  const auto s = model.solve(10.0, 4.0, 0.8, env);
  EXPECT_NEAR(s->coefficients().a33, 40251.656, 1e-3);
  const SectionWaveForce f = s->wave_force(pi);  // head seas
  EXPECT_NEAR(f.froude_krylov[1].real(), 77456.909, 1e-3);
  EXPECT_NEAR(f.froude_krylov[1].imag(), 0.0, 1e-9);
  EXPECT_NEAR(f.diffraction[1].real(), -22609.834, 1e-3);
  EXPECT_NEAR(f.diffraction[1].imag(), 0.0, 1e-9);
  // Head seas: no sway or roll force on a symmetric strip.
  EXPECT_LT(std::abs(f.total()[0]), 1e-9);
  EXPECT_LT(std::abs(f.total()[2]), 1e-9);
  // Frequency independent added mass; roll and coupling zero.
  const auto s2 = model.solve(10.0, 4.0, 1.7, env);
  EXPECT_DOUBLE_EQ(s2->coefficients().a33, s->coefficients().a33);
  EXPECT_DOUBLE_EQ(s2->coefficients().a22, s->coefficients().a33);
  EXPECT_EQ(s2->coefficients().a44, 0.0);
  EXPECT_EQ(s2->coefficients().b44, 0.0);
  EXPECT_EQ(s2->coefficients().a24, 0.0);
  EXPECT_EQ(model.name(), "halfcircle");
}

// Validation of eq. 3.39 with Ursell's semicircle: at KR = omega^2 R/g = 1 the
// radiated-wave ratio is 0.78903 (tests/data/semicircle_heave_ursell_multipole_computed.csv),
// so b33 = rho g^2 0.78903^2 / omega^3 = 22346.03 kg/(m s) for R = 5 m,
// omega = sqrt(g/R) = 1.400714 rad/s (b33_nd = 0.39634, the table's own b33 column).
// Tolerance 1e-4 relative: the table's 5 printed digits of the wave ratio.
TEST(HalfCircle, HeaveDampingFromTheRadiatedWave) {
  const Environment env;
  const HalfCircleSectionModel model;
  const auto s = model.solve(10.0, 3.0, std::sqrt(env.g / 5.0), env);
  EXPECT_NEAR(s->coefficients().b33 / 22346.03, 1.0, 1e-4);
  // Damping vanishes at both ends of the frequency range (slowly, ~omega, at the low end).
  EXPECT_LT(model.solve(10.0, 3.0, 0.001, env)->coefficients().b33, 0.02 * 22346.03);
  EXPECT_LT(model.solve(10.0, 3.0, 8.0, env)->coefficients().b33, 0.02 * 22346.03);
  EXPECT_GT(s->coefficients().b22, 0.0);
}

// The sway damping of eq. 3.39 falls with frequency (Ursell's semicircle
// radiates ever less), until the multipole solution's truncation floor,
// K R ~ 200 (half_circle.cpp); past it the method used to return 1e23-1e36
// with no error. Within the range it must keep falling; beyond, the
// frequency is refused naming itself, the breadth and the method.
TEST(HalfCircle, HighFrequencySwayDampingFallsThenIsRefused) {
  const Environment env;
  const HalfCircleSectionModel model;
  const double R = 1.0;
  double previous = std::numeric_limits<double>::infinity();
  for (const double kr : {10.0, 40.0, 90.0}) {
    SCOPED_TRACE(kr);
    const double omega = std::sqrt(kr * env.g / R);
    const double b22 = model.solve(2.0 * R, R, omega, env)->coefficients().b22;
    EXPECT_TRUE(std::isfinite(b22));
    EXPECT_GT(b22, 0.0);
    EXPECT_LT(b22, previous);
    previous = b22;
  }
  try {
    model.solve(2.0 * R, R, std::sqrt(1e4 * env.g / R), env);
    FAIL() << "K R = 1e4 was accepted";
  } catch (const Error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("half-circle method: omega = 313.209 rad/s is beyond its range for B = 2 m"), std::string::npos)
        << what;
  }
}

TEST(HalfCircle, DnvCoefficientScalesHeaveAddedMassOnly) {
  const Environment env;
  HalfCircleOptions o;
  o.added_mass_coefficient = 1.36;  // e.g. DNV-RP-H103 Table A-1 rectangle, a/b = 2
  const HalfCircleSectionModel dnv(o), plain;
  const auto a = dnv.solve(10.0, 2.5, 0.6, env), b = plain.solve(10.0, 2.5, 0.6, env);
  EXPECT_NEAR(a->coefficients().a33, 1.36 * b->coefficients().a33, 1e-9);
  EXPECT_DOUBLE_EQ(a->coefficients().b33, b->coefficients().b33);
  EXPECT_DOUBLE_EQ(a->coefficients().a22, b->coefficients().a22);
  EXPECT_THROW(HalfCircleSectionModel(HalfCircleOptions{0.0}), Error);
  EXPECT_THROW(plain.solve(0.0, 2.0, 0.5, env), Error);
}

// A box barge of half-circle strips integrated over its length in head seas
// reproduces the seed's closed form (eq. 3.54):
//   F0 = [rho g B e^{-kD} - a33 k g e^{-kD/2}] (2/k) sin(kL/2).
// Midpoint rule over 4000 strips: error (k dx)^2/24 <= 2e-7 of |strip force| L
// (k <= 0.083, dx = 0.025 m), so we hold 1e-6 of that.
TEST(HalfCircle, BoxBargeReproducesTheSeedClosedForm) {
  const Environment env;
  const HalfCircleSectionModel model;
  const double L = 100.0, B = 20.0, D = 5.0;
  for (double omega : {0.3, 0.6, 0.9}) {
    const double k = omega * omega / env.g;
    const auto s = model.solve(B, D, omega, env);
    const cd strip = s->wave_force(pi).total()[1];
    const int n = 4000;
    const double dx = L / n;
    cd sum = 0.0;
    for (int i = 0; i < n; ++i) {
      const double x = -0.5 * L + (i + 0.5) * dx;
      sum += strip * std::exp(cd(0.0, -k * x * std::cos(pi))) * dx;  // e^{-ikx cos(beta)}
    }
    const double a33 = env.rho * pi * B * B / 8.0;
    const double F0 = (env.rho * env.g * B * std::exp(-k * D) - a33 * k * env.g * std::exp(-0.5 * k * D)) * 2.0 / k *
                      std::sin(0.5 * k * L);
    EXPECT_NEAR(sum.real(), F0, 1e-6 * std::abs(strip) * L) << omega;
    EXPECT_NEAR(sum.imag(), 0.0, 1e-9 * std::abs(strip) * L);
  }
}

// Froude-Krylov of the B x T box against a brute-force integral of -p n over
// its bottom and sides (midpoint rule, 20000 points a side, ~1e-9), for oblique
// and beam seas; and the Morison sway term's sign: in long waves the sway force
// tends to (rho A + a22) times the incident acceleration i omega^2 sin(beta).
TEST(HalfCircle, BoxFroudeKrylovByDirectIntegration) {
  const Environment env;
  const HalfCircleSectionModel model;
  const double B = 12.0, T = 3.0, b = B / 2.0;
  for (double omega : {0.4, 1.1}) {
    const double k = omega * omega / env.g;
    const auto s = model.solve(B, T, omega, env);
    for (double beta : {pi / 2.0, 2.0 * pi / 3.0, 0.3}) {
      const double q = k * std::sin(beta);
      auto p = [&](double y, double z) { return env.rho * env.g * std::exp(cd(k * z, -q * y)); };
      std::array<cd, 3> F{};
      const int n = 20000;
      for (int i = 0; i < n; ++i) {
        const double y = -b + (i + 0.5) * B / n, dy = B / n;
        // Bottom z = -T, n = (0, -1): n_4 = y n_z - z n_y = -y.
        F[1] -= p(y, -T) * (-1.0) * dy;
        F[2] -= p(y, -T) * (-y) * dy;
        const double z = -T + (i + 0.5) * T / n, dz = T / n;
        // Port side y = b, n = (1, 0), n_4 = -z; starboard y = -b, n = (-1, 0), n_4 = z.
        F[0] -= (p(b, z) - p(-b, z)) * dz;
        F[2] -= (p(b, z) * (-z) + p(-b, z) * z) * dz;
      }
      const SectionWaveForce f = s->wave_force(beta);
      for (int j = 0; j < 3; ++j)
        EXPECT_LT(std::abs(f.froude_krylov[j] - F[j]), 1e-7 * env.rho * env.g * B * B)
            << "omega " << omega << " beta " << beta << " dof " << j;
    }
  }
  const double omega = 0.05, k = omega * omega / env.g;
  const auto s = model.solve(B, T, omega, env);
  const cd f2 = s->wave_force(pi / 2.0).total()[0];
  const double expected = (env.rho * B * T + env.rho * pi * B * B / 8.0) * omega * omega;
  EXPECT_NEAR(f2.imag() / expected, 1.0, 2.0 * k * T);  // e^{-kT}-type corrections
  EXPECT_NEAR(f2.real(), 0.0, 1e-9);
}

// Forward speed: Morison's acceleration becomes omega_e omega_0 e^{k_0 z}
// (strip oscillating at omega_e in a wave of omega_0), FK uses k_0 only.
TEST(HalfCircle, ForwardSpeedSplit) {
  const Environment env;
  const HalfCircleSectionModel model;
  const auto s = model.solve(10.0, 4.0, 0.6, env);
  const double w0 = 0.8, k0 = w0 * w0 / env.g;
  const SectionWaveForce f = s->wave_force_at_speed(pi, w0);
  EXPECT_NEAR(f.froude_krylov[1].real(), 77456.909, 1e-3);  // as at omega = 0.8 above
  EXPECT_NEAR(f.diffraction[1].real(), -40251.656 * 0.6 * 0.8 * std::exp(-2.0 * k0), 1e-3);
  EXPECT_EQ(s->wave_force_at_speed(2.0, 0.6).total()[1], s->wave_force(2.0).total()[1]);
}

}  // namespace
}  // namespace seastrip
