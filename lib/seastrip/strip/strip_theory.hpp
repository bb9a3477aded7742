#pragma once
// Strip theory: the sectional coefficients and wave forces of the strips
// integrated over the length into the 6-DOF added mass A, damping B and wave
// excitation F of the ship, about its centre of gravity G, with forward speed
// after Salvesen, Tuck & Faltinsen (1970), "Ship motions and sea loads", SNAME
// Trans. 78 (STF below), Table 1 (radiation) and eqs. 36-41 (excitation).
//
// Each strip stands for its length dx with its section's coefficients held
// constant over it; the moments over the strip (x, x^2, and the incident
// wave's phase e^{-i k x cos beta}) are integrated exactly, so a prismatic box
// is integrated exactly at any wavelength (see phase_weights in the .cpp).

#include <Eigen/Core>
#include <array>
#include <complex>
#include <limits>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <span>
#include <string>
#include <vector>

#include "seastrip/core/enum_names.hpp"
#include "seastrip/core/environment.hpp"
#include "seastrip/geometry/section.hpp"
#include "seastrip/section/section_model.hpp"

namespace seastrip {

using Matrix6d = Eigen::Matrix<double, 6, 6>;
using Vector6cd = Eigen::Matrix<std::complex<double>, 6, 1>;

// Whether STF's transom (end) terms are added.
enum class TransomTerms {
  automatic,  // per speed: a wetted transom (transom_area_fraction) whose flow runs dry (transom_froude_number)
  on,         // always, with the aftmost strip's section as the transom
  off,        // never (a pointed stern; or to see what the terms add)
};
inline constexpr std::array<NamedValue<TransomTerms>, 3> kTransomTermsNames{{
    {TransomTerms::automatic, "auto"}, {TransomTerms::on, "on"}, {TransomTerms::off, "off"}}};

struct StripTheoryOptions {
  // |omega_e| below this fraction of sqrt(g / L) is raised to it: the 2D
  // coefficients diverge (a33 ~ log omega) and the STF speed terms go as
  // U / omega_e^2 when the ship rides along with the waves, where linear strip
  // theory has nothing to say anyway. 0.2 sqrt(g/L) is a period of 5 natural
  // pitch periods of a typical ship; the results there are flagged.
  double min_encounter_frequency = 0.2;
  // STF's transom (end) terms: automatic adds them where the wetted section at
  // the aft end of the immersed length (extrapolated from the two aftmost
  // strips) is more than `transom_area_fraction` (0 <= . < 1) of the largest
  // sectional area, and only at the speeds whose transom Froude number
  // Fn_T = U / sqrt(g T_T) (T_T the draft at the transom) is at least
  // `transom_froude_number` (> 0). STF's end terms take the flow to leave the
  // transom's lower edge clear, the transom dry; at low Fn_T the flow behind an
  // immersed transom recirculates in a wetted dead-water region and the
  // terms' premise fails. 2D potential flow can leave a transom only above
  // Fn_T ~ 2.2 (docs/references.md#vandenbroeck1980), model tests see it
  // ventilate progressively with Fn_T (docs/references.md#doctors2007) and
  // run dry by Fn_T ~ 4-5 (docs/references.md#holtropmennen1982); 3 is the
  // middle of that range, a step standing for a progressive change.
  TransomTerms transom = TransomTerms::automatic;
  double transom_area_fraction = 0.01;
  double transom_froude_number = 3.0;
  // Surge, which strip theory does not give: added mass as a fraction of the
  // displaced mass (a common estimate, 5%; e.g. Journee & Massie 2001 use
  // 5-10% for ships), no damping, and a Froude-Krylov force from the incident
  // pressure gradient over each section's area, raised by (1 + that fraction)
  // as a Morison diffraction term (so a long wave carries the ship exactly with
  // its particles).
  double surge_added_mass_fraction = 0.05;
  // With forward speed every heading meets the waves at its own encounter
  // frequencies (13 headings x 100 frequencies are ~1000 distinct omega_e), so
  // the sections are solved on a grid of encounter frequencies and A, B and F
  // are interpolated between its nodes by 4-point Lagrange (the strip
  // integrals of a, of b / omega_e and of the diffraction force / omega_e,
  // with STF's speed terms applied at omega_e itself), in ln omega, and in
  // 1/omega^2 where the stencil lies above K d = 1. `step` is the grid's
  // relative step where the sectional coefficients change most (K d ~
  // 0.1-0.25, d the draft or half-breadth of the largest section); it grows
  // linearly with the frequency above there, to at most 15 times `step`, and
  // as (omega_l / omega)^1.25 below, to at most 20 times, where the
  // coefficients flatten towards their low- and high-frequency forms
  // (strip_theory.cpp, encounter_grid). The coefficients are smooth in omega
  // (irregular frequencies are suppressed): at the default 2% the RAOs differ
  // from exact solves by ~1e-6 of each mode's largest with half-circle or
  // Lewis sections, ~1e-4 with close-fit, whose frequency-adapted panel
  // count jumps between nodes (tests/strip/test_forward_speed.cpp). 0 solves
  // every omega_e exactly. Zero speed always solves the given frequencies
  // exactly. At most 0.1: on the uniform grid the error grew 3 to 10 times
  // per doubling of the step, which extrapolates to about 1% at 10%.
  double encounter_frequency_step = 0.02;

