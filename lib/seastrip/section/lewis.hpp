#pragma once
// Lewis-form sections and their Ursell-Tasai radiation/diffraction solution.
//
// Lewis (1929) maps the outside of the unit circle conformally onto the fluid
// round a section of given breadth B, draft T and area coefficient sigma. We
// write the map with the complex coordinate Q = u + i y (u = -z the depth, y to
// port) and the mapped variable varsigma = e^{alpha + i theta}:
//
//   Q = M_s (varsigma - a1 / varsigma + a3 / varsigma^3),
//
// so the contour (alpha = 0) is
//   y = M_s ((1 + a1) sin(theta) - a3 sin(3 theta)),
//   z = -M_s ((1 - a1) cos(theta) + a3 cos(3 theta)),   theta = 0 keel, pi/2 waterline,
// as in Journee & Massie, Offshore Hydromechanics (2001) sec. 7.3, eqs. 7.88-7.95.
//
// The radiation problem is solved by Ursell's (1949) multipole expansion as
// Tasai (1959) extended it to Lewis forms and as the SEAWAY theoretical manual
// (Journee & Adegeest 2003, TU Delft report 1370, ch. 4) describes it: a wave
// source (heave) or wave dipole (sway, roll) at the origin plus multipoles in
// varsigma that each satisfy the free-surface condition, their strengths fitted
// to the body condition (on the stream function) by least squares at points on
// the contour. Deep water only: in water of finite depth the model solves the
// exact Lewis contour by close-fit with the finite-depth Green function
// (close_fit.hpp, finite_depth_green.hpp) instead, since Ursell's multipoles
// satisfy the deep-water free-surface condition term by term and would need a
// new expansion for the bottom.

#include <complex>
#include <memory>
#include <string>
#include <vector>

#include "seastrip/core/environment.hpp"
#include "seastrip/geometry/section.hpp"
#include "seastrip/section/section_model.hpp"

namespace seastrip {

// The two-parameter Lewis form of a section.
struct LewisForm {
  double breadth = 0.0;           // B [m] (as fitted: see `adjusted`)
  double draft = 0.0;             // T [m]
  double area_coefficient = 0.0;  // sigma = A / (B T), the value the form has
  double half_breadth_draft_ratio = 0.0;  // H0 = B / (2 T)
  double a1 = 0.0, a3 = 0.0;      // mapping coefficients (eqs. 7.91-7.93)
  double scale = 0.0;             // M_s = B / (2 (1 + a1 + a3)) [m] (eq. 7.90)
  bool adjusted = false;          // true when sigma was moved into the valid range
  std::vector<std::string> warnings;  // why it was adjusted (the caller adds the strip name)

  // Point on the contour at the mapping angle theta (0 keel, +-pi/2 waterline), (y, z).
  Point2 point(double theta) const;
  // The port half (keel to waterline), n + 1 points uniform in theta.
  std::vector<Point2> port_half(int n) const;
};

// The area coefficients between which a Lewis form of the given H0 = B/(2T)
// exists and maps conformally without a re-entrant contour (eq. 7.95):
//   3 pi/32 (2 - min(H0, 1/H0)) < sigma < pi/32 (10 + H0 + 1/H0).
// The lower bound is where a3 reaches (1 - |a1|)/3, the upper bound where it
// reaches -1/3: beyond either, dQ/dvarsigma has a zero outside the unit circle,
// the contour has a cusp or loops through itself and the map is no longer one
// to one (derivation in lewis.cpp).
struct LewisSigmaRange {
  double min = 0.0, max = 0.0;
};
LewisSigmaRange lewis_sigma_range(double half_breadth_draft_ratio);

// The Lewis form with the given B, T, sigma (eqs. 7.91-7.93). For sigma
// outside the valid range the form of the same B and T with the nearest valid
// sigma is returned (sigma moved inside the range by 1% of its width, so the
// map stays clearly conformal and the multipole series converges), with
// `adjusted` set and a warning naming the reason. Throws
// seastrip::Error for B <= 0, T <= 0 or sigma <= 0.
LewisForm fit_lewis_form(double breadth, double draft, double area_coefficient);

// The Lewis form of a section's waterline breadth, draft and area coefficient.
// A section that is not a single symmetric contour still gets a form (from its
// particulars), with a warning. Throws Error for an empty section.
LewisForm lewis_form(const Section& section);

// The form with a1 = a3 = 0: a half-immersed circle of radius R.
LewisForm semicircle_form(double radius);

// Infinite-frequency added masses of a Lewis form (free surface phi = 0), in
// closed form (derived in lewis.cpp):
//   a33 = rho pi M_s^2 ((1 + a1)^2 + 3 a3^2) / 2      (= rho pi B^2/8 C33_inf)
//   a22 = 2 rho M_s^2 / pi ((1 - a1)^2 + 2 (1 - a1) a3 + 19 a3^2 / 3)
//   a44 = rho pi M_s^4 (a1^2 (1 + a3)^2 + 2 a3^2)       (about the waterline point)
//   a24 = -2 rho M_s^3 (a1 (1 + a3) (2 (1 - a1)/3 + 6 a3/5) + a3 (4 (1 - a1)/15 - 12 a3/7))
SectionCoefficients lewis_infinite_frequency(const LewisForm& form, const Environment& env);

// How the multipole series is truncated. The series converges algebraically
// (error ~ 1/M^2 for M multipoles, from the corner where the body meets the free
// surface), so each value is Richardson-extrapolated from M and M/2 multipoles
// (lewis.cpp). Converged when adding `step` multipoles changes every extrapolated
// radiation coefficient (a and b of sway, heave, roll and the sway-roll
// coupling) by less than `tolerance` times the size of its mode
// (max(|a|, |b|/omega), floored at 1e-3 rho M_s^n so that a coefficient that is
// identically zero, a circle's roll, does not stall it). A first pass takes up
// to 40 multipoles on 96 contour nodes, a second (only if needed) up to
// max_multipoles on 160 nodes.
struct UrsellTasaiOptions {
  // Semicircle, K R = 1: the value where it stops (M = 18) is within 5e-6 of
  // the M = 70 value; over Lewis forms the energy check holds to ~1e-5.
  double tolerance = 1e-5;
  int min_multipoles = 8;
  int max_multipoles = 70;  // at most 70: 160 nodes resolve the harmonics up to 2M + 4
  int step = 2;
  bool extrapolate = true;  // false: plain truncated series (for convergence studies)

