// Close-fit in water of finite depth (close_fit.hpp, finite_depth_green.hpp):
// what must hold whatever the accuracy: bad depths refused, no NaN down to
// h = 1.05 T, the deep limit, the mirrored and the full solve agreeing, the
// Froude-Krylov force of a box in closed form, forward speed reducing to zero
// speed.

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>
#include <string>

#include "section_shapes.hpp"
#include "seastrip/section/close_fit.hpp"
#include "seastrip/wave/dispersion.hpp"

namespace closefit_test {
namespace {

using cd = std::complex<double>;

Environment depth(double h) {
  Environment e;
  e.depth = h;
  return e;
}

double omega_of(double KT, double T) { return std::sqrt(KT / T * env.g); }

TEST(CloseFitDepth, RefusesDepthNotBelowTheKeel) {
  const CloseFit cf = close_fit(16);
  const Section box = rectangle(20.0, 5.0);
  for (double h : {5.0, 4.0, 0.0, -1.0, std::nan("")}) {
    try {
      (void)cf.solve(box, 0.6, depth(h));
      ADD_FAILURE() << "depth " << h << " accepted";
    } catch (const Error& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("depth"), std::string::npos) << what;
      if (h > 0.0) {
        EXPECT_NE(what.find("draft 5"), std::string::npos) << what;
      }
    }
    EXPECT_THROW((void)cf.infinite_frequency(box, depth(h)), Error) << h;
  }
  EXPECT_NO_THROW((void)cf.solve(box, 0.6, depth(5.01)));
}

TEST(CloseFitDepth, FiniteEverywhereDownToAGapOfFivePercent) {
  // 20 m x 5 m and 10 m x 5 m boxes and a semicircle of 5 m radius, h from 1.05 T, omega 0.05..5 rad/s: every number finite, damping not
  // negative, the heave added mass positive.
  const CloseFit cf = close_fit(32);
  for (const Section& s : {rectangle(20.0, 5.0), rectangle(10.0, 5.0), semicircle(5.0)}) {
    const auto panels = cf.prepare(s);
    for (double hT : {1.05, 1.1, 1.5, 2.0, 4.0}) {
      const Environment e = depth(hT * 5.0);
      EXPECT_TRUE(std::isfinite(cf.infinite_frequency(*panels, e).a33));
      for (int i = 0; i <= 24; ++i) {
        const double omega = 0.05 * std::pow(100.0, i / 24.0);
        const auto sol = cf.solve(panels, omega, e);
        const SectionCoefficients& c = sol->coefficients();
        for (double v : {c.a22, c.b22, c.a33, c.b33, c.a44, c.b44, c.a24, c.b24})
          ASSERT_TRUE(std::isfinite(v)) << "h/T " << hT << " omega " << omega;
        EXPECT_GT(c.a33, 0.0);
        // Damping not negative beyond the panel error: above omega ~ 2.8 rad/s
        // (K T > 4) the true b33 of the wide box is exponentially small and 32
        // panels (0.6 m on the bottom, a 2.5 m wave at 5 rad/s) leave a
        // discretisation error of either sign, 1e-4 of a33 omega, as in deep water
        // (b33 = -72 kg/(m s) at 5 rad/s, deep; -17 with 64 panels).
        EXPECT_GE(c.b33, -1e-3 * c.a33 * omega) << hT << " " << omega;
        EXPECT_GE(c.b22, -1e-3 * c.a33 * omega) << hT << " " << omega;
        for (double beta : {0.5 * pi, 0.75 * pi}) {
          const auto f = sol->wave_force(beta).total();
          for (const cd& x : f) ASSERT_TRUE(std::isfinite(x.real()) && std::isfinite(x.imag()));
        }
        for (const cd& x : sol->far_field_amplitude()) ASSERT_TRUE(std::isfinite(std::abs(x)));
      }
    }
  }
}

TEST(CloseFitDepth, MeetsDeepWaterAsTheDepthGrows) {
  // The finite-depth solver at h = 1000 T against the deep-water one (relative
  // 1e-4 on a33, b33, a22, b22, a44, b44 and the beam-sea forces; at K T = 0.1,
  // K h = 100, still the finite-depth solver, beyond the switch to deep water at
  // K h >= 150 for the others). The bottom's
  // effect decays as 1/(K h)^2 (the deep source's non-wave near field, test_finite_depth_green),
  // so large depths, not k h >= pi, are where the two meet to 1e-4: at K h = pi
  // the heave added mass of this box still differs by percents.
  const CloseFit cf = close_fit(32);
  const Section box = rectangle(10.0, 5.0);
  const auto panels = cf.prepare(box);
  for (double KT : {0.1, 0.5, 1.5}) {
    const double omega = omega_of(KT, 5.0);
    const auto deep = cf.solve(panels, omega, env);
    const auto fd = cf.solve(panels, omega, depth(5000.0));
    const SectionCoefficients& d = deep->coefficients();
    const SectionCoefficients& f = fd->coefficients();
    const double a_scale = d.a33, b_scale = d.a33 * omega;
    auto rel = [](double x, double y, double scale) { return std::abs(x - y) / std::max(std::abs(y), scale); };
    EXPECT_LT(rel(f.a33, d.a33, 0.0), 1e-4) << KT;
    EXPECT_LT(rel(f.b33, d.b33, 1e-3 * b_scale), 1e-4) << KT;
    EXPECT_LT(rel(f.a22, d.a22, 1e-3 * a_scale), 1e-4) << KT;
    EXPECT_LT(rel(f.b22, d.b22, 1e-3 * b_scale), 1e-4) << KT;
    EXPECT_LT(rel(f.a44, d.a44, 1e-3 * a_scale * 25.0), 1e-4) << KT;
    EXPECT_LT(rel(f.b44, d.b44, 1e-3 * b_scale * 25.0), 1e-4) << KT;
    const auto Fd = deep->wave_force(0.5 * pi).total(), Ff = fd->wave_force(0.5 * pi).total();
    for (int j = 0; j < 2; ++j)
      EXPECT_LT(std::abs(Ff[static_cast<std::size_t>(j)] - Fd[static_cast<std::size_t>(j)]) /
                    std::abs(Fd[static_cast<std::size_t>(j)]), 1e-4) << KT << " mode " << j;
    // And continuously: the difference shrinks with the depth.
    const double at_20 = std::abs(cf.solve(panels, omega, depth(100.0))->coefficients().a33 - d.a33);
    const double at_200 = std::abs(cf.solve(panels, omega, depth(1000.0))->coefficients().a33 - d.a33);
    EXPECT_LT(at_200, 0.2 * at_20) << KT;
  }
  const SectionCoefficients inf_d = cf.infinite_frequency(*panels, env);
  // (h = 1000 m < 150 B: still the finite-depth solver, at K = inf.)
  const SectionCoefficients inf_f = cf.infinite_frequency(*panels, depth(1000.0));
  EXPECT_NE(inf_f.a33, inf_d.a33);
  EXPECT_NEAR(inf_f.a33 / inf_d.a33, 1.0, 1e-4);
  EXPECT_NEAR(inf_f.a22 / inf_d.a22, 1.0, 1e-4);
}

TEST(CloseFitDepth, SwitchesToDeepWaterContinuously) {
  // Deep-water solver from K h >= 150 and h >= 150 max(B, T) (close_fit.hpp): at
  // the switch the finite-depth solution differs from the deep one by <= 1.5e-5
  // of the mode's scale by the fit 0.14/(K h)^2 + 0.15 (B/h)^2 (measured just
  // below the switch: <= 8.3e-6 over a semicircle and boxes of B/T = 2 and 4 at
  // K T = 0.5 to 3; this box 4.5e-6 at K T = 2), so the coefficients step by no
  // more than that.
  const CloseFit cf = close_fit(32);
  const Section box = rectangle(4.0, 1.0);  // size max(B, T) = 4: switch at h = 600
  const auto panels = cf.prepare(box);
  for (double KT : {0.5, 2.0}) {
    const double omega = omega_of(KT, 1.0);
    const SectionCoefficients deep = cf.solve(panels, omega, env)->coefficients();
    const SectionCoefficients above = cf.solve(panels, omega, depth(601.0))->coefficients();
    const SectionCoefficients below = cf.solve(panels, omega, depth(599.0))->coefficients();
    EXPECT_EQ(above.a33, deep.a33);
    EXPECT_EQ(above.b22, deep.b22);
    EXPECT_NE(below.a33, deep.a33);  // still the finite-depth solver
    const double s33 = std::max(deep.a33, deep.b33 / omega), s22 = std::max(deep.a22, deep.b22 / omega);
    EXPECT_LT(std::abs(below.a33 - deep.a33) / s33, 2e-5) << KT;
    EXPECT_LT(std::abs(below.b33 - deep.b33) / omega / s33, 2e-5) << KT;
    EXPECT_LT(std::abs(below.a22 - deep.a22) / s22, 2e-5) << KT;
    EXPECT_LT(std::abs(below.b22 - deep.b22) / omega / s22, 2e-5) << KT;
  }
  // Long waves never switch: at K h = 60 the bottom still shows (1/(K h)^2).
  const double omega = omega_of(0.1, 1.0);
  EXPECT_NE(cf.solve(panels, omega, depth(601.0))->coefficients().a33, cf.solve(panels, omega, env)->coefficients().a33);
}

TEST(CloseFitDepth, FullSolveAgreesWithTheMirroredOne) {
  // The symmetric section solved in full (four factor columns per node, one system)
  // and by the symmetric and antisymmetric images (two per node, two systems).
  CloseFitOptions o;
  o.panels = 24;
  const CloseFit mirrored(o);
  o.use_symmetry = false;
  const CloseFit full(o);
  const Section s = rectangle(12.0, 4.0);
  for (double hT : {1.1, 2.5}) {
    for (double omega : {0.3, 1.2}) {
      const auto a = mirrored.solve(s, omega, depth(4.0 * hT));
      const auto b = full.solve(s, omega, depth(4.0 * hT));
      const SectionCoefficients &ca = a->coefficients(), &cb = b->coefficients();
      EXPECT_NEAR(cb.a33 / ca.a33, 1.0, 1e-9);
      EXPECT_NEAR(cb.b33 / ca.b33, 1.0, 1e-9);
      EXPECT_NEAR(cb.a22 / ca.a22, 1.0, 1e-9);
      EXPECT_NEAR(cb.b22 / ca.b22, 1.0, 1e-9);
      EXPECT_NEAR(cb.a44 / ca.a44, 1.0, 1e-9);
      EXPECT_NEAR(cb.a24 / ca.a24, 1.0, 1e-9);
      EXPECT_LT(std::abs(cb.a23) + std::abs(cb.a34), 1e-9 * ca.a33 * 4.0);
      const auto fa = a->wave_force(0.6 * pi).total(), fb = b->wave_force(0.6 * pi).total();
      for (std::size_t j = 0; j < 3; ++j) EXPECT_LT(std::abs(fa[j] - fb[j]), 1e-9 * std::abs(fa[1])) << j;
    }
  }
  EXPECT_NEAR(full.infinite_frequency(s, depth(5.0)).a33 / mirrored.infinite_frequency(s, depth(5.0)).a33, 1.0, 1e-9);
}

TEST(CloseFitDepth, FroudeKrylovOfABoxInClosedForm) {
  // Pressure rho g cosh k(z + h)/cosh kh e^{-i k_y y} on the bottom z = -T of a
  // B x T box: F3 = rho g B cosh k(h - T)/cosh kh sin(k_y B/2)/(k_y B/2); the sides
  // give sway, F2 = 2 i rho g sin(k_y B/2) int_{-T}^0 cosh k(z + h)/cosh kh dz.
  const CloseFit cf = close_fit(32);
  const double B = 20.0, T = 5.0, h = 7.5;
  const Environment e = depth(h);
  const auto sol = cf.solve(rectangle(B, T), 0.7, e);
  const double k = wavenumber(0.7, e);
  for (double beta : {0.5 * pi, 0.7 * pi, pi}) {
    const double ky = k * std::sin(beta);
    const double x = 0.5 * ky * B;
    const double sinc = x == 0.0 ? 1.0 : std::sin(x) / x;
    const auto fk = sol->wave_force(beta).froude_krylov;
    const double heave = env.rho * env.g * B * std::cosh(k * (h - T)) / std::cosh(k * h) * sinc;
    EXPECT_NEAR(fk[1].real() / heave, 1.0, 1e-10) << beta;
    EXPECT_NEAR(fk[1].imag(), 0.0, 1e-10 * heave);
    const double side = (std::sinh(k * h) - std::sinh(k * (h - T))) / (k * std::cosh(k * h));
    const cd sway = cd(0.0, 2.0 * env.rho * env.g * std::sin(x) * side);
    EXPECT_LT(std::abs(fk[0] - sway), 1e-10 * heave) << beta;
  }
}

TEST(CloseFitDepth, ForwardSpeedAtTheWaveFrequencyIsZeroSpeed) {
  const CloseFit cf = close_fit(24);
  const auto sol = cf.solve(semicircle(3.0), 0.8, depth(4.5));
  const auto a = sol->wave_force(0.8 * pi), b = sol->wave_force_at_speed(0.8 * pi, 0.8);
  for (std::size_t j = 0; j < 3; ++j) {
    EXPECT_EQ(a.froude_krylov[j], b.froude_krylov[j]);
    EXPECT_EQ(a.diffraction[j], b.diffraction[j]);
  }
  // A different wave frequency: the incident wave has its own finite-depth
  // wavenumber (the Froude-Krylov part depends on omega_0 alone).
  const auto c = sol->wave_force_at_speed(0.8 * pi, 0.5);
  const auto ref = cf.solve(semicircle(3.0), 0.5, depth(4.5))->wave_force(0.8 * pi);
  EXPECT_LT(std::abs(c.froude_krylov[1] - ref.froude_krylov[1]), 1e-12 * std::abs(ref.froude_krylov[1]));
}

TEST(CloseFitDepth, LidStillRemovesIrregularFrequencies) {
  // Box B/T = 4 at h = 2T: the first interior eigenvalues (deep-water values
  // K = (n pi/B) coth(n pi T/B), unchanged by the bottom, which the interior does
  // not see) lie at KT = 1.20 (n = 1) and 1.72 (n = 2). With the lid the heave
  // added mass is smooth across them; without, it jumps.
  const Section box = rectangle(20.0, 5.0);
  auto roughest = [&](bool lid) {
    const CloseFit cf = close_fit(32, lid);
    const auto panels = cf.prepare(box);
    std::vector<double> a;
    for (int i = 0; i <= 80; ++i)
      a.push_back(cf.solve(panels, omega_of(1.0 + 0.9 * i / 80.0, 5.0), depth(10.0))->coefficients().a33);
    double worst = 0.0;
    for (std::size_t i = 1; i + 1 < a.size(); ++i) worst = std::max(worst, std::abs(a[i + 1] - 2 * a[i] + a[i - 1]) / a[i]);
    return worst;
  };
  const double with_lid = roughest(true), without = roughest(false);
  EXPECT_LT(with_lid, 2e-3);
  EXPECT_GT(without, 10.0 * with_lid);
}

}  // namespace
}  // namespace closefit_test
