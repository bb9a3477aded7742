#pragma once
// Frank close-fit method (Frank 1967, NSRDC report 2375; Journee & Adegeest,
// SEAWAY theoretical manual, TU Delft report 1370, on Frank's method): pulsating sources of
// constant strength on N straight panels of the wetted contour, with the
// deep-water free-surface Green function (green_function.hpp); collocation at the
// panel midpoints. All panels of all contours (twin hulls, a bulb, pontoons) are
// solved in one system, so the pieces interact.
//
// - A mirror-symmetric section (Section::mirror_symmetric, any number of contours)
//   is panelled on its port side only: the symmetric (heave) and antisymmetric
//   (sway, roll) problems are solved apart, each with image sources of equal resp.
//   opposite strength on the starboard side.
// - Any other section (an asymmetric contour, a heeled section) is solved in full:
//   one system for the three modes, which then couple, giving the whole 3 x 3
//   sway-heave-roll added mass and damping (a23, a34, ...).
// - Irregular frequencies (where the source formulation has no unique solution
//   because the interior problem phi = 0 on the hull, phi_z = K phi on the
//   interior waterplane has an eigenvalue; for a rectangle B x T at
//   K = (n pi / B) coth(n pi T / B), n odd symmetric, n even antisymmetric) are
//   removed with an interior lid: extra source panels on the waterplane inside the
//   section free the interior potential from the free-surface condition there,
//   and instead it must satisfy the damped condition
//       phi_z = K (1 + i w(y)) phi,   w = 1 - (y / y_wl)^2  on the lid.
//   The interior problem (phi = 0 on the hull, that on the lid) then has no
//   eigenvalue at any K: Green's identity gives int_D |grad phi|^2 =
//   int_lid (K + i K w) |phi|^2, whose imaginary part forces phi = phi_z = 0 on
//   the lid and so phi = 0 (unique continuation); the source strengths are
//   unique at every frequency, and the exterior solution is untouched. w vanishes
//   at the waterline corner so that the lid condition there agrees with the
//   exterior free-surface condition the hull data satisfy; the plain choices
//   phi = 0 or phi_z = 0 on the lid conflict with it at the corner, make the
//   source strengths singular there and cost percent-level accuracy (tried).
//   Each surface-piercing contour has its own lid on its own waterline chord (a
//   demihull has the interior eigenvalues of its own breadth); w is then
//   1 - ((y - y_c) / b_c)^2 with y_c, b_c the chord's centre and half length.
//   The interior-waterplane idea is that of the SEAWAY manual's extra waterline
//   points and of Ohmatsu's (1975) interior lid; the damping term is ours.
// - Coefficients from the pressure integral of the unit-velocity potentials;
//   wave forces from Froude-Krylov plus diffraction by the radiation potentials
//   (Salvesen, Tuck & Faltinsen 1970, the exciting-force section: Green's theorem turns the
//   diffraction potential's force into an integral of phi_j times the incident
//   wave's normal velocity), so any number of headings costs no new solve.
//
// - Finite water depth h (Environment::depth): the Green function of water of
//   depth h, G = G_inf(K) + ln r_b + dG (finite_depth_green.hpp): the deep-water
//   source as above, the Rankine panel integral of the source's image in the
//   bottom, and a regular remainder dG assembled from wavenumber-node factors as
//   matrix products (the mirror images by the same symmetric/antisymmetric
//   combinations). The lid keeps its damped condition: G_inf satisfies the
//   free-surface condition with the same K as the finite-depth G, so ln r_b + dG
//   enters the lid rows only through the -i K w term. Far field, energy and wave
//   forces use the finite-depth wavenumber, mode shape cosh k(z + h)/cosh kh and
//   group velocity. The depth must exceed the section's draft (Error otherwise).
//   Switch to deep water: where K h >= 150 and h >= 150 max(B, T) (B the section's
//   breadth, T its draft) the deep-water solver is used; the bottom's effect on
//   the coefficients decays only algebraically, as 0.14 / (K h)^2 (the deep
//   source's non-wave near field reflected at the bottom) plus 0.15 (B / h)^2 (the
//   body's own near field), measured on a semicircle and boxes of B/T = 2, 4
//   (test_closefit_depth.cpp), so there the two differ by <= 1.5e-5 of each
//   mode's scale; nearer, the finite-depth solver meets the deep one continuously
//   (k h >= pi is not deep in this sense: at K h = 3 and h = 30 T heave still
//   differs by 3%).
//
// The per-section work (panelling, the frequency-independent Rankine part of the
// influence matrices) sits in CloseFitSection, made once and shared by all
// frequencies; per frequency only the wave part (one E1 per panel end and field
// point) and two complex LU factorisations remain. In finite depth the bottom
// image's Rankine part and the remainder's grid-node factors are made once per
// depth (at the first frequency) and kept; per frequency the remainder costs two
// real matrix products (N x 2M by 2M x P, M ~ 40-130 nodes) and the pole nodes:
// 1.9-2.1x the deep-water cost per section-frequency at 32 panels (bench_closefit.cpp).

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <limits>
#include <map>
#include <complex>
#include <memory>
#include <mutex>
#include <span>
#include <vector>

