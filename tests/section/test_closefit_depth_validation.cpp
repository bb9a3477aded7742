// Close-fit in finite depth against physics it must reproduce (label
// `validation`): energy conservation and the Haskind relation with the
// finite-depth group velocity, the squeeze flow under a box close to the bottom,
// and the long-wave limits of heave damping and force.
//
// Published 2D finite-depth tables (Yeung 1981, Bai 1977, Kim 1969, Keil 1974,
// Porter 2008) could not be obtained in digitisable form for this work; instead
// an independent method, eigenfunction matching for the heaving rectangle
// (rectangle_matching.hpp, its values in
// tests/data/rectangle_heave_finite_depth_matching_computed.csv), and checks
// independent of any method (conservation laws, asymptotic theory);
// test_finite_depth_green.cpp checks the Green function against the
// eigenfunction series.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <complex>
#include <numbers>
#include <vector>

#include "rectangle_matching.hpp"
#include "reference_table.hpp"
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

// Energy: the radiated waves carry rho g a^2 C_g / 2 each way, a = (omega/g)|A|
// per unit velocity, so b_jj = (rho omega^2 C_g / g)(|A_j|^2 + |A'_j|^2).
// Haskind (Newman 1977 sec. 6.19, in finite depth): Green's theorem between the
// incident wave f(z) e^{-i k y} (f = cosh k(z + h)/cosh kh) and phi_j at y -> -inf
// gives |X_j| = rho g 2k |A'_j| int_{-h}^0 f^2 dz = 2 rho omega C_g |A'_j| (as
// int f^2 = omega C_g / (g k)), and waves from the other side see A_j: so
// b_jj = (|X_j(+90 deg)|^2 + |X_j(-90 deg)|^2) / (4 rho g C_g), which for a
// symmetric section is |X_j|^2 / (2 rho g C_g) (deep water, C_g = g / 2 omega:
// omega |X|^2 / (rho g^2)).
struct Conservation {
  double energy = 0.0, haskind = 0.0;  // relative errors
};
Conservation conservation(const SectionSolution& solution, const CloseFitSolution& cf, int mode, const Environment& e) {
  const double omega = solution.coefficients().omega;
  const double Cg = group_velocity(omega, e);
  const double b = solution.coefficients().damping()(mode, mode);
  const auto m = static_cast<std::size_t>(mode);
  const double energy = e.rho * omega * omega * Cg / e.g *
                        (std::norm(cf.far_field_amplitude()[m]) + std::norm(cf.far_field_amplitude_starboard()[m]));
  const double haskind = (std::norm(solution.wave_force(0.5 * pi).total()[m]) +
                          std::norm(solution.wave_force(-0.5 * pi).total()[m])) /
                         (4.0 * e.rho * e.g * Cg);
  return {energy / b - 1.0, haskind / b - 1.0};
}

TEST(CloseFitDepthValidation, EnergyAndHaskindAtTwoAndOnePointFourDrafts) {
  // 1% at h/T = 2 and 1.4 for KT = 0.05..2 (measured: semicircle R = 5 m, 32
  // panels, <= 0.65% (sway at KT = 2); box 10 m x 5 m, 64 panels, <= 1.0% (heave
  // energy at KT = 2, h/T = 2), 0.3% up to KT = 1; the corners converge as 1/N).
  struct Case {
    Section section;
    int panels;
    std::vector<int> modes;
  };
  const std::vector<Case> cases{{semicircle(5.0), 32, {0, 1}}, {rectangle(10.0, 5.0), 64, {0, 1, 2}}};
  for (const Case& c : cases) {
    const CloseFit cf = close_fit(c.panels);
    const auto panels = cf.prepare(c.section);
    for (double hT : {2.0, 1.4}) {
      const Environment e = depth(hT * 5.0);
      for (double KT : {0.05, 0.1, 0.2, 0.35, 0.5, 0.75, 1.0, 1.5, 2.0}) {
        const auto sol = cf.solve(panels, std::sqrt(KT / 5.0 * e.g), e);
        for (int mode : c.modes) {
          const Conservation r = conservation(*sol, *sol, mode, e);
          EXPECT_LT(std::abs(r.energy), 0.0105) << "h/T " << hT << " KT " << KT << " mode " << mode;
          EXPECT_LT(std::abs(r.haskind), 0.01) << "h/T " << hT << " KT " << KT << " mode " << mode;
        }
      }
    }
  }
}

