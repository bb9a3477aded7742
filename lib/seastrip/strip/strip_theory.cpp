#include "seastrip/strip/strip_theory.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <limits>
#include <set>

#include "seastrip/core/dof.hpp"
#include "seastrip/core/error.hpp"
#include "seastrip/core/interpolation.hpp"
#include "seastrip/core/parallel.hpp"
#include "seastrip/wave/dispersion.hpp"

namespace seastrip {
namespace {

using cd = std::complex<double>;
constexpr cd I{0.0, 1.0};

// Sectional coefficients with the sway-roll terms moved from the waterline
// point O to the height of G. With z_G the body-frame height of G, the sway
// of O is eta2 + z_G eta4 and the roll moment about G is M4_O + z_G F2, so
// a24_G = a24 + z_G a22 and a44_G = a44 + 2 z_G a24 + z_G^2 a22 (likewise b).
struct SectionAtG {
  double a22, b22, a33, b33, a44, b44, a24, b24;
};

SectionAtG at_g(const SectionCoefficients& c, double zg) {
  return {c.a22, c.b22, c.a33, c.b33, c.a44 + 2.0 * zg * c.a24 + zg * zg * c.a22,
          c.b44 + 2.0 * zg * c.b24 + zg * zg * c.b22, c.a24 + zg * c.a22, c.b24 + zg * c.b22};
}

// The integrals of the incident wave's phase over one strip, x in
// [c - h/2, c + h/2], with the sectional force held constant over the strip
// (the strip-theory assumption), done exactly rather than by the midpoint rule
// (a Filon-type rule): with kappa = k cos(beta), u = kappa h / 2,
//   w0 = int e^{-i kappa x} dx   = h e^{-i kappa c} sinc(u)
//   w1 = int x e^{-i kappa x} dx = e^{-i kappa c} (c h sinc(u) + i h^2/2 sinc'(u)).
// The midpoint rule would be off by O((k h)^2), 4% at k h = 1; this way a
// prismatic hull's integrals are exact at any wavelength.
struct PhaseWeights {
  cd w0, w1;
};

PhaseWeights phase_weights(double kappa, double c, double h) {
  const double u = 0.5 * kappa * h;
  double sinc = 1.0, dsinc = 0.0;
  if (std::abs(u) < 1e-4) {
    sinc = 1.0 - u * u / 6.0;
    dsinc = -u / 3.0;
  } else {
    sinc = std::sin(u) / u;
    dsinc = (u * std::cos(u) - std::sin(u)) / (u * u);
  }
  const cd e = std::exp(-I * kappa * c);
  return {h * e * sinc, e * (c * h * sinc + I * 0.5 * h * h * dsinc)};
}

// The zero-speed strip integrals of STF (1970) Table 1 (U = 0) over the
// strips, for one sectional coefficient set per strip (null: an empty strip),
// with the sectional coefficients moved to G: a for added mass, b for damping.
struct Integrals {
  double s22 = 0, s24 = 0, s26 = 0, s44 = 0, s46 = 0, s66 = 0, s33 = 0, s35 = 0, s55 = 0;
};
struct StripIntegrals {
  Integrals a, b;
  // Couplings only an asymmetric section has (sway-heave c23, heave-roll c34),
  // moved to G like a24: the roll moment about G gains z_G F2, so
  // c34_G = c34 + z_G c23. With the section's motions eta2 + xi eta6,
  // eta3 - xi eta5, eta4 they reach the 6x6 as E^T c E per strip.
  Matrix6d asymmetric_a = Matrix6d::Zero(), asymmetric_b = Matrix6d::Zero();
};

template <class CoefficientsOf>
StripIntegrals integrate_strips(const std::vector<Strip>& strips, const Eigen::Vector3d& cog,
                                CoefficientsOf coefficients_of) {
  StripIntegrals s;
  const double zg = cog.z();
  auto add_asymmetric = [](Matrix6d& m, double c23, double c34, double m0, double m1, double m2) {
    using namespace dof;
    const struct {
      int i, j;
      double value;
    } entries[] = {{sway, heave, c23 * m0}, {sway, pitch, -c23 * m1}, {yaw, heave, c23 * m1},
                   {yaw, pitch, -c23 * m2}, {heave, roll, c34 * m0},  {pitch, roll, -c34 * m1}};
    for (const auto& e : entries) {
      m(e.i, e.j) += e.value;
      m(e.j, e.i) += e.value;
    }
  };
  for (std::size_t i = 0; i < strips.size(); ++i) {
    const SectionCoefficients* o = coefficients_of(i);
    if (!o) continue;
    const SectionAtG c = at_g(*o, zg);
    // Moments of the strip about G with the coefficients constant over it:
    // int dx = h, int xi dx = h xi_c, int xi^2 dx = h (xi_c^2 + h^2/12).
    const double h = strips[i].length, xc = strips[i].x - cog.x();
    const double m0 = h, m1 = h * xc, m2 = h * (xc * xc + h * h / 12.0);
    auto add = [&](Integrals& t, double c22, double c33, double c44, double c24) {
      t.s22 += c22 * m0;
      t.s24 += c24 * m0;
      t.s26 += c22 * m1;
      t.s44 += c44 * m0;
      t.s46 += c24 * m1;
      t.s66 += c22 * m2;
      t.s33 += c33 * m0;
      t.s35 -= c33 * m1;  // vertical motion at xi is eta3 - xi eta5 (pitch bow down)
      t.s55 += c33 * m2;
    };
    add(s.a, c.a22, c.a33, c.a44, c.a24);
    add(s.b, c.b22, c.b33, c.b44, c.b24);
    if (o->a23 != 0.0 || o->a34 != 0.0 || o->b23 != 0.0 || o->b34 != 0.0) {
      add_asymmetric(s.asymmetric_a, o->a23, o->a34 + zg * o->a23, m0, m1, m2);
      add_asymmetric(s.asymmetric_b, o->b23, o->b34 + zg * o->b23, m0, m1, m2);
    }
  }
  return s;
}

// The interpolation between encounter-grid nodes (StripTheory::radiation,
// excitation): a quantity q(omega) with q / omega a function of K = omega^2 / g
// alone (the damping, b = rho omega Im of the radiation potential's integral
// over the section, and the diffraction force, rho g k (omega_e / omega_0)
// times that integral at the encounter frequency: close_fit.cpp,
// wave_force_at_speed) is interpolated as q / omega and multiplied by omega
// again: the node's Lagrange weight times omega / omega_node.
double scaled_weight(double weight, double node, double omega) { return weight * omega / node; }

// Sums of weighted strip integrals: one set with weight w; and the added-mass
// integrals with weight wa, the damping integrals with wb.
void accumulate(Integrals& sum, const Integrals& t, double w) {
  sum.s22 += w * t.s22;
  sum.s24 += w * t.s24;
  sum.s26 += w * t.s26;
  sum.s44 += w * t.s44;
  sum.s46 += w * t.s46;
  sum.s66 += w * t.s66;
  sum.s33 += w * t.s33;
  sum.s35 += w * t.s35;
  sum.s55 += w * t.s55;
}
void accumulate(StripIntegrals& sum, const StripIntegrals& s, double wa, double wb) {
  accumulate(sum.a, s.a, wa);
  accumulate(sum.b, s.b, wb);
  sum.asymmetric_a += wa * s.asymmetric_a;
  sum.asymmetric_b += wb * s.asymmetric_b;
}
void accumulate(SectionAtG& sum, const SectionAtG& c, double wa, double wb) {
  sum.a22 += wa * c.a22;
  sum.a33 += wa * c.a33;
  sum.a44 += wa * c.a44;
  sum.a24 += wa * c.a24;
  sum.b22 += wb * c.b22;
  sum.b33 += wb * c.b33;
  sum.b44 += wb * c.b44;
  sum.b24 += wb * c.b24;
}

// The ship's degrees of freedom as matrix and vector indices (core/dof.hpp),
// so the assembly below reads like STF's Table 1.
using namespace dof;  // NOLINT(google-build-using-namespace): surge .. yaw

// STF (1970) Table 1: A and B (all but surge) from the strip integrals, the
// transom section t at x_A (xa about G), speed U and frequency of oscillation w.
void assemble_radiation(const StripIntegrals& s, const SectionAtG& t, double xa, double U, double w, Matrix6d& A,
                        Matrix6d& B) {
  const double q = U / (w * w), q2 = U * U / (w * w);
  // Heave and pitch (STF Table 1).
  A(heave, heave) = s.a.s33 - q * t.b33;
  B(heave, heave) = s.b.s33 + U * t.a33;
  A(heave, pitch) = s.a.s35 - q * s.b.s33 + q * xa * t.b33 - q2 * t.a33;
  B(heave, pitch) = s.b.s35 + U * s.a.s33 - U * xa * t.a33 - q2 * t.b33;
  A(pitch, heave) = s.a.s35 + q * s.b.s33 + q * xa * t.b33;
  B(pitch, heave) = s.b.s35 - U * s.a.s33 - U * xa * t.a33;
  A(pitch, pitch) = s.a.s55 + q2 * s.a.s33 - q * xa * xa * t.b33 + q2 * xa * t.a33;
  B(pitch, pitch) = s.b.s55 + q2 * s.b.s33 + U * xa * xa * t.a33 + q2 * xa * t.b33;
  // Sway, roll and yaw (STF Table 1).
  A(sway, sway) = s.a.s22 - q * t.b22;
  B(sway, sway) = s.b.s22 + U * t.a22;
  A(sway, roll) = A(roll, sway) = s.a.s24 - q * t.b24;
  B(sway, roll) = B(roll, sway) = s.b.s24 + U * t.a24;
  A(sway, yaw) = s.a.s26 + q * s.b.s22 - q * xa * t.b22 + q2 * t.a22;
  B(sway, yaw) = s.b.s26 - U * s.a.s22 + U * xa * t.a22 + q2 * t.b22;
  A(yaw, sway) = s.a.s26 - q * s.b.s22 - q * xa * t.b22;
  B(yaw, sway) = s.b.s26 + U * s.a.s22 + U * xa * t.a22;
  A(roll, roll) = s.a.s44 - q * t.b44;
  B(roll, roll) = s.b.s44 + U * t.a44;
  A(roll, yaw) = s.a.s46 + q * s.b.s24 - q * xa * t.b24 + q2 * t.a24;
  B(roll, yaw) = s.b.s46 - U * s.a.s24 + U * xa * t.a24 + q2 * t.b24;
  A(yaw, roll) = s.a.s46 - q * s.b.s24 - q * xa * t.b24;
  B(yaw, roll) = s.b.s46 + U * s.a.s24 + U * xa * t.a24;
  A(yaw, yaw) = s.a.s66 + q2 * s.a.s22 - q * xa * xa * t.b22 + q2 * xa * t.a22;
  B(yaw, yaw) = s.b.s66 + q2 * s.b.s22 + U * xa * xa * t.a22 + q2 * xa * t.b22;
  // STF derive their speed terms for port-starboard symmetric sections; the
  // asymmetric couplings enter with their zero-speed integrals at every speed.
  A += s.asymmetric_a;
  B += s.asymmetric_b;
}

// A contour without the points that lie on the straight line through their
// neighbours: a mesh's triangulation leaves such points where a cut crosses a
// facet's diagonal, and they change nothing of the 2D problem.
std::vector<Point2> corner_points(const WettedContour& c) {
  std::vector<Point2> out;
  const std::size_t n = c.points.size();
  for (std::size_t k = 0; k < n; ++k) {
    if (k > 0 && k + 1 < n) {
      const Point2 u = c.points[k] - out.back(), v = c.points[k + 1] - c.points[k];
      const double cross = u.y() * v.z() - u.z() * v.y();
      if (std::abs(cross) <= 1e-12 * u.norm() * v.norm() && u.dot(v) > 0.0) continue;
    }
    out.push_back(c.points[k]);
  }
  return out;
}

// The same 2D problem: equal contours once the points on straight runs are
// dropped, corner for corner within 1e-9 of the section's size.
bool same_contours(const Section& a, const Section& b) {
  if (a.contours.size() != b.contours.size()) return false;
  const double tol = 1e-9 * (a.waterline_breadth + a.draft);
  for (std::size_t c = 0; c < a.contours.size(); ++c) {
    if (a.contours[c].closed != b.contours[c].closed) return false;
    const std::vector<Point2> pa = corner_points(a.contours[c]), pb = corner_points(b.contours[c]);
    if (pa.size() != pb.size()) return false;
    for (std::size_t k = 0; k < pa.size(); ++k)
      if ((pa[k] - pb[k]).maxAbs() > tol) return false;
  }
  return true;
}

// The transom at the aft end x_A: the aftmost strip's section, with its area,
// waterline breadth and draft extrapolated linearly to x_A from the two
// aftmost strips (a pointed or cruiser stern runs to zero there, a transom or
// a barge's end does not), none below zero.
TransomGeometry find_transom(const std::vector<Strip>& strips, double x_aft, double max_area, double area_fraction) {
  TransomGeometry t;
  const Strip& s0 = strips.front();
  t.strip = 0;
  t.strip_x = s0.x;
  t.x = x_aft;
  auto at_aft_end = [&](auto member) {
    double v = s0.section.*member;
    if (strips.size() > 1) {
      const Strip& s1 = strips[1];
      v -= (s1.section.*member - s0.section.*member) / (s1.x - s0.x) * (s0.x - x_aft);
    }
    return std::max(0.0, v);
  };
  t.area = at_aft_end(&Section::area);
  t.breadth = at_aft_end(&Section::waterline_breadth);
  t.draft = at_aft_end(&Section::draft);
  t.area_fraction = max_area > 0.0 ? t.area / max_area : 0.0;
  t.wetted = t.area > area_fraction * max_area;
  return t;
}

// The encounter-frequency grid's nodes (ascending) and the frequency from
// which a stencil whose nodes all lie at or above it interpolates in
// 1/omega^2 instead of ln omega.
struct EncounterGrid {
  std::vector<double> nodes;
  double high_frequency = std::numeric_limits<double>::infinity();
};

// The encounter-frequency grid (StripTheoryOptions::encounter_frequency_step):
// nodes omega_j from the floor omega_0 up, each ln-step
//   h(omega) = ln(1 + step) max(min(15, max(1, omega / omega_c)), min(20, (omega_l / omega)^1.25)),
// with omega_l = 0.3 sqrt(g/d), omega_c = 0.5 sqrt(g/d), d the smaller of the
// draft and the half-breadth of the largest section. The step is `step`
// between omega_l and omega_c (K d from 0.09 to 0.25, K = omega^2 / g), where
// the sectional coefficients turn from their low- to their high-frequency
// forms, and grows where they flatten. What is interpolated (StripTheory::
// radiation, excitation) are the strip integrals of a and of b / omega_e and
// the diffraction force / omega_e, each a function of K alone; STF's speed
// terms (U / omega_e, U^2 / omega_e^2), which are most of A and B at low
// omega_e, are applied at omega_e itself. The 4-point Lagrange error is about
// h^4 times the fourth derivative, in the variable interpolated in, of what is
// interpolated:
// - below omega_l, in ln omega: the low-frequency forms (a ~ ln K d,
//   b / omega ~ const) are polynomials of degree 1 and 0 in ln omega, and
//   what they leave, K d ln K d, falls as omega^2;
// - above sqrt(g/d), K d = 1 (a stencil whose nodes all lie there), in
//   1/omega^2 = 1 / (g K): the high-frequency forms, a -> a_inf + O(1/K d)
//   and b / omega and the diffraction / omega_e approaching their limits as
//   series in 1/(K d), are low-degree polynomials there, which 4-point
//   Lagrange takes exactly to degree 3 (in ln omega even the first term,
//   (K d)^-1 = e^{-2 ln omega} / ..., leaves an error of 16 h^4 / 24 of it);
// so the step grows, linearly in omega above omega_c, as (omega_l/omega)^1.25
// below, to at most 15 times `step` above (nodes 35% apart at the default 2%) and 20
// times below; the growth laws and caps are the ones measured to keep the
// tests' errors (tests/strip/test_forward_speed.cpp) below their bounds by
// about 2x (docs/performance.md). On the S-175 (40 strips, 36 omega, 7
// headings) one speed needs 113 nodes (26 above 1 rad/s, where close-fit
// takes its 64-panel cap), against 159 (55) with the earlier square-root law
// in ln omega, and 258 distinct omega_e. Measured against exact solves at
// every omega_e: on the S-175 the RAOs differ by <= 5e-7 of each mode's
// largest with half-circle sections (smooth coefficients) and by 3e-5 with
// close-fit, whose panels are adapted to the frequency: the panel count's
// jumps between nodes, not the step, set most of that error.
//
// `solved`: frequencies whose sections a run solves anyway (its zero-speed
// wave frequencies, ascending). They become nodes, each at least half a step
// from the node before it (those closer are passed over, so that no two nodes
// crowd and the Lagrange weights stay those of a near-uniform stencil), and
// the gap up to the next is filled with the law's nodes from its lower end,
// their ln-spacing shrunk so that the last step lands on it: of the m law
// steps that reach past it, m - 1 new nodes, steps between about half the
// law's and the law's own. A solved frequency costs no new solve, and every
// step stays within the law's. With none, the law's nodes alone. The S-175 at
// 20 kn then uses 139 nodes, all 36 of its wave frequencies among them: 103
// new solves instead of 113.
EncounterGrid encounter_grid(double floor, double step, const Section& largest, double g,
                             std::span<const double> solved = {}) {
  EncounterGrid grid;
  if (!(step > 0.0)) return grid;
  double d = std::min(largest.draft, 0.5 * largest.waterline_breadth);
  if (!(d > 0.0)) d = largest.draft;  // a wholly submerged largest section has no waterline breadth
  if (!(d > 0.0 && std::isfinite(d))) return grid;  // no length to scale the grid by: every omega_e solved exactly
  const double scale = std::sqrt(g / d);  // omega at K d = 1
  const double wl = 0.3 * scale, wc = 0.5 * scale;
  const double max_growth_above = 15.0, max_growth_below = 20.0;
  const double h0 = std::log1p(step);
  auto law = [&](double w) {  // h(omega)
    return h0 * std::max(std::min(max_growth_above, std::max(1.0, w / wc)),
                         std::min(max_growth_below, std::pow(wl / w, 1.25)));
  };
  // Up to 10^4 sqrt(g/d), K d = 10^8; queries beyond are solved exactly.
  const double top = 1e4 * scale;
  double x = std::log(floor), w = floor;
  std::size_t f = 0;  // the next solved frequency
  while (w <= top) {
    grid.nodes.push_back(w);
    const double h = law(w);
    while (f < solved.size() && !(std::log(solved[f]) >= x + 0.5 * h)) ++f;
    if (f == solved.size() || solved[f] > top) {
      x += h;
      w = std::exp(x);
      continue;
    }
    const double xb = std::log(solved[f]);
    if (xb > x + h) {
      std::vector<double> law_nodes;  // ln omega of the law's nodes from x until one reaches xb
      double xm = x;
      do law_nodes.push_back(xm += law(std::exp(xm)));
      while (xm < xb);
      const double shrink = (xb - x) / (xm - x);
      law_nodes.pop_back();  // the one at or past xb, which xb replaces
      for (double xn : law_nodes) grid.nodes.push_back(std::exp(x + (xn - x) * shrink));
    }
    x = xb;
    w = solved[f++];
  }
  grid.high_frequency = scale;
  return grid;
}

}  // namespace

void StripTheoryOptions::validate() const {
  auto fail = [](const char* field, std::string constraint) {
    throw OptionError("StripTheoryOptions", field, std::move(constraint));
  };
  // Zero would let the sections be solved at omega_e = 0, where the 2D
  // coefficients diverge.
  if (!(min_encounter_frequency > 0.0 && std::isfinite(min_encounter_frequency)))
    fail("min_encounter_frequency",
         fmt::format("expected a finite fraction of sqrt(g/L) > 0, got {}", min_encounter_frequency));
  if (!(transom_area_fraction >= 0.0 && transom_area_fraction < 1.0))
    fail("transom_area_fraction",
         fmt::format("expected a fraction of the largest sectional area, 0 <= f < 1, got {}", transom_area_fraction));
  if (!(transom_froude_number > 0.0 && std::isfinite(transom_froude_number)))
    fail("transom_froude_number",
         fmt::format("expected a finite transom Froude number U/sqrt(g T_transom) > 0, got {}", transom_froude_number));
  if (!(surge_added_mass_fraction >= 0.0 && surge_added_mass_fraction <= 1.0))
    fail("surge_added_mass_fraction",
         fmt::format("expected a fraction of the displaced mass, 0 <= f <= 1, got {}", surge_added_mass_fraction));
  if (!(encounter_frequency_step >= 0.0 && encounter_frequency_step <= 0.1))
    fail("encounter_frequency_step",
         fmt::format("expected a relative step 0 <= s <= 0.1 (0: every encounter frequency solved exactly), got {}",
                     encounter_frequency_step));
}

StripTheory::StripTheory(std::vector<Strip> strips, const SectionModel& model, Environment env,
                         Eigen::Vector3d centre_of_gravity, double displaced_mass, StripTheoryOptions options)
    : strips_(std::move(strips)), model_(model), env_(env), cog_(centre_of_gravity), displaced_mass_(displaced_mass),
      options_(options) {
  options_.validate();
  if (strips_.empty()) throw Error("strip theory needs at least one strip");
  std::sort(strips_.begin(), strips_.end(), [](const Strip& a, const Strip& b) { return a.x < b.x; });
  double max_area = 0.0;
  for (const Strip& s : strips_) {
    length_ += s.length;
    max_area = std::max(max_area, s.section.area);
  }
  x_aft_ = strips_.front().x - 0.5 * strips_.front().length;
  // Frequency-independent work per distinct section, once (close-fit panels
  // its sections here). Sections of the same shape (the parallel middle body
  // of a barge or a ship) are solved once: the 2D problem depends on nothing
  // else. The first strip of a shape stands for the others. The distinct
  // sections are prepared on all cores (core/parallel.hpp).
  prepared_.resize(strips_.size());
  same_section_as_.resize(strips_.size());
  std::vector<std::size_t> distinct;
  for (std::size_t i = 0; i < strips_.size(); ++i) {
    same_section_as_[i] = i;
    if (strips_[i].section.empty()) continue;
    for (std::size_t j : distinct)
      if (same_contours(strips_[i].section, strips_[j].section)) {
        same_section_as_[i] = j;
        break;
      }
    if (same_section_as_[i] == i) distinct.push_back(i);
  }
  parallel_for(distinct.size(), [&](std::size_t t) {
    const std::size_t i = distinct[t];
    try {
      prepared_[i] = model_.prepare_section(strips_[i].section);
    } catch (const Error& e) {
      throw Error(fmt::format("strip {} at x = {:.4g} m ({} method): {}", i + 1, strips_[i].x, model_.name(), e.what()));
    }
  });
  transom_geometry_ = find_transom(strips_, x_aft_, max_area, options_.transom_area_fraction);
  if (options_.transom == TransomTerms::on || (options_.transom == TransomTerms::automatic && transom_geometry_.wetted))
    transom_ = 0;
  const Strip& largest = *std::max_element(strips_.begin(), strips_.end(), [](const Strip& a, const Strip& b) {
    return a.section.area < b.section.area;
  });
  largest_strip_ = static_cast<std::size_t>(&largest - strips_.data());
  set_encounter_grid({});
}

void StripTheory::set_encounter_grid(std::span<const double> solved) const {
  const EncounterGrid grid = encounter_grid(solve_frequency(0.0), options_.encounter_frequency_step,
                                            strips_[largest_strip_].section, env_.g, solved);
  grid_ = grid.nodes;
  grid_high_frequency_ = grid.high_frequency;
  grid_log_.resize(grid_.size());
  std::transform(grid_.begin(), grid_.end(), grid_log_.begin(), [](double w) { return std::log(w); });
}

double StripTheory::transom_froude_number(double speed) const {
  const double t = transom_geometry_.draft;
  return t > 0.0 ? std::abs(speed) / std::sqrt(env_.g * t) : std::numeric_limits<double>::infinity();
}

TransomDecision StripTheory::transom_decision(double speed) const {
  TransomDecision d;
  d.speed = speed;
  d.froude_number = transom_froude_number(speed);
  switch (options_.transom) {
    case TransomTerms::on:
      d.applied = true;
      d.reason = TransomReason::set_on;
      break;
    case TransomTerms::off:
      d.reason = TransomReason::set_off;
      break;
    case TransomTerms::automatic:
      // STF's end terms assume the flow leaves the transom's lower edge clear
      // (a dry, ventilated transom). Below the critical transom Froude number
      // the flow behind the transom recirculates and wets it, and the terms'
      // premise fails (StripTheoryOptions; docs/references.md#doctors2007).
      if (!transom_geometry_.wetted) {
        d.reason = TransomReason::no_wetted_transom;
      } else if (d.froude_number >= options_.transom_froude_number) {
        d.applied = true;
        d.reason = TransomReason::dry_transom;
      } else {
        d.reason = TransomReason::wet_transom;
      }
      break;
  }
  return d;
}

NumericSettings StripTheory::settings() const {
  return {{"min_encounter_frequency", options_.min_encounter_frequency},
          {"transom", std::string(name_of(kTransomTermsNames, options_.transom))},
          {"transom_area_fraction", options_.transom_area_fraction},
          {"transom_froude_number", options_.transom_froude_number},
          {"surge_added_mass_fraction", options_.surge_added_mass_fraction},
          {"encounter_frequency_step", options_.encounter_frequency_step}};
}

double StripTheory::solve_frequency(double encounter_frequency) const {
  const double floor = options_.min_encounter_frequency * std::sqrt(env_.g / length_);
  return std::max(std::abs(encounter_frequency), floor);
}

const StripTheory::SectionSet& StripTheory::sections_at(double frequency) const {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    auto it = cache_.find(frequency);
    if (it != cache_.end()) return *it->second;
  }
  solve_frequencies({frequency});
  std::lock_guard<std::mutex> lock(mutex_);
  return *cache_.at(frequency);
}

