#pragma once
// The linear equations of motion of the ship in regular waves, about G:
//   [-omega_e^2 (M + A) + i omega_e (B + B_extra) + C] X = F        (seed eq. 3.01)
// their RAOs, the motions of points on the ship, and the uncoupled natural
// periods and damping ratios.

#include <Eigen/Core>
#include <complex>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "seastrip/geometry/hull.hpp"
#include "seastrip/strip/strip_theory.hpp"

namespace seastrip {

using Matrix6cd = Eigen::Matrix<std::complex<double>, 6, 6>;

// Rigid-body mass matrix about G: diag(m, m, m, m k_xx^2, m k_yy^2, m k_zz^2),
// products of inertia taken as zero (a ship symmetric port-starboard with
// gyradii about its principal axes).
Matrix6d rigid_body_mass_matrix(double mass, const RadiiOfGyration& gyration);

// X for one frequency of encounter. `extra_damping` adds to B (e.g. linear
// viscous roll damping). Surge is solved like the rest (strip theory's
// estimate; see StripTheoryOptions).
Vector6cd solve_motions(double encounter_frequency, const Matrix6d& mass, const RadiationMatrices& radiation,
                        const Matrix6d& extra_damping, const Matrix6d& stiffness, const Vector6cd& excitation);

// Uncoupled natural frequency of DOF j: omega = sqrt(C_jj / (M_jj + A_jj(omega))),
// the fixed point found by a damped fixed-point step and then secant steps on
// A_jj(omega) (each an evaluation of A, i.e. section solves; the added mass of a
// ship changes slowly enough near resonance for a few to reach 1e-8 relative),
// and the damping ratio B_jj / (2 sqrt((M_jj + A_jj) C_jj)) there.
struct NaturalMode {
  int dof = 0;
  double frequency = 0.0;    // [rad/s]; 0 when C_jj <= 0
  double period = 0.0;       // [s]
  double added = 0.0;        // A_jj at that frequency
  double damping_ratio = 0.0;
  int iterations = 0;
  bool converged = false;
  // df/domega of f = sqrt(C_jj / (M_jj + A_jj(omega))) - omega, the root's
  // slope: the difference quotient of the last two evaluations with different
  // f (whatever step joined them); 0 when there were none.
  double slope = 0.0;
};

// `initial_frequency` starts the iteration (0: sqrt(C_jj / M_jj), no added mass).
// `initial_slope`, df/domega near there (NaturalMode::slope of an iteration on
// interpolated coefficients), makes the first step a Newton step instead of the
// damped one: from a start within the interpolation's error of the root
// (1e-7 to 2e-5 on the shipped hulls) and a slope good to ~1e-3, one more
// evaluation then mostly reaches 1e-8 (0: none).
NaturalMode natural_mode(int dof, const Matrix6d& mass, const Matrix6d& stiffness,
                         const std::function<RadiationMatrices(double)>& radiation_at, double extra_damping = 0.0,
                         double initial_frequency = 0.0, double initial_slope = 0.0);

// Linear roll damping as a fraction of critical at the roll natural frequency:
// B44_extra = fraction * 2 sqrt((I44 + A44) C44).
double critical_roll_damping(const NaturalMode& roll, const Matrix6d& mass, const Matrix6d& stiffness);

// Motion of a point P fixed on the ship from the six motions at G:
// x_P = x_G + theta x (P - G) for small rotations theta = (eta4, eta5, eta6).
Eigen::Vector3cd point_motion(const Vector6cd& motion, const Eigen::Vector3d& point, const Eigen::Vector3d& cog);

// The acceleration a cargo lashing feels at P, in ship axes: the point's
// acceleration less gravity as the ship sees it tilted, a - g_ship, whose
// dynamic part is (a_x - g eta5, a_y + g eta4, a_z): the g sin of pitch and
// roll adds to the longitudinal and transverse accelerations.
Eigen::Vector3cd felt_acceleration(const Vector6cd& motion, double encounter_frequency, const Eigen::Vector3d& point,
                                   const Eigen::Vector3d& cog, double g);

}  // namespace seastrip
