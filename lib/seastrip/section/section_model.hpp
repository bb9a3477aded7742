#pragma once
// The one interface every 2D section method implements (docs/design.md#section:
// SectionModel = HalfCircle | Lewis (Ursell-Tasai) | CloseFit (Frank)).
//
// Conventions (docs/conventions.md#section-coefficients):
//  - per unit length, about the point where the centreplane meets the calm
//    waterline (y = 0, z = 0), y to port, z up;
//  - complex amplitudes with e^{i omega t}: x(t) = Re{X e^{i omega t}};
//  - deep water, or water of finite depth Environment::depth, which close-fit and
//    Lewis (by close-fit on the Lewis contour) honour and half-circle refuses
//    with an Error; a depth not greater than the section's draft is an Error;
//  - incident wave zeta = zeta_a cos(omega t - k (x cos beta + y sin beta)),
//    so at the section (x = 0) the strip sees the transverse wavenumber
//    k sin(beta) and the vertical decay e^{k z} (cosh k(z + h) / cosh kh in
//    finite depth) of the full wavenumber k.

#include <Eigen/Core>

#include <array>
#include <complex>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "seastrip/core/enum_names.hpp"
#include "seastrip/core/environment.hpp"
#include "seastrip/core/error.hpp"
#include "seastrip/core/numerics.hpp"
#include "seastrip/geometry/section.hpp"

namespace seastrip {

// Sectional added mass and radiation damping at one frequency.
// Units: a22 [kg/m], b22 [kg/(m s)], a33, b33 as a22, b22, a44 [kg m], b44 [kg m/s],
// a24 [kg], b24 [kg/s]. a42 = a24 and b42 = b24 by reciprocity.
// a23, b23 (sway-heave, units of a22) and a34, b34 (heave-roll, units of a24)
// couple modes only an asymmetric section couples; zero for a mirror-symmetric one
// (and a32 = a23, a43 = a34 by reciprocity).
struct SectionCoefficients {
  double omega = 0.0;  // frequency of oscillation [rad/s]
  double a22 = 0.0, b22 = 0.0;
  double a33 = 0.0, b33 = 0.0;
  double a44 = 0.0, b44 = 0.0;
  double a24 = 0.0, b24 = 0.0;
  double a23 = 0.0, b23 = 0.0;
  double a34 = 0.0, b34 = 0.0;