void StripTheory::solve_frequencies(const std::vector<double>& frequencies) const {
  std::lock_guard<std::mutex> lock(mutex_);
  // The frequencies not yet solved, each once, in the order given.
  std::vector<double> todo;
  std::set<double> queued;
  for (double f : frequencies)
    if (!cache_.contains(f) && queued.insert(f).second) todo.push_back(f);
  if (todo.empty()) return;
  std::vector<std::size_t> distinct;  // strips solved (not empty, first of their shape)
  for (std::size_t i = 0; i < strips_.size(); ++i)
    if (prepared_[i]) distinct.push_back(i);
  const std::size_t n = strips_.size();
  std::vector<std::unique_ptr<SectionSet>> sets(todo.size());
  for (auto& set : sets) {
    set = std::make_unique<SectionSet>();
    set->solutions.resize(n);
  }
  // The strip-frequency pairs are independent 2D problems: one pool of work for
  // all cores (core/parallel.hpp). The section models keep no mutable state
  // (close-fit's finer panellings and per-depth terms are made under a lock), so
  // solve() is safe to call concurrently.
  parallel_for(todo.size() * distinct.size(), [&](std::size_t t) {
    const std::size_t f = t / distinct.size(), i = distinct[t % distinct.size()];
    const Strip& s = strips_[i];
    try {
      sets[f]->solutions[i] = prepared_[i]->solve(todo[f], env_);
    } catch (const Error& e) {
      throw Error(fmt::format("strip {} at x = {:.4g} m ({} method), frequency of oscillation {:g} rad/s: {}", i + 1,
                              s.x, model_.name(), todo[f], e.what()));
    }
  });
  for (std::size_t f = 0; f < todo.size(); ++f) {
    SectionSet& set = *sets[f];
    for (std::size_t i = 0; i < n; ++i)
      if (same_section_as_[i] != i) set.solutions[i] = set.solutions[same_section_as_[i]];
    for (std::size_t i = 0; i < n; ++i) {
      if (!set.solutions[i]) continue;
      for (const std::string& w : set.solutions[i]->warnings()) {
        std::string line = fmt::format("strip {} at x = {:.4g} m: {}", i + 1, strips_[i].x, w);
        if (warning_lines_.insert(line).second) warnings_.push_back(std::move(line));
      }
    }
    cache_.emplace(todo[f], std::move(sets[f]));
  }
}