#include "seastrip/section/section_model.hpp"

namespace seastrip {

struct CloseFitOptions {
  int panels = 32;        // N: panels on the port half, 2 ... 1000
  int lid_panels = -1;    // interior-lid panels on the half waterplane, >= 0; -1: max(3, N/8)
  bool suppress_irregular_frequencies = true;  // false: no lid (for tests and comparison)
  double corner_angle_deg = 20.0;  // contour vertices turning more than this are kept as panel ends; 0 < . < 180
  bool curvature_correction = true;  // self-influence of the arc a flat panel stands for (close_fit.cpp)
  // false: solve a mirror-symmetric section in full too (on the mirrored panels of
  // its port side, so the two solvers see the same discretisation): for checks.
  bool use_symmetry = true;
  // Panels adapted to the frequency (close_fit.cpp, "Panels per wavelength"): at
  // wavenumber k the section is panelled afresh, N raised from `panels` (then a
  // minimum) until its longest hull panel is at most lambda / panels_per_wavelength
  // (lambda = 2 pi / k), but to no more than max_panels on the half; where that cap
  // binds the solution says so (under_resolved(), a warning). 0: N = panels at
  // every frequency. 120 would keep the semicircle's a33, b33 within 0.3% of
  // Ursell's up to KR = 3 (the b33 error is about 0.75 (k h)^2 for panels of
  // length h; 90 panels there); the cap of 64 is the cost's compromise (the
  // cost per section-frequency grows as N^2 to N^3): 0.49% at KR = 3, and a
  // ship's sections reach it in short waves (the S-175 from about 1 rad/s).
  double panels_per_wavelength = 120.0;  // 0, or 10 ... 1000
  int max_panels = 64;                   // the cap on N, 2 ... 1000 (never below `panels`)

  // Lid panels on a half waterline chord as used: lid_panels, or for -1
  // max(3, N/8), the lid about an eighth as fine as the hull.
  int lid_panels_used() const noexcept { return lid_panels >= 0 ? lid_panels : std::max(3, panels / 8); }
  // Throws OptionError naming the field for a value outside the ranges above.
  // The upper bound on N keeps the dense influence matrices (2N x 2N complex
  // for a full piece, factorised per frequency) to tens of megabytes.
  void validate() const;
};
// Panel counts: N on a piece from the centreplane (the port half of a contour
// through y = 0), 2N on a piece in full (a demihull, a loop off the centreplane,
// an asymmetric contour), so every piece is panelled about as finely as a
// symmetric hull's half; lids: lid_panels on a half chord, twice that on a full one.

struct CloseFitDepthTerms;  // close_fit.cpp: the per-depth parts of finite depth

// The panelled section and its frequency-independent influence parts.
class CloseFitSection {
 public:
  CloseFitSection(const Section& section, const CloseFitOptions& options);