  // Throws OptionError naming the field unless min_encounter_frequency > 0,
  // 0 <= transom_area_fraction < 1, transom_froude_number > 0, 0 <= surge_added_mass_fraction <= 1 and
  // 0 <= encounter_frequency_step <= 0.1 (all finite).
  void validate() const;
};

// The transom as strip theory sees it: the aft end x_A of the immersed length,
// and the section STF's end terms take there (the aftmost strip's).
struct TransomGeometry {
  bool wetted = false;         // area above transom_area_fraction of the largest section
  int strip = 0;               // 0-based index (strips in x order) of the strip standing for the transom
  double strip_x = 0.0;        // that strip's centre [m]
  double x = 0.0;              // x_A [m]
  // At x_A, extrapolated linearly from the two aftmost strips (a pointed or
  // cruiser stern runs to zero there, a transom does not), none below zero:
  double area = 0.0;           // immersed area A_T [m^2]
  double area_fraction = 0.0;  // A_T / the largest sectional area
  double breadth = 0.0;        // waterline breadth B_T [m]
  double draft = 0.0;          // draft T_T [m]
};

// Why the end terms are, or are not, applied at a speed.
enum class TransomReason {
  set_on,             // transom: on
  set_off,            // transom: off
  no_wetted_transom,  // auto: the aft section is below transom_area_fraction of the largest
  dry_transom,        // auto: Fn_T >= transom_froude_number, the flow leaves the transom clear
  wet_transom,        // auto: Fn_T below it (zero speed included), the flow behind recirculates
};
inline constexpr std::array<NamedValue<TransomReason>, 5> kTransomReasonNames{{
    {TransomReason::set_on, "set_on"},
    {TransomReason::set_off, "set_off"},
    {TransomReason::no_wetted_transom, "no_wetted_transom"},
    {TransomReason::dry_transom, "dry_transom"},
    {TransomReason::wet_transom, "wet_transom"},
}};

struct TransomDecision {
  double speed = 0.0;          // U [m/s]
  double froude_number = 0.0;  // Fn_T = U / sqrt(g T_T); +inf where T_T = 0
  bool applied = false;        // whether STF's end terms enter A, B and F at this speed
  TransomReason reason = TransomReason::wet_transom;
};

struct RadiationMatrices {
  double encounter_frequency = 0.0;  // frequency of oscillation omega_e [rad/s], as asked
  double solved_frequency = 0.0;     // |omega_e| raised to the minimum, at which the sections were solved
  Matrix6d added_mass = Matrix6d::Zero();
  Matrix6d damping = Matrix6d::Zero();
};

struct WaveExcitation {
  Vector6cd froude_krylov = Vector6cd::Zero();
  Vector6cd diffraction = Vector6cd::Zero();
  Vector6cd total() const { return froude_krylov + diffraction; }
};

class StripTheory {
 public:
  // `centre_of_gravity` in the body frame of the strips. `displaced_mass` is
  // for the surge estimate. The model must outlive this object.
  StripTheory(std::vector<Strip> strips, const SectionModel& model, Environment env,
              Eigen::Vector3d centre_of_gravity, double displaced_mass, StripTheoryOptions options = {});

  const std::vector<Strip>& strips() const noexcept { return strips_; }
  double length() const noexcept { return length_; }
  // Whether the end terms can apply at all (transom: on, or auto with a
  // wetted transom); at which speeds they do is transom_decision's.
  bool has_transom() const noexcept { return transom_ >= 0; }
  // The transom's geometry (also where there is none: then wetted is false).
  const TransomGeometry& transom() const noexcept { return transom_geometry_; }
  // Fn_T = U / sqrt(g T_T) with the draft at the transom; +inf where T_T = 0.
  double transom_froude_number(double speed) const;
  // Whether, and why, the end terms are applied at speed U (StripTheoryOptions::transom).
  TransomDecision transom_decision(double speed) const;
  const StripTheoryOptions& options() const noexcept { return options_; }