void StripTheory::plan_frequencies(const std::vector<double>& frequencies, double speed) const {
  plan_frequencies(std::map<double, std::vector<double>>{{speed, frequencies}});
}

void StripTheory::plan_frequencies(const std::map<double, std::vector<double>>& frequencies_by_speed) const {
  // Per forward speed, the two ways of serving it: each frequency solved
  // exactly, or the grid nodes its stencils use.
  struct Ways {
    double speed = 0.0;
    std::vector<double> exact, grid;
  };
  std::vector<Ways> speeds;
  std::vector<double> zero_speed;
  // Zero speed first, since its frequencies can change the grid the forward
  // speeds' stencils are taken on: until a forward speed has used the grid,
  // every frequency planned at zero speed so far becomes a node where it falls
  // within the grid's steps (encounter_grid); solved anyway, they serve the
  // forward speeds too.
  if (const auto it = frequencies_by_speed.find(0.0); it != frequencies_by_speed.end()) {
    for (double w : it->second) zero_speed.push_back(std::abs(w));
    std::lock_guard<std::mutex> lock(mutex_);
    if (!grid_in_use_) {
      zero_speed_planned_.insert(zero_speed.begin(), zero_speed.end());
      const std::vector<double> solved(zero_speed_planned_.begin(), zero_speed_planned_.end());
      set_encounter_grid(solved);
    }
  }
  for (const auto& [speed, frequencies] : frequencies_by_speed) {
    if (speed == 0.0) continue;
    Ways ways{speed, {}, {}};
    double highest = 0.0;
    for (double we : frequencies) highest = std::max(highest, solve_frequency(we));
    // The speed's stencils reach no further than the first node at or above
    // its highest encounter frequency: a centred stencil there would solve the
    // sections at two nodes above every frequency asked, which with the grid's
    // wide steps at high omega_e can lie beyond what a method can solve (the
    // half-circle's K B/2 = 200). The stencils of the top interval lean down.
    {
      const std::size_t n = grid_.size();
      const std::size_t top = static_cast<std::size_t>(std::lower_bound(grid_.begin(), grid_.end(), highest) - grid_.begin());
      std::lock_guard<std::mutex> lock(mutex_);
      if (top < n) last_node_[speed] = std::max<std::size_t>(top, 3);
      else last_node_.erase(speed);
    }
    std::set<double> exact_set, grid_set;
    for (double we : frequencies) {
      const double w = solve_frequency(we);
      if (exact_set.insert(w).second) ways.exact.push_back(w);
      const Stencil st = encounter_stencil(w, speed, false);
      for (int a = 0; a < st.count; ++a)
        if (grid_set.insert(st.node[static_cast<std::size_t>(a)]).second) ways.grid.push_back(st.node[static_cast<std::size_t>(a)]);
    }
    speeds.push_back(std::move(ways));
  }
  // Which speeds to solve exactly: the choice that needs the fewest new solves
  // over all the speeds together, since the speeds served on the grid share its
  // nodes. Decided one speed at a time, a speed whose exact solves are fewer
  // than its own stencils' nodes would be solved exactly even where the other
  // speeds' stencils need most of those nodes anyway (head seas at several
  // speeds: each speed's 61 encounter frequencies against some 70 nodes, which
  // the speeds share). A local search from all speeds on the grid: a speed
  // moves to exact solves where that needs no more new solves in all (ties go
  // to exact solves, free of the grid's interpolation error), until none
  // moves. With one speed this is the comparison of its two ways.
  std::vector<bool> exact(speeds.size(), false);
  auto union_of = [&](const std::vector<bool>& choice) {
    std::vector<double> all = zero_speed;
    std::set<double> seen(all.begin(), all.end());
    for (std::size_t s = 0; s < speeds.size(); ++s)
      for (double w : choice[s] ? speeds[s].exact : speeds[s].grid)
        if (seen.insert(w).second) all.push_back(w);
    return all;
  };
  auto fresh = [&](const std::vector<double>& ws) {
    std::lock_guard<std::mutex> lock(mutex_);
    return static_cast<std::size_t>(std::count_if(ws.begin(), ws.end(), [&](double w) { return !cache_.contains(w); }));
  };
  std::size_t cost = fresh(union_of(exact));
  for (bool moved = true; moved;) {
    moved = false;
    for (std::size_t s = 0; s < speeds.size(); ++s) {
      if (exact[s]) continue;
      std::vector<bool> trial = exact;
      trial[s] = true;
      if (const std::size_t c = fresh(union_of(trial)); c <= cost) {
        exact = std::move(trial), cost = c, moved = true;
      }
    }
  }
  {
    std::lock_guard<std::mutex> lock(mutex_);
    for (std::size_t s = 0; s < speeds.size(); ++s) {
      if (exact[s]) exact_speeds_.insert(speeds[s].speed);
      else exact_speeds_.erase(speeds[s].speed);
    }
  }
  // New solves either way (frequencies already cached cost nothing).
  solve_frequencies(union_of(exact));
}