  // Port side only, the starboard side by images (mirror-symmetric section), or
  // the whole contour.
  bool mirrored() const noexcept { return mirrored_; }
  Eigen::Index body_panels() const noexcept { return n_body_; }
  Eigen::Index lid_panels() const noexcept { return n_lid_; }
  // Body panel ends, piece after piece (for a single symmetric contour: its port
  // half, keel (y = 0) to the waterline point).
  const std::vector<Point2>& nodes() const noexcept { return nodes_; }
  const std::vector<Point2>& midpoints() const noexcept { return mid_; }
  const std::vector<double>& lengths() const noexcept { return length_; }
  // Unit normals into the fluid, and the generalised normals n2 = n_y, n3 = n_z,
  // n4 = y n_z - z n_y (roll about the waterline point) of the body panels.
  const Eigen::MatrixX3d& mode_normals() const noexcept { return mode_normal_; }
  const std::vector<Point2>& normals() const noexcept { return normal_; }
  // The depth of the deepest panel end below the waterline [m]: the draft the
  // water depth must exceed.
  double deepest() const noexcept { return deepest_; }
  // Half the largest horizontal extent of the panels (mirror images included).
  double half_breadth() const noexcept { return half_breadth_; }
  // N of this panelling (CloseFitOptions::panels as panelled) and its longest hull panel [m].
  int panels_per_half() const noexcept { return panels_; }
  double longest_panel() const noexcept { return longest_panel_; }
  // The N on the half at which the longest hull panel is lambda / panels_per_wavelength
  // at wavenumber k (panel lengths scale as 1 / N), at least this panelling's.
  int panels_needed(double wavenumber, double panels_per_wavelength) const;
  // The same section panelled with N on the half (kept for the next frequency
  // that needs it; this one for N <= panels_per_half()).
  std::shared_ptr<const CloseFitSection> refined(int panels) const;

 private:
  friend class CloseFit;
  friend class CloseFitSolution;
  bool mirrored_ = true;
  bool symmetric_section_ = true;  // the section is mirror-symmetric (whether or not solved so)
  Eigen::Index n_body_ = 0, n_lid_ = 0;
  std::vector<Point2> nodes_;             // body panel ends
  std::vector<Point2> ends_;              // all panel ends: body nodes, then lid nodes (but the shared one)
  std::vector<std::array<int, 2>> panel_end_;  // per panel (body then lid): indices into ends_
  // The panels in runs whose ends advance together (panel j + 1 ends at the ends
  // of panel j plus one: a piece's consecutive panels), as (first panel, count):
  // the solver's loops over a row run over contiguous end values.
  std::vector<std::array<int, 2>> panel_runs_;
  std::vector<Point2> mid_, tangent_, normal_;  // per panel
  std::vector<double> length_;
  Eigen::MatrixX3d mode_normal_;          // body panels x (n2, n3, n4)
  // Rankine part (ln r - ln r') with the mirror panels: [0] symmetric, [1]
  // antisymmetric; not mirrored: [0] alone, without images.
  std::array<Eigen::MatrixXd, 2> rankine_normal_;     // body rows x all panels (d/dn at midpoints)
  std::array<Eigen::MatrixXd, 2> rankine_potential_;  // body rows x all panels
  // ln(-w), w = (z + zeta) + i (y - eta), per field point f (body then lid
  // midpoints), its mirror m and panel end e, at [(I f + m) * ends + e] (I = 2
  // images mirrored, else 1): the wave
  // term's ln(-K w) = ln K + ln(-w) without a complex logarithm per frequency.
  std::vector<std::complex<double>> log_minus_w_;
  std::vector<double> lid_weight_;  // w(y) = 1 - ((y - y_c) / b_c)^2 at the lid midpoints
  double deepest_ = 0.0;  // -min z over the panel ends
  double reach_ = 0.0;    // the largest |y - eta| between a field point and a source (mirrors included)
  double half_breadth_ = 0.0;
  int panels_ = 0;
  double longest_panel_ = 0.0;
  // For refined(): the section and options it was panelled from, and the finer
  // panellings made so far (keyed by N).
  std::shared_ptr<const Section> source_;
  CloseFitOptions options_;
  mutable std::mutex refined_mutex_;
  mutable std::map<int, std::shared_ptr<const CloseFitSection>> refined_;
  // Finite depth (close_fit.cpp): the bottom-image Rankine part and the panel
  // factors of the remainder's wavenumber grid, made at the first solve in a
  // depth and kept for the next (one depth at a time; a run has one depth).
  std::shared_ptr<const CloseFitDepthTerms> depth_terms(double depth) const;
  mutable std::mutex depth_mutex_;
  mutable std::shared_ptr<const CloseFitDepthTerms> depth_terms_;
};

class CloseFitSolution final : public SectionSolution {
 public:
  const SectionCoefficients& coefficients() const override { return coefficients_; }
  SectionWaveForce wave_force(double heading_rad) const override;
  // Forward speed (STF 1970): radiation potentials of this solution's (encounter)
  // frequency, incident wave of its own frequency omega_0 and wavenumber
  // (omega_0^2 = g k tanh kh in finite depth).
  SectionWaveForce wave_force_at_speed(double heading_rad, double wave_frequency) const override;
  // Solutions on one panelling (the stencil's, when their frequencies take the
  // same panel level) share the incident wave's integrals; others are
  // evaluated one by one (SectionSolution).
  SectionWaveForce weighted_wave_force_at_speed(std::span<const WeightedSolution> stencil, double heading_rad,
                                                double wave_frequency) const override;
  // A section that is not mirror-symmetric says so: its heave couples with sway
  // and roll (a23, a34, b23, b34 in the coefficients), which a consumer reading
  // only the symmetric set a22..b24 would miss.
  std::vector<std::string> warnings() const override;

