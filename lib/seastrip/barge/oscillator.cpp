#include "seastrip/barge/oscillator.hpp"

#include <boost/math/special_functions/sinc.hpp>
#include <boost/math/special_functions/sinhc.hpp>
#include <cmath>
#include <numbers>
#include <string>

#include "seastrip/core/error.hpp"

namespace seastrip {
namespace {

bool finite_nonnegative(double v) { return std::isfinite(v) && v >= 0.0; }

}  // namespace

Oscillator::Oscillator(double inertia, double damping, double stiffness)
    : m_(inertia), b_(damping), c_(stiffness) {
  if (!(std::isfinite(inertia) && inertia > 0.0))
    throw Error("oscillator: inertia must be positive, got " + std::to_string(inertia));
  if (!finite_nonnegative(damping))
    throw Error("oscillator: damping must be >= 0, got " + std::to_string(damping));
  if (!(std::isfinite(stiffness) && stiffness > 0.0))
    throw Error("oscillator: stiffness must be positive (a statically stable system), got " +
                std::to_string(stiffness));
}

Oscillator Oscillator::from_damping_ratio(double inertia, double damping_ratio, double stiffness) {
  if (!finite_nonnegative(damping_ratio))
    throw Error("oscillator: damping ratio must be >= 0, got " + std::to_string(damping_ratio));
  const Oscillator undamped(inertia, 0.0, stiffness);  // validates m and c
  return Oscillator(inertia, damping_ratio * undamped.critical_damping(), stiffness);
}

double Oscillator::natural_frequency() const noexcept { return std::sqrt(c_ / m_); }

double Oscillator::natural_period() const noexcept {
  return 2.0 * std::numbers::pi / natural_frequency();
}

double Oscillator::critical_damping() const noexcept { return 2.0 * std::sqrt(m_ * c_); }

double Oscillator::damping_ratio() const noexcept { return b_ / critical_damping(); }

double Oscillator::damped_frequency() const noexcept {
  const double zeta = damping_ratio();
  return zeta < 1.0 ? natural_frequency() * std::sqrt(1.0 - zeta * zeta) : 0.0;
}

HarmonicResponse Oscillator::respond(double omega, std::complex<double> force) const {
  if (!finite_nonnegative(omega))
    throw Error("oscillator: forcing frequency must be >= 0, got " + std::to_string(omega));
  // Seed eq. 3.09-3.11 equate sine and cosine coefficients; in complex form
  // that is one division, and |X| and arg X give eq. 3.12 and 3.13 at once.
  const std::complex<double> impedance(c_ - m_ * omega * omega, omega * b_);
  HarmonicResponse out;
  out.amplitude = force / impedance;
  out.frequency_ratio = omega / natural_frequency();
  out.daf = dynamic_amplification_factor(out.frequency_ratio, damping_ratio());
  out.phase_lag = phase_lag(out.frequency_ratio, damping_ratio());
  return out;
}

// x_h(t) = e^{-zeta w_n t} [A C(t) + (V + zeta w_n A) S(t)]
// with A = x_h(0), V = x_h'(0) and, writing q = w_n^2 (1 - zeta^2),
//   q > 0 (underdamped):  C = cos(w_d t),  S = sin(w_d t)/w_d = t sinc(w_d t),   w_d = sqrt(q)
//   q = 0 (critical):     C = 1,           S = t
//   q < 0 (overdamped):   C = cosh(mu t),  S = sinh(mu t)/mu = t sinhc(mu t),   mu = sqrt(-q)
// Substituting x = e^{-a t} y (a = zeta w_n) into x'' + 2 a x' + w_n^2 x = 0
// gives y'' + q y = 0, which C and S solve with C(0) = 1, C'(0) = 0, S(0) = 0,
// S'(0) = 1, so x_h(0) = A and x_h'(0) = -a A + (V + a A) = V. Writing S with
// sinc/sinhc (Boost.Math) makes the three cases one continuous formula: no
// separate branch, and no 0/0 as zeta -> 1. This is the general form of the
// seed's eq. 3.18-3.21, which covers 0 <= zeta < 1 only.
TimeHistoryPoint Oscillator::time_history(double t, double x0, double v0, double omega,
                                          std::complex<double> force) const {
  const HarmonicResponse p = respond(omega, force);
  // x_p(t) = Re{X e^{iwt}}: x_p(0) = Re X, x_p'(0) = -w Im X. The initial
  // conditions hold for the total x = x_h + x_p (seed eq. 3.20-3.21 use
  // z0 + Z sin(eps) and z0' - w Z cos(eps): the same thing for F = -i F0).
  const double a0 = x0 - p.amplitude.real();
  const double v_h0 = v0 + omega * p.amplitude.imag();

  const double wn = natural_frequency();
  const double zeta = damping_ratio();
  const double alpha = zeta * wn;
  const double q = wn * wn * (1.0 - zeta) * (1.0 + zeta);
  const double s_coefficient = v_h0 + alpha * a0;

  double homogeneous = 0.0;
  if (q >= 0.0) {
    const double wd = std::sqrt(q);
    const double decay = std::exp(-alpha * t);
    homogeneous = decay * (a0 * std::cos(wd * t) + s_coefficient * t * boost::math::sinc_pi(wd * t));
  } else {
    const double mu = std::sqrt(-q);
    if (mu * t < 1.0) {
      const double decay = std::exp(-alpha * t);
      homogeneous =
          decay * (a0 * std::cosh(mu * t) + s_coefficient * t * boost::math::sinhc_pi(mu * t));
    } else {
      // e^{-a t} cosh(mu t) and sinh(mu t) written with the two real roots
      // -a +- mu (both negative) so nothing overflows for large t.
      const double slow = std::exp((mu - alpha) * t);
      const double fast = std::exp(-(mu + alpha) * t);
      homogeneous = a0 * 0.5 * (slow + fast) + s_coefficient * (slow - fast) / (2.0 * mu);
    }
  }
  const double particular = (p.amplitude * std::polar(1.0, omega * t)).real();
  return {homogeneous, particular};
}

UnderdampedTransient Oscillator::underdamped_transient(double x0, double v0, double omega,
                                                       std::complex<double> force) const {
  const double zeta = damping_ratio();
  if (!(zeta < 1.0))
    throw Error("oscillator: the amplitude/phase form of the transient (seed eq. 3.18-3.21) needs "
                "an underdamped system, zeta = " + std::to_string(zeta) + " >= 1");
  const HarmonicResponse p = respond(omega, force);
  const double a0 = x0 - p.amplitude.real();
  const double v_h0 = v0 + omega * p.amplitude.imag();
  const double wd = damped_frequency();
  // X0 sin(phi0) = A and X0 cos(phi0) = (V + zeta w_n A) / w_d from x_h(0), x_h'(0).
  const double cos_part = (v_h0 + zeta * natural_frequency() * a0) / wd;
  return {std::hypot(a0, cos_part), std::atan2(a0, cos_part)};
}

double dynamic_amplification_factor(double frequency_ratio, double damping_ratio) noexcept {
  const double r = frequency_ratio;
  return 1.0 / std::hypot(1.0 - r * r, 2.0 * damping_ratio * r);
}

double phase_lag(double frequency_ratio, double damping_ratio) noexcept {
  const double r = frequency_ratio;
  return std::atan2(2.0 * damping_ratio * r, 1.0 - r * r);
}

}  // namespace seastrip