  // The options as used, under their case-file names (core/numerics.hpp):
  // min_encounter_frequency, transom (auto, on or off as given: auto decides
  // per speed, transom_decision), transom_area_fraction,
  // transom_froude_number, surge_added_mass_fraction, encounter_frequency_step.
  NumericSettings settings() const;

  // A(omega_e), B(omega_e) about G at forward speed U (STF Table 1).
  RadiationMatrices radiation(double encounter_frequency, double speed) const;

  // Wave excitation per unit wave amplitude about G, phase relative to the
  // crest at the body origin, for wave frequency omega, heading beta [rad] and
  // speed U (STF eqs. 36-41). Uses the sectional solutions at the encounter
  // frequency omega - k U cos(beta) (at |omega_e|, conjugated when it is
  // negative, so the force stays that of a wave met from the other side).
  WaveExcitation excitation(double wave_frequency, double heading_rad, double speed) const;

  // The |omega_e| the sections are solved at for a given encounter frequency.
  double solve_frequency(double encounter_frequency) const;

  // Solves, on all cores at once, the sections that radiation(), excitation()
  // and section_solutions() will need for these frequencies of oscillation at
  // speed U (a run knows them all before it asks): the strip-frequency pairs
  // are one pool of work, instead of one frequency at a time with the cores
  // idle between. Results are the same as solving them on demand. At forward
  // speed it also decides how that speed's encounter frequencies are served:
  // on the encounter-frequency grid (StripTheoryOptions) as usual, or, where
  // solving each asked frequency exactly needs fewer solves than the grid
  // stencils would (few headings: each omega_e then has its own four grid
  // nodes), exactly, which is also free of the grid's interpolation error.
  // Speeds not planned are served on the grid.
  void plan_frequencies(const std::vector<double>& frequencies, double speed) const;
  // The frequencies planned at zero speed (by this call and the ones before)
  // also become nodes of the grid where they fall within its steps (between
  // half a step and a step apart), until the grid is first used at a forward
  // speed: a run's wave frequencies, solved at zero speed anyway, then serve
  // its forward speeds too.
  //
  // The same for several speeds at once (a run's frequencies of oscillation by
  // speed), in one batch. The choice between the grid and exact solves is made
  // for the speeds together: speeds on the grid share its nodes, so several
  // speeds in head seas, each with fewer frequencies than its own stencils'
  // nodes, can still need fewer solves on the grid than exactly.
  void plan_frequencies(const std::map<double, std::vector<double>>& frequencies_by_speed) const;
  // Whether plan_frequencies chose exact solves for this speed.
  bool solves_exactly_at(double speed) const;

  // The per-strip section solutions behind radiation(encounter_frequency,
  // speed) and excitation(): at zero speed those of the frequency itself (one
  // set, weight 1); at forward speed those of the encounter-frequency grid
  // nodes with the Lagrange weights radiation() interpolates with, so a
  // quantity q of the sections is sum_a weight[a] q(set[a]). Cached, so a
  // second pass over a run's frequencies (mean wave forces) solves nothing new.
  struct SectionSolutionsAt {
    int count = 1;
    std::array<double, 4> weight{1.0, 0.0, 0.0, 0.0};
    std::array<double, 4> frequency{};  // the nodes' frequencies of oscillation
    // Per strip; null for empty strips. Strips with the same section share one.
    std::array<const std::vector<std::shared_ptr<const SectionSolution>>*, 4> solutions{};
  };
  SectionSolutionsAt section_solutions(double encounter_frequency, double speed) const;

  // The section model the strips are solved with.
  const SectionModel& model() const noexcept { return model_; }
  // Warnings the section model gave (Lewis fits, convergence), once each.
  std::vector<std::string> warnings() const;

  // Number of distinct frequencies at which sections have been solved.
  std::size_t solved_frequency_count() const;
  // Number of distinct sections solved per frequency (strips with identical
  // sections share one solution).
  std::size_t distinct_section_count() const;