  // The 3 x 3 sway-heave-roll matrices (index 0, 1, 2), symmetric by reciprocity.
  Eigen::Matrix3d added_mass() const {
    Eigen::Matrix3d a;
    a << a22, a23, a24, a23, a33, a34, a24, a34, a44;
    return a;
  }
  Eigen::Matrix3d damping() const {
    Eigen::Matrix3d b;
    b << b22, b23, b24, b23, b33, b34, b24, b34, b44;
    return b;
  }
};

// The three modes of a 2D section, as indices of its per-mode arrays (wave
// forces, radiation potentials): sway, heave, and roll about the waterline
// point; the ship's DOFs are core/dof.hpp's.
namespace section_mode {
inline constexpr int sway = 0, heave = 1, roll = 2;
}  // namespace section_mode

// Sectional wave force per unit wave amplitude, per section_mode (the roll
// moment about the waterline point), phase relative to a wave crest at the
// section's centreplane (x = 0, y = 0).
struct SectionWaveForce {
  std::array<std::complex<double>, 3> froude_krylov{};
  std::array<std::complex<double>, 3> diffraction{};
  std::array<std::complex<double>, 3> total() const {
    using namespace section_mode;
    return {froude_krylov[sway] + diffraction[sway], froude_krylov[heave] + diffraction[heave],
            froude_krylov[roll] + diffraction[roll]};
  }
};

class SectionSolution;

// One solution of a stencil that interpolates between solutions of one section
// at nearby encounter frequencies (strip theory's encounter-frequency grid,
// strip/strip_theory.hpp), with its weights for the Froude-Krylov and for the
// diffraction force.
struct WeightedSolution {
  const SectionSolution* solution = nullptr;
  double froude_krylov_weight = 0.0, diffraction_weight = 0.0;
};

// The solved problem of one section at one frequency: the radiation
// coefficients, plus whatever the method keeps (e.g. radiation potentials on the
// panels) to evaluate the wave force for any number of headings cheaply,
// without solving again.
class SectionSolution {
 public:
  virtual ~SectionSolution() = default;
  virtual const SectionCoefficients& coefficients() const = 0;
  // Wave force for the wave direction beta [rad] (docs/conventions.md#wave-heading).
  virtual SectionWaveForce wave_force(double heading_rad) const = 0;
  // With forward speed the section oscillates at the encounter frequency
  // (coefficients().omega) while the incident wave has its own frequency
  // omega_0 and wavenumber (omega_0^2 / g, or from omega_0^2 = g k tanh kh in finite
  // depth); STF (1970) take the radiation
  // potentials at the encounter frequency and the incident wave at its own.
  // Methods that have this override it; the default serves omega_0 == omega only.
  virtual SectionWaveForce wave_force_at_speed(double heading_rad, double wave_frequency) const {
    if (wave_frequency != coefficients().omega)
      throw Error("this section method does not yet give wave forces at forward speed (encounter frequency "
                  "different from the wave frequency)");
    return wave_force(heading_rad);
  }
  // The stencil's weighted sum at one wave: the Froude-Krylov forces
  // sum_n froude_krylov_weight_n F^FK_n and the diffraction forces
  // sum_n diffraction_weight_n F^D_n of wave_force_at_speed(heading_rad,
  // wave_frequency), the solutions all of this one's section. The default
  // evaluates each solution; a method whose solutions share their geometry takes
  // the incident wave's integrals over it once and the diffraction from the
  // weighted sum of the potentials (close-fit on one panelling, Lewis on one
  // contour), equal to rounding: the force is linear in the potentials.
  virtual SectionWaveForce weighted_wave_force_at_speed(std::span<const WeightedSolution> stencil,
                                                        double heading_rad, double wave_frequency) const;
  // Warnings as data (e.g. a Lewis form fitted with a moved sigma, a series that
  // did not converge); the caller adds which strip it was. Empty by default.
  virtual std::vector<std::string> warnings() const { return {}; }
};

// A section made ready to be solved at many frequencies: a method that has
// frequency-independent work (close-fit's panelling and Rankine influence
// matrices) does it once here. Strip theory keeps one per strip.
class PreparedSection {
 public:
  virtual ~PreparedSection() = default;
  virtual std::unique_ptr<SectionSolution> solve(double omega, const Environment& env) const = 0;
};

class SectionModel {
 public:
  virtual ~SectionModel() = default;
  virtual std::string_view name() const = 0;
  // Solves the section at one frequency omega > 0. Throws Error (with what is
  // wrong) for a section the method cannot take.
  virtual std::unique_ptr<SectionSolution> solve(const Section& section, double omega,
                                                 const Environment& env) const = 0;
  // The section prepared for solving at many frequencies. The default keeps a
  // copy of the section and calls solve(section, omega, env); the model must
  // outlive what it returns. Throws Error, as solve() would, for a section the
  // method cannot take.
  virtual std::unique_ptr<PreparedSection> prepare_section(const Section& section) const;
  // Infinite-frequency added masses (a22, a33, a44, a24; b = 0), where the method has them.
  virtual SectionCoefficients infinite_frequency(const Section& section, const Environment& env) const = 0;
  // The method's numerical settings as it uses them (defaults resolved), under
  // their case-file names (core/numerics.hpp), for the record of a result.
  virtual NumericSettings settings() const = 0;
};

// The section methods (docs/design.md#section), by the names a case file
// (`analysis.method`), the command line and every output use.
enum class SectionMethod { half_circle, lewis, close_fit };
inline constexpr std::array<NamedValue<SectionMethod>, 3> kSectionMethodNames{
    {{SectionMethod::half_circle, "halfcircle"}, {SectionMethod::lewis, "lewis"}, {SectionMethod::close_fit, "closefit"}}};

// The method called `name` in kSectionMethodNames; Error naming the choices for another name.
SectionMethod section_method_named(std::string_view name);

// The section method of a run, with its default options (section_options.hpp
// has the same with options); by name, Error for a name not in the table.
std::unique_ptr<SectionModel> make_section_model(SectionMethod method);
std::unique_ptr<SectionModel> make_section_model(std::string_view method);

}  // namespace seastrip