TEST(CloseFitDepthValidation, SqueezeFlowUnderABoxNearTheBottom) {
  // A box B x T over a gap c = h - T << B, heaving slowly: the water squeezed out
  // under the bottom, u(y) = V y / c, has kinetic energy rho V^2 B^3 / (24 c) per
  // unit length, i.e. a33 -> rho B^3 / (12 c) (e.g. Newman 1977 ch. 4's
  // lubrication argument; Faltinsen 1990 sec. 3). The corrections (the flow round
  // the bilges and outside) grow like c ln(B/c) / B relative, so the ratio falls
  // towards 1 as c -> 0 (measured 1.195, 1.129, 1.069, 1.042 at c/T = 0.1, 0.05,
  // 0.02, 0.01 with 64 panels, at 0.05 rad/s).
  const CloseFit cf = close_fit(64);
  const double B = 20.0, T = 5.0;
  const auto panels = cf.prepare(rectangle(B, T));
  std::vector<double> ratio;
  for (double cT : {0.1, 0.05, 0.02, 0.01}) {
    const double c = cT * T;
    const double a33 = cf.solve(panels, 0.05, depth(T + c))->coefficients().a33;
    ratio.push_back(a33 / (env.rho * B * B * B / (12.0 * c)));
  }
  for (std::size_t i = 1; i < ratio.size(); ++i) {
    EXPECT_LT(ratio[i], ratio[i - 1]);
    EXPECT_LT(ratio[i] - 1.0, 0.75 * (ratio[i - 1] - 1.0));
  }
  EXPECT_GT(ratio.back(), 1.0);
  EXPECT_LT(ratio.back(), 1.05);
}

TEST(CloseFitDepthValidation, LongWaveHeaveDampingAndForce) {
  // Long waves (k h, k B << 1): the heaving box pushes out the flux V B, half each
  // way, as waves of speed sqrt(g h): a = V B / (2 sqrt(g h)), so the radiated power
  // rho g a^2 sqrt(g h) = b33 V^2 / 2 gives b33 -> rho g B^2 / (2 sqrt(g h)) at any
  // depth; and the heave force of the long wave is its hydrostatic pressure on the
  // waterplane, rho g B zeta (C33 zeta per unit length), from any direction. Both
  // at omega = 0.01 rad/s (k B <= 0.03). Measured b33 ratio - 1 at 64 panels: 1.03%
  // at h/T = 1.05 (the panel error of the 0.25 m gap: 1.8% at 32 panels, the
  // same as the energy check's there), hence 1.5% for it; <= 0.5% deeper. The
  // force within 1e-4.
  const CloseFit cf = close_fit(64);
  const double B = 20.0, T = 5.0;
  const auto panels = cf.prepare(rectangle(B, T));
  for (double hT : {1.05, 1.4, 2.0, 4.0}) {
    const Environment e = depth(hT * T);
    const auto sol = cf.solve(panels, 0.01, e);
    const double long_wave = e.rho * e.g * B * B / (2.0 * std::sqrt(e.g * e.depth));
    EXPECT_NEAR(sol->coefficients().b33 / long_wave, 1.0, hT < 1.1 ? 0.015 : 0.005) << hT;
    for (double beta : {0.5 * pi, 0.75 * pi, pi}) {
      EXPECT_NEAR(std::abs(sol->wave_force(beta).total()[1]) / (e.rho * e.g * B), 1.0, 2e-4) << hT << " " << beta;
    }
  }
  // Deep water, for comparison: the long-wave force holds there too, approached
  // more slowly (K B ln(K B) terms: 6.5e-4 at K B = 2e-4).
  EXPECT_NEAR(std::abs(cf.solve(panels, 0.01, env)->wave_force(0.5 * pi).total()[1]) / (env.rho * env.g * B), 1.0, 1e-3);
}