bool StripTheory::solves_exactly_at(double speed) const {
  std::lock_guard<std::mutex> lock(mutex_);
  return exact_speeds_.contains(speed);
}

std::vector<std::string> StripTheory::warnings() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return warnings_;
}

std::size_t StripTheory::distinct_section_count() const {
  std::size_t n = 0;
  for (const auto& p : prepared_) n += p != nullptr;
  return n;
}

std::size_t StripTheory::solved_frequency_count() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return cache_.size();
}

StripTheory::Stencil StripTheory::encounter_stencil(double w, std::size_t last) const {
  Stencil st;
  st.node[0] = w;
  const std::size_t n = std::min(grid_.size(), last + 1);
  // Beyond the grid (no step, or past its last nodes): solved exactly.
  if (n < 4 || !(w >= grid_.front()) || w > grid_[n - 1] || (n == grid_.size() && w > grid_[n - 2])) return st;
  const double x = std::log(w);
  // The interval [x_j, x_j+1) holding x, and a node it lands on.
  const std::size_t j = static_cast<std::size_t>(std::upper_bound(grid_log_.begin(), grid_log_.end(), x) -
                                                 grid_log_.begin()) - 1;
  for (std::size_t c : {j, j + 1})
    if (std::abs(x - grid_log_[c]) < 1e-9 * (grid_log_[j + 1] - grid_log_[j])) {
      st.node[0] = grid_[c];
      return st;
    }
  // Nodes j - 1 .. j + 2 around x, shifted up at the bottom of the grid and
  // down at the last node allowed; 4-point Lagrange weights in ln omega, or
  // in 1/omega^2 where all four nodes lie at K d >= 1 (encounter_grid).
  const std::size_t j0 = std::min(std::max<std::size_t>(j, 1) - 1, n - 4);
  st.count = 4;
  const bool high = grid_[j0] >= grid_high_frequency_;
  std::array<double, 4> v;
  for (std::size_t a = 0; a < 4; ++a) v[a] = high ? 1.0 / (grid_[j0 + a] * grid_[j0 + a]) : grid_log_[j0 + a];
  const std::array<double, 4> weight = lagrange_weights(v, high ? 1.0 / (w * w) : x);
  for (std::size_t a = 0; a < 4; ++a) {
    st.node[a] = grid_[j0 + a];
    st.weight[a] = weight[a];
  }
  return st;
}

