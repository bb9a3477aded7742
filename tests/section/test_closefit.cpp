// Frank close-fit (close_fit.hpp) against published and exact results.
//
// Validation data (copied to tests/data with their source lines):
//  - semicircle_heave_ursell_multipole_computed.csv: Ursell (1949) multipole
//    solution, converged to ~1e-5;
//  - semicircle_sway_vugts1968_digitized.csv: Vugts (1968) theory curve, digitized
//    from plots (1-3% reading error);
//  - rectangle_infinite_fluid_added_mass_CA.csv: DNV-RP-H103 Table A-1 rectangle.

#include "seastrip/section/close_fit.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "seastrip/core/error.hpp"

namespace {

using namespace seastrip;
using cd = std::complex<double>;
constexpr double pi = std::numbers::pi;

// Rows of a reference CSV (first line '#' source, second line header).
std::vector<std::vector<std::string>> read_csv(const std::string& name) {
  std::ifstream in(std::string(SEASTRIP_SOURCE_DIR) + "/tests/data/" + name);
  EXPECT_TRUE(in.good()) << name;
  std::vector<std::vector<std::string>> rows;
  std::string line;
  bool header = true;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (header) {
      header = false;
      continue;
    }
    std::vector<std::string> cells;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) cells.push_back(cell);
    rows.push_back(cells);
  }
  return rows;
}

Section semicircle(double R, int points = 600) {
  std::vector<Point2> half;
  for (int k = 0; k <= points; ++k) {
    const double t = 0.5 * pi * k / points;
    half.emplace_back(R * std::sin(t), -R * std::cos(t));
  }
  half.back() = Point2(R, 0.0);
  return section_from_port_half(half);
}

Section rectangle(double B, double T) {
  return section_from_port_half({Point2(0.0, -T), Point2(0.5 * B, -T), Point2(0.5 * B, 0.0)});
}

CloseFit close_fit(int panels, bool lid = true) {
  CloseFitOptions o;
  o.panels = panels;
  o.suppress_irregular_frequencies = lid;
  return CloseFit(o);
}

const Environment env{};

TEST(CloseFitValidation, SemicircleHeaveAgainstUrsellMultipoles) {
  // 1%: the requirement; 64 panels on the half reach < 0.5% everywhere
  // (the reference itself is converged to 1e-5, so all of it is ours).
  const double R = 1.0, A = 0.5 * pi * R * R;
  const CloseFit cf = close_fit(64);
  const auto panels = cf.prepare(semicircle(R));
  double worst = 0.0;
  for (const auto& row : read_csv("semicircle_heave_ursell_multipole_computed.csv")) {
    const double KR = std::stod(row[0]);
    if (KR < 0.05 || KR > 3.0) continue;
    const double omega = std::sqrt(KR * env.g / R);
    const auto c = cf.solve(panels, omega, env)->coefficients();
    const double a33 = c.a33 / (env.rho * A);
    const double b33 = c.b33 / (env.rho * A) * std::sqrt(R / env.g);
    const double ea = std::abs(a33 / std::stod(row[2]) - 1.0), eb = std::abs(b33 / std::stod(row[3]) - 1.0);
    worst = std::max({worst, ea, eb});
    EXPECT_LT(ea, 0.01) << "KR " << KR << " a33 " << a33 << " vs " << row[2];
    EXPECT_LT(eb, 0.01) << "KR " << KR << " b33 " << b33 << " vs " << row[3];
  }
  RecordProperty("worst_relative_error", std::to_string(worst));
}

TEST(CloseFitValidation, SemicircleSwayAgainstVugts) {
  // Vugts' theory curve, digitized: 1-3% reading error. A reading error is a
  // distance on the plot, so the tolerance is 3% of the value with a floor of
  // 0.03 in the plotted non-dimensional units (2-3% of the axes' full scale,
  // ~1.3 for a22 and ~0.9 for b22), where the curves run near zero.
  const double R = 1.0, A = 0.5 * pi * R * R;
  const CloseFit cf = close_fit(64);
  const auto panels = cf.prepare(semicircle(R));
  int checked = 0;
  for (const auto& row : read_csv("semicircle_sway_vugts1968_digitized.csv")) {
    if (row[1] != "theory" || (row[0] != "a22" && row[0] != "b22")) continue;
    const double omega_nd = std::stod(row[2]);
    const double KR = omega_nd * omega_nd;
    if (KR < 0.05 || KR > 3.0) continue;
    const double omega = omega_nd * std::sqrt(env.g / R);
    const auto c = cf.solve(panels, omega, env)->coefficients();
    const double value = row[0] == "a22" ? c.a22 / (env.rho * A) : c.b22 / (env.rho * A) * std::sqrt(R / env.g);
    const double ref = std::stod(row[3]);
    EXPECT_LT(std::abs(value - ref), std::max(0.03 * std::abs(ref), 0.03)) << row[0] << " at " << omega_nd;
    ++checked;
  }
  EXPECT_GT(checked, 20);
}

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

TEST(CloseFitValidation, RectangleHighFrequencyHeaveAgainstDnv) {
  // At omega -> inf the free surface is phi = 0, so the half-immersed section is
  // half of its double body, a B x 2T rectangle in unbounded fluid moving across
  // its B side: a33(inf) = C_A rho pi (B/2)^2 / 2 with a/b = B/(2T) (DNV-RP-H103
  // Table A-1, DNV's C_A as recalled in the CSV, agreeing with its independent
  // panel column within 0.6%). 1%: the requirement; corners clustered.
  const auto rows = read_csv("rectangle_infinite_fluid_added_mass_CA.csv");
  std::map<double, double> ca;
  for (const auto& row : rows) ca[std::stod(row[0])] = std::stod(row[1]);
  for (auto [B, T] : {std::pair{2.0, 1.0}, std::pair{4.0, 1.0}, std::pair{2.0, 2.0}}) {
    const double a_over_b = B / (2.0 * T);
    ASSERT_TRUE(ca.count(a_over_b)) << a_over_b;
    const auto c = close_fit(64).infinite_frequency(rectangle(B, T), env);
    const double expected = 0.5 * ca[a_over_b] * env.rho * pi * 0.25 * B * B;
    EXPECT_NEAR(c.a33 / expected, 1.0, 0.01) << "B/T " << B / T;
  }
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
