#pragma once
// The linear single-degree-of-freedom oscillator of the seed report §3.3,
//   m x'' + b x' + c x = F(t)                                   (seed eq. 3.04-3.06),
// shared by the barge's heave (x = z, m = M + a_z) and roll (x = phi,
// m = I44 + A44): one concept, one place. Forcing is harmonic and written in
// the project's complex convention F(t) = Re{F e^{i w t}} (docs/conventions.md
// #complex-amplitudes-and-phase); the seed's F0 sin(w t) is the special case F = -i F0.

#include <complex>

namespace seastrip {

// Steady (particular) harmonic response to F(t) = Re{F e^{i w t}}.
struct HarmonicResponse {
  std::complex<double> amplitude;  // X, x_p(t) = Re{X e^{i w t}}
  double frequency_ratio = 0;      // r = w / w_n                         (seed eq. 3.15)
  double daf = 0;                  // |X| c / |F|                         (seed eq. 3.16)
  double phase_lag = 0;            // eps in [0, pi]: x lags F by eps     (seed eq. 3.13, 3.22)
};

// Initial-value solution x(t) = x_h(t) + x_p(t), split so each part can be
// inspected (the seed's Fig. of the transient dying out).
struct TimeHistoryPoint {
  double homogeneous = 0;  // x_h(t), seed eq. 3.18 (underdamped) and its critical/overdamped forms
  double particular = 0;   // x_p(t)
  double total() const noexcept { return homogeneous + particular; }
};

// Seed eq. 3.18, 3.20, 3.21 for the underdamped homogeneous solution
// x_h = X0 e^{-zeta w_n t} sin(w_d t + phi0).
struct UnderdampedTransient {
  double amplitude = 0;  // X0 (seed eq. 3.20)
  double phase = 0;      // phi0 (seed eq. 3.21), from atan2 so every quadrant is right
};

class Oscillator {
 public:
  // inertia m = structural + added (> 0), damping b (>= 0), stiffness c (> 0).
  // Throws seastrip::Error otherwise: with c <= 0 (e.g. a negative GM) there is
  // no oscillation and none of the formulas below means anything.
  Oscillator(double inertia, double damping, double stiffness);

  // Damping b = 2 zeta sqrt(m c) from a fraction zeta of critical (seed eq. 3.15).
  static Oscillator from_damping_ratio(double inertia, double damping_ratio, double stiffness);

  double inertia() const noexcept { return m_; }
  double damping() const noexcept { return b_; }
  double stiffness() const noexcept { return c_; }

  double natural_frequency() const noexcept;  // w_n = sqrt(c/m)            (seed eq. 3.15)
  double natural_period() const noexcept;     // T_n = 2 pi / w_n           (seed eq. 3.60)
  double critical_damping() const noexcept;   // b_c = 2 sqrt(m c)
  double damping_ratio() const noexcept;      // zeta = b / b_c             (seed eq. 3.15)
  // w_d = w_n sqrt(1 - zeta^2) (seed eq. 3.19); 0 when critically or over-damped.
  double damped_frequency() const noexcept;

  // X = F / (c - m w^2 + i w b). w >= 0; w = 0 is the static deflection.
  HarmonicResponse respond(double omega, std::complex<double> force) const;

  // x(t) for x(0) = x0, x'(0) = v0 under F(t) = Re{F e^{i w t}} (F = 0 gives
  // the free transient alone). Valid for every zeta >= 0: under-, critically
  // and over-damped are one formula (see oscillator.cpp).
  TimeHistoryPoint time_history(double t, double x0, double v0, double omega,
                                std::complex<double> force) const;

  // The seed's amplitude/phase form of the transient (eq. 3.20-3.21) for the
  // same initial conditions. Only for 0 <= zeta < 1; throws seastrip::Error
  // otherwise (there is no oscillating transient to give an amplitude of).
  UnderdampedTransient underdamped_transient(double x0, double v0, double omega,
                                             std::complex<double> force) const;

 private:
  double m_;
  double b_;
  double c_;
};

// DAF(r, zeta) = 1 / sqrt((1 - r^2)^2 + (2 zeta r)^2)            (seed eq. 3.16)
double dynamic_amplification_factor(double frequency_ratio, double damping_ratio) noexcept;

// Phase lag of the response behind the force, eps = atan2(2 zeta r, 1 - r^2)
// in [0, pi] (seed eq. 3.22; the seed's tan^-1 of the quotient would jump from
// +pi/2 to -pi/2 through resonance: atan2 keeps the lag continuous).
double phase_lag(double frequency_ratio, double damping_ratio) noexcept;

}  // namespace seastrip