StripTheory::Stencil StripTheory::encounter_stencil(double w, double speed, bool planned) const {
  std::size_t last = 0;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    grid_in_use_ = true;  // the grid stays as it is from here on (plan_frequencies)
    last = grid_.size();
    if (planned && exact_speeds_.contains(speed)) return Stencil{1, {w, 0.0, 0.0, 0.0}, {1.0, 0.0, 0.0, 0.0}};
    if (const auto it = last_node_.find(speed); it != last_node_.end()) last = it->second;
  }
  return encounter_stencil(w, last);
}

RadiationMatrices StripTheory::radiation(double encounter_frequency, double speed) const {
  const double w = speed == 0.0 ? encounter_frequency : solve_frequency(encounter_frequency);
  if (!(w > 0.0)) throw Error(fmt::format("frequency of oscillation must be positive, got {}", encounter_frequency));
  if (speed == 0.0) return radiation_solved_at(w, speed);
  RadiationMatrices out = radiation_solved_at(encounter_stencil(w, speed), w, speed);
  out.encounter_frequency = encounter_frequency;
  return out;
}

StripTheory::SectionSolutionsAt StripTheory::section_solutions(double encounter_frequency, double speed) const {
  const double w = speed == 0.0 ? std::abs(encounter_frequency) : solve_frequency(encounter_frequency);
  if (!(w > 0.0)) throw Error(fmt::format("frequency of oscillation must be positive, got {}", encounter_frequency));
  const Stencil st = speed == 0.0 ? Stencil{1, {w, 0.0, 0.0, 0.0}, {1.0, 0.0, 0.0, 0.0}} : encounter_stencil(w, speed);
  SectionSolutionsAt out;
  out.count = st.count;
  for (int a = 0; a < st.count; ++a) {
    const auto i = static_cast<std::size_t>(a);
    out.weight[i] = st.weight[i];
    out.frequency[i] = st.node[i];
    out.solutions[i] = &sections_at(st.node[i]).solutions;
  }
  return out;
}

