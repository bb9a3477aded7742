#pragma once
// The seed report's half-circle method (sec. 3.5.2-3.5.5, eqs. 3.32-3.39 and
// 3.44-3.51): every strip is treated as half a circular cylinder of diameter
// B, the strip's waterline breadth, for its added mass and radiation damping,
// and as a box of breadth B and draft T for its wave force.
//
// Radiation (per unit length, about the waterline point, which is the centre of
// the half circle):
//  - heave: a33 = C_A rho pi B^2/8 (eq. 3.32; C_A = 1, or the DNV-RP-H103 Table
//    A-1 rectangle coefficient of eqs. 3.35-3.36, passed in: the table lives with
//    the barge module and the section module must not depend on it), frequency
//    independent; b33 = rho g^2 A3^2 / omega^3 (eq. 3.39) with A3 the radiated-wave
//    amplitude ratio of Ursell's heaving semicircle of radius B/2 (the
//    Ursell-Tasai solution with a1 = a3 = 0, lewis.hpp).
//  - sway, by the same reasoning: a22 = rho pi B^2/8, half the added mass of the
//    whole circle in unbounded fluid, which is the half circle's exact sway added
//    mass for omega -> 0 (rigid free surface) just as rho pi B^2/8 is its heave
//    added mass for omega -> inf; b22 = rho g^2 A2^2 / omega^3 with A2 the
//    semicircle's sway wave ratio. C_A is not applied to sway (DNV's rectangle
//    coefficient is for the flow across the side of length B, i.e. heave).
//  - roll and sway-roll: zero. A circle rotating about its centre moves no
//    water, and the centre is the waterline point the coefficients refer to.
//
// Wave force per unit wave amplitude, phase relative to the crest at the
// centreplane, wave zeta = cos(omega t - k (x cos beta + y sin beta)), q = k sin beta:
//  - Froude-Krylov of the box B x T, as eq. 3.47 does it for the barge's bottom:
//    heave rho g B e^{-kT} sin(qB/2)/(qB/2) (pressure rho g e^{kz} e^{-iqy} on the
//    flat bottom z = -T), sway and roll from the same pressure on the box's sides
//    (and bottom, for roll).
//  - diffraction as Morison's inertia term (eqs. 3.48-3.51): the added mass times
//    the incident wave's acceleration on the centreplane at half draft,
//    heave -a33 k g e^{-kT/2}, sway a22 i omega^2 sin(beta) e^{-kT/2}, roll 0.
//  So a box barge of such strips integrated over its length L in head seas gives
//  the seed's F0 = [rho g B e^{-kT} - a33 k g e^{-kT/2}] (2/k) sin(kL/2) (eq. 3.54).

#include <memory>

#include "seastrip/section/section_model.hpp"

namespace seastrip {

struct HalfCircleOptions {
  // C_A of eq. 3.35 (DNV-RP-H103 Table A-1, rectangle, for the strip's B/T),
  // multiplying the heave added mass. 1: the plain half circle of eq. 3.32.
  double added_mass_coefficient = 1.0;

  // Throws OptionError unless added_mass_coefficient > 0.
  void validate() const;
};

class HalfCircleSectionModel final : public SectionModel {
 public:
  explicit HalfCircleSectionModel(HalfCircleOptions options = {});
  std::string_view name() const override { return "halfcircle"; }
  // heave_added_mass_coefficient.
  NumericSettings settings() const override;
  // Uses the section's waterline breadth and draft only. Throws Error for a
  // section without breadth or draft.
  std::unique_ptr<SectionSolution> solve(const Section& section, double omega,
                                         const Environment& env) const override;
  SectionCoefficients infinite_frequency(const Section& section, const Environment& env) const override;

  // The same from breadth B and draft T directly [m].
  std::unique_ptr<SectionSolution> solve(double breadth, double draft, double omega, const Environment& env) const;
  SectionCoefficients infinite_frequency(double breadth, const Environment& env) const;

 private:
  HalfCircleOptions options_;
};

}  // namespace seastrip
