#pragma once
// Deep-water 2D pulsating-source Green function and its integrals over straight
// panels, for the Frank close-fit method (close_fit.hpp).
//
// Field point p = (y, z), source q = (eta, zeta), both in the fluid z <= 0;
// K = omega^2 / g; time factor e^{i omega t}. The potential of a unit source
// pulsating as Re{e^{i omega t}} is (the 2D deep-water wave source of Wehausen &
// Laitone 1960, Surface Waves, and Frank 1967; Journee & Adegeest, SEAWAY
// theoretical manual, TU Delft report 1370; Newman 1977, Marine Hydrodynamics,
// ch. 6; derived again and rewritten here for e^{i omega t}, y to port, z up):
//
//   G(p, q) = ln r - ln r'
//           + 2 PV int_0^inf e^{k (z + zeta)} cos(k (y - eta)) / (K - k) dk
//           + 2 pi i e^{K (z + zeta)} cos(K (y - eta)),
//
// r = |p - q|, r' = |p - q'| with q' = (eta, -zeta) the image above the surface.
// It satisfies G_z = K G on z = 0 (both parts of the sum give -2 zeta / r0^2 there
// and cancel), and the added regular wave makes it outgoing:
// G -> 2 pi i e^{K (z + zeta)} e^{-i K |y - eta|} for |y| -> inf, i.e. waves
// Re{e^{i (omega t - K |y|)}} running away from the source. Limits: K -> 0 gives
// ln r + ln r' + const (rigid wall), K -> inf gives ln r - ln r' (phi = 0 on z = 0).
//
// With the complex variable w = (z + zeta) + i (y - eta) (Re w <= 0), the wave
// integral is closed by the exponential integral (exponential_integral.hpp):
// PV int_0^inf e^{k w}/(k - K) dk = e^{K w} (E1(K w) + i pi sgn(Im w)) (for real
// w < 0 this is -e^{K w} Ei(-K w), and off the axis its analytic continuation), so
//
//   G = ln r - ln r' - 2 Re H(K w) + 2 pi i Re e^{K w},
//   H(v) = e^v E1(v) + i pi sgn(Im v) e^v.
//
// The term i pi sgn(Im v) e^v is the wave part's 2 pi e^{K X} sin(K |y - eta|): it
// turns e^v E1(v), which jumps across the cut v < 0, into the analytic continuation
// H, regular on the whole half plane Re v < 0. H has the antiderivative
//
//   Phi(v) = e^v E1(v) + ln v + i pi sgn(Im v) (e^v - 1),  Phi' = H,  H' = H - 1/v,
//
// also regular across v < 0 (the jumps of the three terms cancel) and finite at
// v = 0 (Phi(0) = -gamma). Since w is linear along a straight panel, the wave part of
// a panel integral and of its gradient is a difference of Phi (resp. H) at the two
// panel ends: one E1 per panel end per field point, shared by adjacent panels. The
// Rankine part ln r - ln r' is integrated analytically as usual (Hess & Smith 1964).

#include <cmath>
#include <complex>
#include <numbers>

#include "seastrip/geometry/section.hpp"

namespace seastrip {

// A complex (e^{i omega t}) value with its gradient with respect to the field point.
struct GreenValue {
  std::complex<double> value{};
  std::complex<double> d_dy{};
  std::complex<double> d_dz{};
};

// G(p, q) and grad_p G for a point source (p != q, K > 0).
GreenValue deep_water_green(const Point2& field, const Point2& source, double K);

// int_panel (ln r - ln r') ds and its gradient with respect to the field point, for
// the straight panel from a to b. `on_panel` says the field point is the panel's own
// collocation point: the gradient is then the limit from the side of the normal
// (t_z, -t_y) (t = (b - a)/|b - a|), where the normal derivative of int ln r is pi.
struct RankinePanel {
  double value = 0.0;
  double d_dy = 0.0;
  double d_dz = 0.0;
};
RankinePanel rankine_panel_integral(const Point2& field, const Point2& a, const Point2& b,
                                    bool on_panel = false);

// int_a^b ln|p - q| ds and its gradient in p (Hess & Smith 1964, constant-strength
// source panel), with ln|p - a| and ln|p - b| given so that adjacent panels share
// them (0 stands for ln 0 where p is a panel end: the x ln x terms vanish there).
// With xi, eta the coordinates of p along t and along the normal n = (t_z, -t_y)
// from a, and theta the angle the panel subtends at p (signed with eta),
//   int ln r ds = xi ln|p - a| - (xi - L) ln|p - b| - L + eta theta,
//   grad        = t (ln|p - a| - ln|p - b|) + n theta.
// `on_panel`: p is the panel's midpoint, approached from the side of n (theta = pi).
struct LogPanel {
  double value = 0.0;
  double d_dy = 0.0;
  double d_dz = 0.0;
};
LogPanel log_panel_integral(const Point2& p, const Point2& a, const Point2& b, double log_ra, double log_rb,
                            bool on_panel);
// The same with the panel's frame given: its start a, unit tangent t = (b - a) / L,
// normal n = (t_z, -t_y) and length L = |b - a|, computed once per panel by a
// caller that integrates it at many field points (the close-fit Rankine part).
// With the frame computed as above it gives the same numbers bit for bit.
struct PanelFrame {
  Point2 a, t, n;
  double L = 0.0;
};
PanelFrame panel_frame(const Point2& a, const Point2& b);
inline LogPanel log_panel_integral(const Point2& p, const PanelFrame& f, double log_ra, double log_rb,
                                   bool on_panel) {
  const Point2 pa = p - f.a;
  const double xi = pa.dot(f.t);
  const double eta = on_panel ? 0.0 : pa.dot(f.n);
  const double theta = on_panel ? std::numbers::pi : std::atan2(f.L * eta, eta * eta + xi * (xi - f.L));
  const double value = xi * log_ra - (xi - f.L) * log_rb - f.L + eta * theta;
  const double along = log_ra - log_rb;
  return {value, f.t.y() * along + f.n.y() * theta, f.t.z() * along + f.n.z() * theta};
}

// Phi, H and e^v at v = K (w) for one panel end (field point p, panel end e).
struct WaveEndpoint {
  std::complex<double> phi{};  // Phi(v)
  std::complex<double> h{};    // H(v)
  std::complex<double> exp_v{};
};
WaveEndpoint wave_endpoint(const Point2& field, const Point2& end, double K);
// The same from v = K w and e^v, for callers that have e^v as the product
// e^{K (z + i y)} e^{K (zeta - i eta)} of per-point factors.
WaveEndpoint wave_endpoint(std::complex<double> v, std::complex<double> exp_v);
// The same with ln(-v) supplied too: Phi = H + ln(-v) (since ln v - i pi sgn(Im v)
// = ln(-v) on Re v <= 0), and the solver has ln(-v) = ln K + ln(-w) from the
// frequency-independent geometry, without a complex logarithm per pair.
WaveEndpoint wave_endpoint(std::complex<double> v, std::complex<double> exp_v, std::complex<double> log_minus_v);

// The wave part of a panel integral, int_a^b (G - ln r + ln r') ds, and its
// gradient, from the two panel ends (unit tangent t = (b - a)/|b - a|).
GreenValue wave_panel_integral(const WaveEndpoint& a, const WaveEndpoint& b, const Point2& tangent,
                               double K);

// The whole panel integral int_a^b G ds with its gradient (tests and one-off use;
// the solver assembles from the two parts to reuse panel ends and Rankine parts).
GreenValue panel_green_integral(const Point2& field, const Point2& a, const Point2& b, double K,
                                bool on_panel = false);

}  // namespace seastrip