RadiationMatrices StripTheory::radiation_solved_at(double w, double speed) const {
  return radiation_solved_at(Stencil{1, {w, 0.0, 0.0, 0.0}, {1.0, 0.0, 0.0, 0.0}}, w, speed);
}

RadiationMatrices StripTheory::radiation_solved_at(const Stencil& st, double w, double speed) const {
  // What is interpolated are the strip integrals of the sectional coefficients
  // and the transom's, each a function of the frequency of oscillation alone;
  // STF's speed terms (U / omega_e, U^2 / omega_e^2 in Table 1) are then
  // applied at w itself, not interpolated between nodes. The damping enters
  // as b / omega_e (section_weight): a function of K = omega_e^2 / g alone
  // (b = rho omega Im of the potential's integral, docs/conventions.md).
  StripIntegrals s;
  SectionAtG t{0, 0, 0, 0, 0, 0, 0, 0};
  const bool with_transom = transom_ >= 0 && transom_decision(speed).applied;
  for (int a = 0; a < st.count; ++a) {
    const auto n = static_cast<std::size_t>(a);
    const double wa = st.weight[n], wb = scaled_weight(st.weight[n], st.node[n], w);
    const SectionSet& set = sections_at(st.node[n]);
    const StripIntegrals si = integrate_strips(strips_, cog_, [&](std::size_t i) -> const SectionCoefficients* {
      return set.solutions[i] ? &set.solutions[i]->coefficients() : nullptr;
    });
    // Transom (aft end) section coefficients, STF's a^A, b^A at x_A: those of the
    // aftmost strip, the nearest section solved.
    const SectionAtG ta = with_transom && set.solutions[transom_]
                              ? at_g(set.solutions[transom_]->coefficients(), cog_.z())
                              : SectionAtG{0, 0, 0, 0, 0, 0, 0, 0};
    if (st.count == 1) {  // a node or an exact solve: the numbers themselves
      s = si;
      t = ta;
    } else {
      accumulate(s, si, wa, wb);
      accumulate(t, ta, wa, wb);
    }
  }
  RadiationMatrices out;
  out.encounter_frequency = out.solved_frequency = w;
  out.added_mass(surge, surge) = options_.surge_added_mass_fraction * displaced_mass_;
  assemble_radiation(s, t, x_aft_ - cog_.x(), speed, w, out.added_mass, out.damping);
  return out;
}