  // Beyond the interface, for checks and for whoever wants them:
  double a42() const noexcept { return added_mass_(2, 0); }  // -rho Re int phi_2 n_4: reciprocity partner of a24
  double b42() const noexcept { return damping_(2, 0); }
  // The whole sway-heave-roll matrices, (i, j) = force in mode i per unit
  // acceleration (velocity) of mode j, modes sway, heave, roll (0, 1, 2); zero
  // couplings of heave with sway and roll for a mirror-symmetric section.
  const Eigen::Matrix3d& added_mass_matrix() const noexcept { return added_mass_; }
  const Eigen::Matrix3d& damping_matrix() const noexcept { return damping_; }
  // The damping as the pressure integral gives it, before its couplings are made
  // consistent with the far field (close_fit.cpp, make_damping_positive).
  const Eigen::Matrix3d& pressure_damping_matrix() const noexcept { return pressure_damping_; }
  // Far-field amplitude of the unit-velocity radiation potential of sway, heave,
  // roll (index 0, 1, 2) towards y -> +inf: phi_j -> A_j f(z) e^{-i k0 y}, and
  // towards y -> -inf: phi_j -> A'_j f(z) e^{i k0 y}, f(z) = cosh k0(z + h) / cosh k0 h
  // (e^{K z} and k0 = K in deep water). For a mirror-symmetric section A' = -A
  // (sway, roll) resp. A (heave). The radiated wave per unit velocity amplitude is
  // (omega/g) |A_j|, and energy conservation (flux rho g a^2 C_g / 2 each way) gives
  // b_ij = (rho omega^2 C_g / g) Re(A_i conj(A_j) + A'_i conj(A'_j)), in deep water
  // (C_g = g / 2 omega) rho omega Re(...) / 2 (b_jj = rho omega |A_j|^2 when symmetric).
  const std::array<std::complex<double>, 3>& far_field_amplitude() const noexcept { return far_field_; }
  const std::array<std::complex<double>, 3>& far_field_amplitude_starboard() const noexcept {
    return far_field_starboard_;
  }
  // Unit-velocity potentials at the body panel midpoints (the port side when
  // mirrored, else all), columns sway, heave, roll.
  const Eigen::MatrixX3cd& potentials() const noexcept { return potential_; }
  const CloseFitSection& panels() const noexcept { return *section_; }
  // Frequency-adapted panelling (CloseFitOptions::panels_per_wavelength): the N
  // the rule asked for at this frequency, and whether the cap (max_panels) kept
  // the panels above lambda / panels_per_wavelength (then panels().panels_per_half() < panels_needed()).
  int panels_needed() const noexcept { return panels_needed_; }
  bool under_resolved() const noexcept { return under_resolved_; }