 private:
  struct SectionSet {
    // Per strip; null for empty strips. Strips with the same section share one.
    std::vector<std::shared_ptr<const SectionSolution>> solutions;
  };
  const SectionSet& sections_at(double frequency) const;
  // The grid nodes and Lagrange weights for interpolating at w (speed > 0);
  // one node with weight 1 when w is a node or interpolation is off.
  struct Stencil {
    int count = 1;
    std::array<double, 4> node{}, weight{1.0, 0.0, 0.0, 0.0};
  };
  // On the grid's nodes up to index `last`.
  Stencil encounter_stencil(double w, std::size_t last) const;
  // At speed U: the frequency itself at a speed planned exact (unless
  // `planned` is false: plan_frequencies asking which nodes the grid needs),
  // else encounter_stencil on the nodes plan_frequencies allowed the speed.
  Stencil encounter_stencil(double w, double speed, bool planned = true) const;
  // A and B with the sections solved at frequency w (> 0), the encounter
  // frequency as the STF terms see it; or interpolated between the nodes of a
  // stencil for w.
  RadiationMatrices radiation_solved_at(double w, double speed) const;
  RadiationMatrices radiation_solved_at(const Stencil& stencil, double w, double speed) const;
  // The excitation's sums over the strips with the sections solved at the
  // nodes of a stencil (or at one frequency: one node, weights 1), less STF's
  // speed terms, which excitation() adds at the encounter frequency itself: the
  // strips' wave forces (SectionSolution::weighted_wave_force_at_speed: the
  // Froude-Krylov force with the nodes' froude_krylov_weight, the diffraction
  // with their diffraction_weight) and the surge estimate, int h2 dx, int h3 dx,
  // and the transom's h2, h3, h4 (sway, heave, roll about G) at x_A where its
  // terms apply.
  struct ExcitationNode {
    double frequency = 0.0;
    double froude_krylov_weight = 1.0, diffraction_weight = 1.0;
  };
  struct ExcitationSums {
    WaveExcitation strips;
    std::complex<double> h2_sum = 0.0, h3_sum = 0.0;
    bool with_transom = false;
    Eigen::Vector3cd transom = Eigen::Vector3cd::Zero();
  };
  ExcitationSums excitation_solved_at(double wave_frequency, double heading_rad, double speed,
                                      std::span<const ExcitationNode> nodes) const;
  // Solves the frequencies not yet cached, strip-frequency pairs on all cores;
  // warnings recorded in the order of `frequencies`.
  void solve_frequencies(const std::vector<double>& frequencies) const;

  std::vector<Strip> strips_;
  const SectionModel& model_;
  Environment env_;
  Eigen::Vector3d cog_;
  double displaced_mass_;
  StripTheoryOptions options_;
  double length_ = 0.0;
  double x_aft_ = 0.0;  // aft end of the immersed length (x_A of STF)
  int transom_ = -1;    // strip standing for the transom section, or -1
  TransomGeometry transom_geometry_;

  std::vector<std::unique_ptr<PreparedSection>> prepared_;  // per strip; null for empty strips and repeats
  // The strip whose section each strip's equals (itself when first of its kind):
  // a prismatic body (a barge's parallel middle body) is solved once per frequency.
  std::vector<std::size_t> same_section_as_;
  // The encounter-frequency grid's nodes omega_j (ascending; empty with no
  // step) and their logarithms, where the stencils interpolate. Set by the
  // constructor, and again by a zero-speed plan_frequencies until a stencil
  // has been taken (grid_in_use_), with the planned frequencies among its
  // nodes; fixed from then on.
  mutable std::vector<double> grid_, grid_log_;
  // Stencils with all their nodes at or above this interpolate in 1/omega^2.
  mutable double grid_high_frequency_ = std::numeric_limits<double>::infinity();
  mutable bool grid_in_use_ = false;
  mutable std::set<double> zero_speed_planned_;  // the frequencies plan_frequencies solved at zero speed
  std::size_t largest_strip_ = 0;  // the strip of the largest section, which scales the grid
  // The grid of the options' step, with `solved` (ascending) as nodes where
  // they fall within its steps (encounter_grid in strip_theory.cpp).
  void set_encounter_grid(std::span<const double> solved) const;
  mutable std::mutex mutex_;
  mutable std::map<double, std::unique_ptr<SectionSet>> cache_;
  mutable std::set<double> exact_speeds_;  // speeds plan_frequencies chose exact solves for
  mutable std::map<double, std::size_t> last_node_;  // per planned speed, the highest grid node its stencils use
  mutable std::vector<std::string> warnings_;
  // The lines in warnings_, to keep each once: kept with it rather than made
  // again from it at every solve_frequencies call (with a warning per strip and
  // frequency, and the natural-mode iterations solving one frequency per call,
  // that rebuild was 15% of a box run).
  mutable std::set<std::string> warning_lines_;
};

// The ship's added mass at infinite frequency, zero speed, about G: the
// zero-speed strip integration of StripTheory::radiation with each section's
// infinite-frequency coefficients (SectionModel::infinite_frequency, b = 0);
// surge gets its fixed fraction of the displaced mass, as at every frequency.
Matrix6d infinite_frequency_added_mass(const std::vector<Strip>& strips, const SectionModel& model,
                                       const Environment& env, const Eigen::Vector3d& centre_of_gravity,
                                       double displaced_mass, const StripTheoryOptions& options = {});

}  // namespace seastrip