Matrix6d infinite_frequency_added_mass(const std::vector<Strip>& strips, const SectionModel& model,
                                       const Environment& env, const Eigen::Vector3d& centre_of_gravity,
                                       double displaced_mass, const StripTheoryOptions& options) {
  options.validate();
  std::vector<SectionCoefficients> limit(strips.size());
  for (std::size_t i = 0; i < strips.size(); ++i)
    if (!strips[i].section.empty()) limit[i] = model.infinite_frequency(strips[i].section, env);
  const StripIntegrals s = integrate_strips(strips, centre_of_gravity, [&](std::size_t i) -> const SectionCoefficients* {
    return strips[i].section.empty() ? nullptr : &limit[i];
  });
  Matrix6d a = Matrix6d::Zero(), b = Matrix6d::Zero();
  a(surge, surge) = options.surge_added_mass_fraction * displaced_mass;
  assemble_radiation(s, SectionAtG{0, 0, 0, 0, 0, 0, 0, 0}, 0.0, 0.0, 1.0, a, b);
  return a;
}

WaveExcitation StripTheory::excitation(double wave_frequency, double heading_rad, double speed) const {
  if (!(wave_frequency > 0.0)) throw Error(fmt::format("wave frequency must be positive, got {}", wave_frequency));
  // The finite-depth wavenumber (k tanh kh = omega^2 / g; deep water omega^2 / g):
  // the sections are solved in the same water.
  const double k = wavenumber(wave_frequency, env_);
  const double cb = std::cos(heading_rad);
  const double we = wave_frequency - k * speed * cb;  // encounter frequency (seed eq. 3.29)
  WaveExcitation out;
  if (speed == 0.0) {
    const ExcitationNode node{wave_frequency, 1.0, 1.0};
    out = excitation_solved_at(wave_frequency, heading_rad, speed, std::span(&node, 1)).strips;
  } else {
    const double w = solve_frequency(we);
    const Stencil st = encounter_stencil(w, speed);
    // The sums over the strips at the stencil's nodes: the Froude-Krylov force
    // with the Lagrange weights; the diffraction, rho g k (omega_e / omega_0)
    // times an integral of the radiation potentials at omega_e (SectionSolution,
    // close_fit.cpp), as diffraction / omega_e (scaled_weight). The surge
    // Morison term, the same at every node, is taken once. STF's speed terms
    // -U/(i omega_e) int h3 and +U/(i omega_e) int h2 (eqs. 38-41) and the
    // transom's are then taken at w itself. (A node or an exact solve: the
    // numbers themselves, weights 1.)
    std::array<ExcitationNode, 4> nodes{};
    for (int a = 0; a < st.count; ++a) {
      const auto n = static_cast<std::size_t>(a);
      nodes[n] = st.count == 1 ? ExcitationNode{st.node[0], 1.0, 1.0}
                               : ExcitationNode{st.node[n], st.weight[n], scaled_weight(st.weight[n], st.node[n], w)};
    }
    const ExcitationSums sum =
        excitation_solved_at(wave_frequency, heading_rad, speed,
                             std::span<const ExcitationNode>(nodes.data(), static_cast<std::size_t>(st.count)));
    out = sum.strips;
    // STF eqs. 38-41: the forward-speed parts of the diffraction, -U/(i omega_e)
    // int h3 in pitch and +U/(i omega_e) int h2 in yaw, plus the transom terms.
    const cd u = speed / (I * w);
    out.diffraction(pitch) -= u * sum.h3_sum;
    out.diffraction(yaw) += u * sum.h2_sum;
    if (sum.with_transom) {
      const double xa = x_aft_ - cog_.x();
      out.diffraction(sway) += u * sum.transom[0];
      out.diffraction(heave) += u * sum.transom[1];
      out.diffraction(roll) += u * sum.transom[2];
      out.diffraction(pitch) -= u * xa * sum.transom[1];
      out.diffraction(yaw) += u * xa * sum.transom[0];
    }
  }
  if (we < 0.0) {
    // Overtaking waves: Re{F e^{i omega_e t}} = Re{conj(F) e^{i |omega_e| t}}.
    out.froude_krylov = out.froude_krylov.conjugate();
    out.diffraction = out.diffraction.conjugate();
  }
  return out;
}

