// Frank close-fit (close_fit.hpp): exact limits, energy, Haskind and
// reciprocity relations, irregular frequencies, errors.

#include <gtest/gtest.h>

#include <array>
#include <complex>
#include <string>

#include "seastrip/core/error.hpp"
#include "test_closefit_shapes.hpp"

namespace {

using namespace closefit_test;
using cd = std::complex<double>;

TEST(CloseFit, SemicircleInfiniteFrequencyHeave) {
  // a33(inf) = rho pi R^2 / 2 exactly (the double-body circle). Flat constant
  // panels converge like 1/N here (0.09/N on the half with the curvature
  // correction): 0.2% at 64 panels.
  const double R = 2.0;
  const auto c = close_fit(64).infinite_frequency(semicircle(R), env);
  EXPECT_NEAR(c.a33 / (env.rho * pi * R * R / 2.0), 1.0, 2e-3);
  // ... and the finite-frequency solution tends to it.
  const double omega = std::sqrt(2000.0 * env.g / R);
  const auto high = close_fit(64).solve(semicircle(R), omega, env)->coefficients();
  EXPECT_NEAR(high.a33 / c.a33, 1.0, 2e-3);
}

TEST(CloseFit, CircleRollingAboutItsCentreMovesNoWater) {
  // All normals pass through the centre (the waterline point), so n4 = 0: no roll
  // added inertia or damping, and no sway-roll coupling. Relative to rho R^4.
  const double R = 1.5;
  const auto sol = close_fit(32).solve(semicircle(R), std::sqrt(env.g / R), env);
  const auto& c = sol->coefficients();
  const double scale = env.rho * std::pow(R, 4);
  EXPECT_LT(std::abs(c.a44) / scale, 1e-6);
  EXPECT_LT(std::abs(c.b44) / (scale * std::sqrt(env.g / R)), 1e-6);
  EXPECT_LT(std::abs(c.a24) / (env.rho * R * R * R), 1e-4);
}

TEST(CloseFit, EnergyFarFieldEqualsPressureDamping) {
  // b_jj = rho omega |A_j|^2 (radiated energy flux, both sides) against the
  // pressure integral; the two are computed from the discrete solution in
  // independent ways and agree as the panels converge: 1e-3 at 128 panels.
  const double R = 1.0;
  const CloseFit cf = close_fit(128);
  const auto panels = cf.prepare(semicircle(R));
  for (double KR : {0.05, 0.3, 1.0, 2.0, 3.0}) {
    const double omega = std::sqrt(KR * env.g / R);
    const auto sol = cf.solve(panels, omega, env);
    const auto& A = sol->far_field_amplitude();
    EXPECT_NEAR(env.rho * omega * std::norm(A[1]) / sol->coefficients().b33, 1.0, 1e-3) << KR;
    EXPECT_NEAR(env.rho * omega * std::norm(A[0]) / sol->coefficients().b22, 1.0, 1e-3) << KR;
  }
}

TEST(CloseFit, HaskindEqualsFroudeKrylovPlusDiffraction) {
  // 2D Haskind relation for beam seas (beta = 90 deg, waves towards +y): Green's
  // theorem between the incident and the radiation potential on a large box
  // leaves only the side the waves come from, F_j = i rho g A_j^- zeta_a, with
  // A_j^- the radiation potential's far-field amplitude towards y -> -inf (= A for
  // heave, -A for sway and roll). The direct route (Froude-Krylov + the STF
  // diffraction from the stored potentials) must agree: 1e-3 at 128 panels.
  const CloseFit cf = close_fit(128);
  for (const Section& s : {semicircle(1.0), rectangle(2.0, 0.8)}) {
    const auto panels = cf.prepare(s);
    for (double KR : {0.05, 0.5, 1.0, 2.0}) {
      const double omega = std::sqrt(KR * env.g);
      const auto sol = cf.solve(panels, omega, env);
      const auto& A = sol->far_field_amplitude();
      const auto direct = sol->wave_force(0.5 * pi).total();
      const std::array<cd, 3> haskind{cd(0.0, env.rho * env.g) * -A[0], cd(0.0, env.rho * env.g) * A[1],
                                      cd(0.0, env.rho * env.g) * -A[2]};
      for (int j : {0, 1}) {
        EXPECT_LT(std::abs(direct[j] - haskind[j]) / std::abs(haskind[j]), 1e-3) << "mode " << j << " KR " << KR;
      }
      if (std::abs(haskind[2]) > 1e-6 * env.rho * env.g) {
        EXPECT_LT(std::abs(direct[2] - haskind[2]) / std::abs(haskind[2]), 2e-3) << "roll KR " << KR;
      }
    }
  }
}

TEST(CloseFit, SwayRollReciprocity) {
  // a24 = a42, b24 = b42 (Green's theorem between the two radiation potentials);
  // the discrete versions agree as the panels converge: 1e-3 of the scale.
  const Section s = rectangle(2.0, 1.0);
  const CloseFit cf = close_fit(64);
  const auto panels = cf.prepare(s);
  for (double omega : {0.5, 1.5, 3.0, 5.0}) {
    const auto sol = cf.solve(panels, omega, env);
    const auto& c = sol->coefficients();
    EXPECT_LT(std::abs(c.a24 - sol->a42()), 1e-3 * std::abs(c.a24)) << omega;
    EXPECT_LT(std::abs(c.b24 - sol->b42()), 1e-3 * std::abs(c.b24) + 1e-6 * env.rho * omega) << omega;
  }
}

TEST(CloseFit, HeaveDampingVanishesAtBothEnds) {
  // omega -> 0: b33 ~ rho g^2 (K B)^2/omega^3... ~ omega (the wave ratio ~ K);
  // omega -> inf: the section makes no waves. Non-dimensional b33 sqrt(R/g)/(rho A).
  // High frequencies only as far as the panels resolve the waves (here >= 8
  // panels per wavelength 2 pi R / KR at KR = 20).
  const double R = 1.0, A = 0.5 * pi;
  const CloseFit cf = close_fit(64);
  const auto panels = cf.prepare(semicircle(R));
  auto b = [&](double KR) {
    const double omega = std::sqrt(KR * env.g / R);
    return cf.solve(panels, omega, env)->coefficients().b33 / (env.rho * A) * std::sqrt(R / env.g);
  };
  EXPECT_LT(b(1e-6), 2e-2);
  EXPECT_LT(b(1e-6), b(1e-4));
  EXPECT_LT(b(1e-4), b(1e-2));
  EXPECT_LT(b(20.0), 1e-3);
  EXPECT_LT(b(20.0), b(10.0));
  EXPECT_LT(b(10.0), b(5.0));
  EXPECT_GT(b(1e-6), 0.0);
}

// Largest |second difference| of a33 over a frequency scan, relative to a33.
double roughness(const CloseFit& cf, const Section& s, double K0, double K1, int steps, int mode) {
  const auto panels = cf.prepare(s);
  std::vector<double> a;
  for (int k = 0; k <= steps; ++k) {
    const double K = K0 + (K1 - K0) * k / steps;
    const auto c = cf.solve(panels, std::sqrt(K * env.g), env)->coefficients();
    a.push_back(mode == 3 ? c.a33 : c.a22);
  }
  double worst = 0.0;
  for (std::size_t k = 1; k + 1 < a.size(); ++k) worst = std::max(worst, std::abs(a[k - 1] - 2.0 * a[k] + a[k + 1]) / std::abs(a[k]));
  return worst;
}

TEST(CloseFit, IrregularFrequenciesSuppressed) {
  // Rectangle B x T: the interior Dirichlet problem (phi = 0 on the hull,
  // phi_z = K phi on the waterplane) has the modes sin(n pi (y + B/2)/B)
  // sinh(n pi (z + T)/B), so irregular frequencies K_n = (n pi/B) coth(n pi T/B):
  // n = 1 (even in y) hits heave, n = 2 (odd) sway and roll. For B/T = 2:
  // K1 B/2 = (pi/2) coth(pi/2) = 1.7127 and K2 B/2 = pi coth(pi) = 3.1533.
  // Without the lid the scan across each shows a jump of percents; with it the
  // curve is as smooth as elsewhere (second differences ~1e-5 at this step).
  const double B = 2.0, T = 1.0;
  const Section s = rectangle(B, T);
  const double K1 = (pi / B) / std::tanh(pi * T / B), K2 = (2.0 * pi / B) / std::tanh(2.0 * pi * T / B);
  EXPECT_NEAR(K1 * B / 2.0, 1.7127, 1e-4);
  const CloseFit with_lid = close_fit(48), without = close_fit(48, false);
  EXPECT_GT(roughness(without, s, 0.97 * K1, 1.03 * K1, 24, 3), 1e-2);
  EXPECT_LT(roughness(with_lid, s, 0.97 * K1, 1.03 * K1, 24, 3), 2e-4);
  EXPECT_GT(roughness(without, s, 0.97 * K2, 1.03 * K2, 24, 2), 1e-2);
  EXPECT_LT(roughness(with_lid, s, 0.97 * K2, 1.03 * K2, 24, 2), 2e-4);
}

TEST(CloseFit, BeamSeaForcesLongWaveLimits) {
  // K -> 0: heave force -> rho g B (hydrostatic), sway force -> i k rho g A (1 +
  // a22/(rho A))... checked here only for heave and that diffraction vanishes.
  const double B = 2.0;
  const auto sol = close_fit(32).solve(rectangle(B, 1.0), std::sqrt(1e-4 * env.g), env);
  const auto f = sol->wave_force(0.5 * pi);
  EXPECT_NEAR(std::abs(f.total()[1]) / (env.rho * env.g * B), 1.0, 1e-3);
  EXPECT_LT(std::abs(f.diffraction[1]) / (env.rho * env.g * B), 1e-3);
  // Without speed the forward-speed form is the same.
  const auto same = sol->wave_force_at_speed(0.5 * pi, sol->coefficients().omega);
  for (int j = 0; j < 3; ++j) EXPECT_EQ(same.total()[j], f.total()[j]);
  // Head seas (beta = pi): no transverse wavenumber, no sway or roll force.
  const auto head = sol->wave_force(pi);
  EXPECT_LT(std::abs(head.total()[0]), 1e-12 * env.rho * env.g * B);
}

TEST(CloseFit, RejectsWhatItCannotTake) {
  EXPECT_THROW(close_fit(32).solve(Section{}, 1.0, env), Error);
  // Asymmetric section.
  const Section skew = make_section({WettedContour{{Point2(-1.0, 0.0), Point2(-0.5, -1.0), Point2(1.0, -0.6), Point2(1.0, 0.0)}, false}});
  ASSERT_FALSE(skew.symmetric);
  try {
    close_fit(32).solve(skew, 1.0, env);
    FAIL() << "no throw";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("not yet supported"), std::string::npos);
  }
  // Two contours (twin hull).
  const Section twin = make_section({WettedContour{{Point2(-3.0, 0.0), Point2(-2.5, -1.0), Point2(-2.0, 0.0)}, false},
                                     WettedContour{{Point2(2.0, 0.0), Point2(2.5, -1.0), Point2(3.0, 0.0)}, false}});
  EXPECT_THROW(close_fit(32).solve(twin, 1.0, env), Error);
  EXPECT_THROW(close_fit(32).solve(semicircle(1.0), -1.0, env), Error);
}

}  // namespace