  // Throws OptionError naming the field unless tolerance > 0,
  // 2 <= min_multipoles <= max_multipoles <= 70 and step >= 1.
  void validate() const;
};

// The solved radiation problem of one Lewis form at one frequency.
struct LewisRadiation {
  SectionCoefficients coefficients;  // about the waterline point, per unit length
  double a42 = 0.0, b42 = 0.0;       // roll moment due to sway (= a24, b24 by reciprocity)
  // Amplitude of the radiated far-field wave per unit motion amplitude
  // (m/m for sway and heave, m/rad for roll): A-bar of b = rho g^2 A-bar^2 / omega^3.
  double sway_wave_ratio = 0.0, heave_wave_ratio = 0.0, roll_wave_ratio = 0.0;
  int multipoles = 0;       // multipoles per mode at which it stopped
  bool converged = false;   // false: stopped at max_multipoles
  double last_change = 0.0; // the relative change at the last step
};

// Solves the Ursell-Tasai problem. omega > 0 [rad/s]; deep water (Error otherwise).
LewisRadiation solve_ursell_tasai(const LewisForm& form, double omega, const Environment& env,
                                  const UrsellTasaiOptions& options = {});

// The Lewis-form section model (SectionModel "lewis"). Wave forces: Froude-Krylov
// from the incident pressure integrated over the Lewis contour; diffraction in
// the STF form from the radiation potentials on the contour (lewis.cpp).
//
// Finite depth: close-fit (its default panels, 32 on the half contour) on the
// Lewis contour sampled at 200 points uniform in the mapping angle, with the
// form's warnings; prepare_section panels it once per strip.
class LewisSectionModel final : public SectionModel {
 public:
  explicit LewisSectionModel(UrsellTasaiOptions options = {}) : options_(options) { options_.validate(); }
  std::string_view name() const override { return "lewis"; }
  // multipole_tolerance, min_multipoles, max_multipoles, multipole_step, multipole_extrapolation.
  NumericSettings settings() const override;
  std::unique_ptr<SectionSolution> solve(const Section& section, double omega,
                                         const Environment& env) const override;
  SectionCoefficients infinite_frequency(const Section& section, const Environment& env) const override;

  // The same for a Lewis form given directly (the CLI's --lewis B,T,SIGMA, tests).
  std::unique_ptr<SectionSolution> solve(const LewisForm& form, double omega, const Environment& env) const;
  SectionCoefficients infinite_frequency(const LewisForm& form, const Environment& env) const;
  // The form fitted once, and its close-fit panels for finite depth.
  std::unique_ptr<PreparedSection> prepare_section(const Section& section) const override;

 private:
  UrsellTasaiOptions options_;
};


}  // namespace seastrip