StripTheory::ExcitationSums StripTheory::excitation_solved_at(double wave_frequency, double heading_rad,
                                                             double speed, std::span<const ExcitationNode> nodes) const {
  const double k = wavenumber(wave_frequency, env_);
  const double cb = std::cos(heading_rad);
  std::array<const SectionSet*, 4> sets{};
  for (std::size_t n = 0; n < nodes.size(); ++n) sets[n] = &sections_at(nodes[n].frequency);
  const SectionSet& set = *sets[0];
  // Strip i's wave force: one solution's own, or the stencil's weighted sum.
  const auto wave_force = [&](std::size_t i) {
    if (nodes.size() == 1)
      return speed == 0.0 ? set.solutions[i]->wave_force(heading_rad)
                          : set.solutions[i]->wave_force_at_speed(heading_rad, wave_frequency);
    std::array<WeightedSolution, 4> stencil{};
    for (std::size_t n = 0; n < nodes.size(); ++n)
      stencil[n] = {sets[n]->solutions[i].get(), nodes[n].froude_krylov_weight, nodes[n].diffraction_weight};
    return set.solutions[i]->weighted_wave_force_at_speed(std::span(stencil.data(), nodes.size()), heading_rad,
                                                         wave_frequency);
  };
  // (Strips i and j share their wave force where they share every node's solution.)
  const auto same_solutions = [&](std::size_t i, std::size_t j) {
    for (std::size_t n = 0; n < nodes.size(); ++n)
      if (sets[n]->solutions[i] != sets[n]->solutions[j]) return false;
    return true;
  };
  const double zg = cog_.z();
  const double rg = env_.rho * env_.g;

  ExcitationSums sums;
  WaveExcitation& out = sums.strips;
  cd& h2_sum = sums.h2_sum;  // int h dx, for STF's speed terms in pitch and yaw
  cd& h3_sum = sums.h3_sum;
  // Strips of the same section share its solution (solve_frequencies), and so
  // its wave force: evaluated once per distinct section, taken by the others
  // (the same function of the same solution, so the same numbers). On a barge's
  // parallel body this is most of the excitation's cost.
  std::vector<SectionWaveForce> forces(strips_.size());
  for (std::size_t i = 0; i < strips_.size(); ++i) {
    const Strip& s = strips_[i];
    if (!set.solutions[i]) continue;
    // int over the strip of e^{-i k x cos(beta)} (crest at the origin) and of xi times it, xi = x - x_G.
    const PhaseWeights pw = phase_weights(k * cb, s.x, s.length);
    const cd w0 = pw.w0, wxi = pw.w1 - cog_.x() * pw.w0;
    const std::size_t first = same_section_as_[i];
    forces[i] = first == i || !same_solutions(first, i) ? wave_force(i) : forces[first];
    const SectionWaveForce& f = forces[i];
    const cd fk4 = f.froude_krylov[section_mode::roll] + zg * f.froude_krylov[section_mode::sway];
    const cd h4 = f.diffraction[section_mode::roll] + zg * f.diffraction[section_mode::sway];
    out.froude_krylov(sway) += f.froude_krylov[section_mode::sway] * w0;
    out.froude_krylov(heave) += f.froude_krylov[section_mode::heave] * w0;
    out.froude_krylov(roll) += fk4 * w0;
    out.froude_krylov(pitch) -= f.froude_krylov[section_mode::heave] * wxi;
    out.froude_krylov(yaw) += f.froude_krylov[section_mode::sway] * wxi;
    const cd h2 = f.diffraction[section_mode::sway] * w0, h3 = f.diffraction[section_mode::heave] * w0;
    out.diffraction(sway) += h2;
    out.diffraction(heave) += h3;
    out.diffraction(roll) += h4 * w0;
    out.diffraction(pitch) -= f.diffraction[section_mode::heave] * wxi;
    out.diffraction(yaw) += f.diffraction[section_mode::sway] * wxi;
    h2_sum += h2;
    h3_sum += h3;
    // Surge: the incident pressure gradient dp/dx = -i k cos(beta) p over the
    // section's area, p = rho g e^{k z} at its centroid (cosh k(z + h) / cosh kh
    // in finite depth, wave/dispersion.hpp), times (1 + a11/M) for the Morison
    // diffraction part (StripTheoryOptions).
    const cd fk1 = I * k * cb * rg * s.section.area * pressure_depth_factor(k, s.section.centroid.z(), env_) * w0;
    out.froude_krylov(surge) += fk1;
    out.diffraction(surge) += options_.surge_added_mass_fraction * fk1;
    // Its moment about G, (r x F)_y = (z_c - z_G) F1: in long waves it turns the
    // pitch moment into the wave slope times the whole C55, rho g (I_L + V (z_B - z_G)).
    const double arm = s.section.centroid.z() - zg;
    out.froude_krylov(pitch) += arm * fk1;
    out.diffraction(pitch) += arm * options_.surge_added_mass_fraction * fk1;
  }
  if (speed != 0.0 && transom_ >= 0 && set.solutions[transom_] && transom_decision(speed).applied) {
    // The transom's wave force at x_A for STF's end terms (excitation): its
    // strip's, which the loop above has.
    const SectionWaveForce& f = forces[static_cast<std::size_t>(transom_)];
    const cd phase = std::exp(-I * k * x_aft_ * cb);
    sums.with_transom = true;
    sums.transom << f.diffraction[section_mode::sway] * phase, f.diffraction[section_mode::heave] * phase,
        (f.diffraction[section_mode::roll] + zg * f.diffraction[section_mode::sway]) * phase;
  }
  return sums;
}

}  // namespace seastrip
