#include "seastrip/section/green_function.hpp"

#include <cmath>
#include <limits>
#include <numbers>

#include "seastrip/section/exponential_integral.hpp"

namespace seastrip {
namespace {

using cd = std::complex<double>;
constexpr double pi = std::numbers::pi;
constexpr cd i_pi{0.0, std::numbers::pi};

// v = K w for field p and source q, w = (z + zeta) + i (y - eta). A zero imaginary
// part is made +0 so that E1 and sgn take the same side of the cut (either side
// gives the same H and Phi, but both must agree).
cd scaled_argument(const Point2& p, const Point2& q, double K) {
  return {K * (p.z() + q.z()), K * (p.y() - q.y()) + 0.0};
}

double sgn_imag(cd v) { return std::signbit(v.imag()) ? -1.0 : 1.0; }

// int_a^b ln|p - q| ds and its gradient in p (Hess & Smith 1964, constant-strength
// source panel): with xi, eta the coordinates of p along t and along the normal
// n = (t_z, -t_y) from a, r0 = |p - a|, rL = |p - b| and theta the angle the
// panel subtends at p (signed with eta),
//   int ln r ds = xi ln r0 - (xi - L) ln rL - L + eta theta,
//   grad        = t ln(r0 / rL) + n theta.
LogPanel log_integral(const Point2& p, const Point2& a, const Point2& b, bool on_panel) {
  const double r0 = (p - a).norm(), rL = (p - b).norm();
  return log_panel_integral(p, a, b, r0 > 0.0 ? std::log(r0) : 0.0, rL > 0.0 ? std::log(rL) : 0.0, on_panel);
}

}  // namespace

PanelFrame panel_frame(const Point2& a, const Point2& b) {
  const Point2 d = b - a;
  const double L = d.norm();
  const Point2 t = d / L;
  return {a, t, Point2(t.z(), -t.y()), L};
}

LogPanel log_panel_integral(const Point2& p, const Point2& a, const Point2& b, double log_ra, double log_rb,
                            bool on_panel) {
  return log_panel_integral(p, panel_frame(a, b), log_ra, log_rb, on_panel);
}

GreenValue deep_water_green(const Point2& field, const Point2& source, double K) {
  const double dy = field.y() - source.y();
  const double dz = field.z() - source.z();
  const double sz = field.z() + source.z();
  const double r2 = dy * dy + dz * dz;
  const double ri2 = dy * dy + sz * sz;
  const cd v = scaled_argument(field, source, K);
  const WaveEndpoint e = wave_endpoint(field, source, K);
  const cd h_prime = e.h - 1.0 / v;
  GreenValue g;
  g.value = cd(0.5 * std::log(r2 / ri2) - 2.0 * e.h.real(), 2.0 * pi * e.exp_v.real());
  g.d_dz = cd(dz / r2 - sz / ri2 - 2.0 * K * h_prime.real(), 2.0 * pi * K * e.exp_v.real());
  g.d_dy = cd(dy / r2 - dy / ri2 + 2.0 * K * h_prime.imag(), -2.0 * pi * K * e.exp_v.imag());
  return g;
}

RankinePanel rankine_panel_integral(const Point2& field, const Point2& a, const Point2& b, bool on_panel) {
  // ln r' at p equals ln r at the mirror image p' = (y, -z), so the image part is
  // the same panel integral at p', with d/dz flipped.
  const LogPanel direct = log_integral(field, a, b, on_panel);
  const LogPanel image = log_integral(Point2(field.y(), -field.z()), a, b, false);
  return {direct.value - image.value, direct.d_dy - image.d_dy, direct.d_dz + image.d_dz};
}

WaveEndpoint wave_endpoint(const Point2& field, const Point2& end, double K) {
  const cd v = scaled_argument(field, end, K);
  return wave_endpoint(v, std::exp(v));
}

WaveEndpoint wave_endpoint(cd v, cd exp_v) {
  v.imag(v.imag() + 0.0);  // -0 -> +0, see scaled_argument
  if (v == cd(0.0, 0.0)) {
    constexpr double euler_gamma = 0.577215664901532860606512090082402431;
    constexpr double inf = std::numeric_limits<double>::infinity();
    return {cd(-euler_gamma, 0.0), cd(inf, 0.0), cd(1.0, 0.0)};
  }
  const ExponentialIntegralParts e = exponential_integral_parts(v, exp_v);
  const cd branch = sgn_imag(v) * i_pi;
  return {e.scaled + e.log_z + branch * (e.exp_z - 1.0), e.scaled + branch * e.exp_z, e.exp_z};
}

WaveEndpoint wave_endpoint(cd v, cd exp_v, cd log_minus_v) {
  if (v == cd(0.0, 0.0)) return wave_endpoint(v, exp_v);
  const cd h = continued_scaled_exponential_integral_e1(v, exp_v, log_minus_v);
  return {h + log_minus_v, h, exp_v};
}

GreenValue wave_panel_integral(const WaveEndpoint& a, const WaveEndpoint& b, const Point2& tangent,
                               double K) {
  // w(s) = w_a + s c along the panel with c = t_z - i t_y, so ds = dv / (K c);
  // |c| = 1, so 1/c = conj(c).
  const cd inv_c(tangent.z(), tangent.y());
  const cd d_phi = (b.phi - a.phi) * inv_c;
  const cd d_h = (b.h - a.h) * inv_c;
  const cd d_exp = (b.exp_v - a.exp_v) * inv_c;
  GreenValue g;
  g.value = cd(-2.0 * d_phi.real() / K, 2.0 * pi * d_exp.real() / K);
  g.d_dz = cd(-2.0 * d_h.real(), 2.0 * pi * d_exp.real());
  g.d_dy = cd(2.0 * d_h.imag(), -2.0 * pi * d_exp.imag());
  return g;
}

GreenValue panel_green_integral(const Point2& field, const Point2& a, const Point2& b, double K,
                                bool on_panel) {
  const RankinePanel r = rankine_panel_integral(field, a, b, on_panel);
  const Point2 t = (b - a).normalized();
  GreenValue g = wave_panel_integral(wave_endpoint(field, a, K), wave_endpoint(field, b, K), t, K);
  g.value += r.value;
  g.d_dy += r.d_dy;
  g.d_dz += r.d_dz;
  return g;
}

}  // namespace seastrip
