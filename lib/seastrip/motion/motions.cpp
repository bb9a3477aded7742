#include "seastrip/motion/motions.hpp"

#include <Eigen/LU>
#include <cmath>
#include <numbers>
#include <fmt/format.h>

#include "seastrip/core/dof.hpp"
#include "seastrip/core/error.hpp"

namespace seastrip {

using cd = std::complex<double>;

Matrix6d rigid_body_mass_matrix(double mass, const RadiiOfGyration& k) {
  Matrix6d m = Matrix6d::Zero();
  m(dof::surge, dof::surge) = m(dof::sway, dof::sway) = m(dof::heave, dof::heave) = mass;
  m(dof::roll, dof::roll) = mass * k.roll * k.roll;
  m(dof::pitch, dof::pitch) = mass * k.pitch * k.pitch;
  m(dof::yaw, dof::yaw) = mass * k.yaw * k.yaw;
  return m;
}

Vector6cd solve_motions(double encounter_frequency, const Matrix6d& mass, const RadiationMatrices& radiation,
                        const Matrix6d& extra_damping, const Matrix6d& stiffness, const Vector6cd& excitation) {
  const double w = radiation.solved_frequency > 0.0 ? radiation.solved_frequency : std::abs(encounter_frequency);
  Matrix6cd system = (-w * w * (mass + radiation.added_mass) + stiffness).cast<cd>() +
                     cd(0.0, w) * (radiation.damping + extra_damping).cast<cd>();
  // A DOF with no mass, stiffness or damping at all (yaw of a body with no
  // yaw inertia given, say) would make the system singular: restrain it.
  for (int j = 0; j < 6; ++j)
    if (system.row(j).cwiseAbs().maxCoeff() == 0.0) system(j, j) = 1.0;
  const Eigen::PartialPivLU<Matrix6cd> lu(system);
  Vector6cd x = lu.solve(excitation);
  if (!x.allFinite()) throw Error(fmt::format("the equations of motion are singular at omega_e = {} rad/s", w));
  return x;
}

NaturalMode natural_mode(int dof, const Matrix6d& mass, const Matrix6d& stiffness,
                         const std::function<RadiationMatrices(double)>& radiation_at, double extra_damping,
                         double initial_frequency, double initial_slope) {
  NaturalMode mode;
  mode.dof = dof;
  const double c = stiffness(dof, dof), m = mass(dof, dof);
  if (!(c > 0.0) || !(m > 0.0)) return mode;
  // The fixed point omega = g(omega) = sqrt(C / (M + A(omega))) as the root of
  // f = g - omega: a damped fixed-point step first (A(omega) falls with omega
  // near heave resonance, which can make the plain iteration oscillate), then
  // secant steps on f, which converge superlinearly where the damped steps gain
  // about one bit each (from a start 1e-3 off, some 17 steps to 1e-8; every step
  // is a solve of every section when A is computed exactly). A secant step that
  // would not stay within a factor 2 of omega (or the last two f equal: A with a
  // jump, a close-fit panel level changing in between) is replaced by the damped
  // one. The answer is the last omega at which A was evaluated, with
  // |g - omega| <= 1e-8 omega there. Given a slope of f near the start, the
  // first step is Newton's with it (guarded alike).
  double w = initial_frequency > 0.0 ? initial_frequency : std::sqrt(c / m);
  double w_before = 0.0, f_before = 0.0;
  RadiationMatrices r;
  bool evaluated = false;  // r is A(w) of the current w
  for (mode.iterations = 1; mode.iterations <= 50; ++mode.iterations) {
    r = radiation_at(w);
    evaluated = true;
    // A negative added mass larger than the body's own (a spiky or
    // self-intersecting hull can give one) leaves omega^2 (M + A) = C without
    // a real root here: stop at the last frequency, not converged, rather
    // than carry the square root of a negative number into the next solve.
    const double virtual_mass = m + r.added_mass(dof, dof);
    if (!(virtual_mass > 0.0) || !std::isfinite(virtual_mass)) break;
    const double f = std::sqrt(c / virtual_mass) - w;
    if (mode.iterations > 1 && f != f_before) mode.slope = (f - f_before) / (w - w_before);
    if (std::abs(f) <= 1e-8 * w) {
      mode.converged = true;
      break;
    }
    double next = w + 0.5 * f;
    if (mode.iterations > 1 && f != f_before) {
      const double secant = w - f * (w - w_before) / (f - f_before);
      if (secant >= 0.5 * w && secant <= 2.0 * w) next = secant;
    } else if (mode.iterations == 1 && initial_slope != 0.0) {
      const double newton = w - f / initial_slope;
      if (newton >= 0.5 * w && newton <= 2.0 * w) next = newton;
    }
    w_before = w, f_before = f;
    w = next;
    evaluated = false;
  }
  if (!evaluated) r = radiation_at(w);
  mode.frequency = w;
  mode.period = 2.0 * std::numbers::pi / w;
  mode.added = r.added_mass(dof, dof);
  // Without a positive virtual mass there is no critical damping to compare with (the mode is flagged unconverged).
  mode.damping_ratio = m + mode.added > 0.0 ? (r.damping(dof, dof) + extra_damping) / (2.0 * std::sqrt((m + mode.added) * c)) : 0.0;
  if (!(m + mode.added > 0.0)) mode.converged = false;
  return mode;
}

double critical_roll_damping(const NaturalMode& roll, const Matrix6d& mass, const Matrix6d& stiffness) {
  const double c44 = stiffness(dof::roll, dof::roll), m44 = mass(dof::roll, dof::roll) + roll.added;
  if (!(c44 > 0.0) || !(m44 > 0.0)) return 0.0;
  return 2.0 * std::sqrt(m44 * c44);
}

Eigen::Vector3cd point_motion(const Vector6cd& x, const Eigen::Vector3d& point, const Eigen::Vector3d& cog) {
  const Eigen::Vector3cd r = (point - cog).cast<cd>();
  const Eigen::Vector3cd theta = x.tail<3>();
  return x.head<3>() + theta.cross(r);
}

Eigen::Vector3cd felt_acceleration(const Vector6cd& x, double encounter_frequency, const Eigen::Vector3d& point,
                                   const Eigen::Vector3d& cog, double g) {
  const double w = encounter_frequency;
  Eigen::Vector3cd a = -w * w * point_motion(x, point, cog);
  // Gravity in ship axes, to first order: g_ship = (g eta5, -g eta4, -g).
  a.x() -= g * x(dof::pitch);
  a.y() += g * x(dof::roll);
  return a;
}

}  // namespace seastrip