 private:
  friend class CloseFit;
  // The incident wave's wavenumber at omega_0 in this solution's water.
  double incident_wavenumber(double wave_frequency) const;
  // The panel loop of the wave force (close_fit.cpp): potential(i, j) is mode
  // j's potential at body panel i, taken times diffraction_factor; the
  // Froude-Krylov force comes times froude_krylov_weight.
  template <class Potential>
  SectionWaveForce panel_wave_force(double heading_rad, double k, double diffraction_factor,
                                    double froude_krylov_weight, const Potential& potential) const;
  std::shared_ptr<const CloseFitSection> section_;
  SectionCoefficients coefficients_;
  Eigen::Matrix3d added_mass_ = Eigen::Matrix3d::Zero(), damping_ = Eigen::Matrix3d::Zero();
  Eigen::Matrix3d pressure_damping_ = Eigen::Matrix3d::Zero();
  double rho_ = 0.0, g_ = 0.0;
  double depth_ = std::numeric_limits<double>::infinity();
  std::array<std::complex<double>, 3> far_field_{}, far_field_starboard_{};
  Eigen::MatrixX3cd potential_;
  int panels_needed_ = 0;
  bool under_resolved_ = false;
  double panels_per_wavelength_ = 0.0;
};

class CloseFit final : public SectionModel {
 public:
  explicit CloseFit(CloseFitOptions options = {});

  std::string_view name() const override { return "closefit"; }
  std::unique_ptr<SectionSolution> solve(const Section& section, double omega,
                                         const Environment& env) const override;
  SectionCoefficients infinite_frequency(const Section& section, const Environment& env) const override;
  // Panels the section once (prepare()), for strip theory's many frequencies.
  std::unique_ptr<PreparedSection> prepare_section(const Section& section) const override;

  // The same in two steps, to panel a section once and solve it at many frequencies.
  // Throws Error for sections the method does not take (empty; at solve, a water
  // depth not greater than the section's draft).
  std::shared_ptr<const CloseFitSection> prepare(const Section& section) const;
  // With panels_per_wavelength > 0 the solve uses panels->refined(N) where the
  // frequency needs more panels than `panels` has.
  std::unique_ptr<CloseFitSolution> solve(std::shared_ptr<const CloseFitSection> panels, double omega,
                                          const Environment& env) const;
  SectionCoefficients infinite_frequency(const CloseFitSection& panels, const Environment& env) const;

  const CloseFitOptions& options() const noexcept { return options_; }
  // The N on the half the solve at omega uses on `panels` (panels_per_wavelength,
  // in steps of 2^(1/4), capped by max_panels) and the N the rule asked for; the
  // section is under-resolved at omega where needed > used.
  struct PanelLevel {
    int used = 0, needed = 0;
    bool under_resolved() const noexcept { return needed > used; }
  };
  PanelLevel panel_level(const CloseFitSection& panels, double omega, const Environment& env) const;
  // panels, panels_per_wavelength, max_panels, lid_panels (as used),
  // irregular_frequency_lid, corner_angle_deg, curvature_correction, use_symmetry.
  NumericSettings settings() const override;

 private:
  std::unique_ptr<CloseFitSolution> solve_panelled(std::shared_ptr<const CloseFitSection> panels, double omega,
                                                   const Environment& env) const;
  CloseFitOptions options_;
};

}  // namespace seastrip