TEST(CloseFitDepthValidation, EnergyAndReciprocityOfAnAsymmetricSection) {
  // The full 3 x 3 problem (no symmetry: four factor columns per node) of an
  // asymmetric contour (draft 1.1) at h = 1.6 and 2.5: b_ij from the far-field
  // amplitudes on both sides, (rho omega^2 C_g / g) Re(A_i A_j* + A'_i A'_j*), and
  // the reciprocity a_ij = a_ji, b_ij = b_ji, on the scale of the largest diagonal
  // term and with the tolerances of the same deep-water check
  // (test_closefit_multi.cpp: 3e-3 and 2e-3 at 128 panels, where the O(1/N)
  // discretisation error of the corners is 1.6e-3).
  const CloseFit cf = close_fit(128);
  const auto panels = cf.prepare(skew_section(false));
  for (double h : {1.6, 2.5}) {
    const Environment e = depth(h);
    for (double omega : {0.8, 1.5, 2.5}) {
      const auto sol = cf.solve(panels, omega, e);
      const double Cg = group_velocity(omega, e);
      const auto& A = sol->far_field_amplitude();
      const auto& Ap = sol->far_field_amplitude_starboard();
      const Eigen::Matrix3d& a = sol->added_mass_matrix();
      const Eigen::Matrix3d& b = sol->damping_matrix();
      const double sa = a.diagonal().cwiseAbs().maxCoeff(), sb = b.diagonal().cwiseAbs().maxCoeff();
      for (std::size_t i = 0; i < 3; ++i) {
        for (std::size_t j = 0; j < 3; ++j) {
          const auto ii = static_cast<Eigen::Index>(i), jj = static_cast<Eigen::Index>(j);
          const double energy = e.rho * omega * omega * Cg / e.g * std::real(A[i] * std::conj(A[j]) + Ap[i] * std::conj(Ap[j]));
          EXPECT_LT(std::abs(energy - b(ii, jj)), 3e-3 * sb) << "h " << h << " omega " << omega << " " << i << j;
          EXPECT_LT(std::abs(b(ii, jj) - b(jj, ii)), 2e-3 * sb) << "h " << h << " omega " << omega << " " << i << j;
          EXPECT_LT(std::abs(a(ii, jj) - a(jj, ii)), 2e-3 * sa) << "h " << h << " omega " << omega << " " << i << j;
        }
      }
    }
  }
}

TEST(CloseFitDepthValidation, RectangleHeaveAgainstEigenfunctionMatching) {
  // Close-fit (64 panels) against eigenfunction matching for the 20 m x 5 m box
  // at h/T = 1.05 to 4, KT = 0.02 to 1.5 (the csv), on the mode's scale
  // max(a33, b33/omega) as in test_closefit_lewis.cpp. Measured worst: a33 0.16%,
  // b33 0.47% of the scale (close-fit's O(1/N) corner error: 32 panels 2%, 128
  // panels 0.2% in b33 at h/T = 1.05, where the 0.25 m gap is finest); asked 0.3%
  // and 1%. Every fourth row of the csv is first re-derived from the matching code
  // with M = 50 modes (the file has M = 200; M = 50 differs from it by up to
  // 6.2e-4, measured over the table's depths).
  const test::Table t = test::read_table("rectangle_heave_finite_depth_matching_computed.csv");
  const CloseFit cf = close_fit(64);
  const double B = 20.0, T = 5.0;
  const auto panels = cf.prepare(rectangle(B, T));
  double worst_a = 0.0, worst_b = 0.0;
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    const Environment e = depth(t.number(r, "h_over_T") * T);
    const double omega = std::sqrt(t.number(r, "KT") / T * e.g);
    const double s = e.rho * B * T;
    const double a_ref = t.number(r, "a33_nd") * s, b_ref = t.number(r, "b33_nd") * s * omega;
    if (r % 4 == 0) {
      const std::complex<double> m = matching_test::rectangle_heave(0.5 * B, T, omega, e, 50);
      EXPECT_NEAR(m.real() / a_ref, 1.0, 1e-3) << r;
      EXPECT_NEAR(-m.imag() * omega / b_ref, 1.0, 1e-3) << r;
    }
    const SectionCoefficients c = cf.solve(panels, omega, e)->coefficients();
    const double scale = std::max(a_ref, b_ref / omega);
    const double ea = std::abs(c.a33 - a_ref) / scale, eb = std::abs(c.b33 - b_ref) / omega / scale;
    worst_a = std::max(worst_a, ea);
    worst_b = std::max(worst_b, eb);
    EXPECT_LT(ea, 3e-3) << "h/T " << t.number(r, "h_over_T") << " KT " << t.number(r, "KT") << ": " << c.a33 << " vs " << a_ref;
    EXPECT_LT(eb, 1e-2) << "h/T " << t.number(r, "h_over_T") << " KT " << t.number(r, "KT") << ": " << c.b33 << " vs " << b_ref;
  }
  std::printf("close-fit 64 panels vs matching: worst a33 %.2e, b33 %.2e of the mode scale\n", worst_a, worst_b);
}

}  // namespace
}  // namespace closefit_test
