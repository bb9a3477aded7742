#include "seastrip/section/close_fit.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <limits>
#include <numbers>
#include <optional>
#include <string>

#include <fmt/format.h>

#include "seastrip/core/error.hpp"
#include "seastrip/section/exponential_integral.hpp"
#include "seastrip/section/finite_depth_green.hpp"
#include "seastrip/section/green_function.hpp"
#include "seastrip/section/vector_clones.hpp"
#include "seastrip/wave/dispersion.hpp"

namespace seastrip {
namespace {

using cd = std::complex<double>;
using Eigen::Index;
constexpr double pi = std::numbers::pi;

Point2 mirror(const Point2& p) { return {-p.y(), p.z()}; }

// int_0^L e^{alpha(s)} ds for alpha linear from alpha_a to alpha_b: L e^{alpha_a}
// (e^d - 1)/d, d = alpha_b - alpha_a, with the series where d is small (the exact
// integral of the incident-wave and far-field exponentials over a straight panel).
// Where Re d > 0 it is taken as L e^{alpha_b} (1 - e^{-d})/d, the same value with
// the end of larger real part outside: both factors then stay bounded, where
// e^{alpha_a} e^d would be 0 * inf = NaN once a panel spans more than 709 / k in
// depth (short waves on a deep panel).
//
// |d| < 1e-4 is tested as |d|^2 < 1e-8 from the parts, without the hypot of
// std::abs (5% of a forward-speed run, which takes this integral per panel,
// stencil node and wave); the two tests can only differ for |d| within a
// rounding of 1e-4, where both branches agree to rounding.
cd segment_exponential_integral(cd alpha_a, cd alpha_b, double L) {
  const cd d = alpha_b - alpha_a;
  if (d.real() * d.real() + d.imag() * d.imag() < 1e-8) return L * std::exp(alpha_a) * (1.0 + d * (0.5 + d / 6.0));
  if (d.real() > 0.0) return L * std::exp(alpha_b) * ((1.0 - std::exp(-d)) / d);
  return L * std::exp(alpha_a) * ((std::exp(d) - 1.0) / d);
}

// Panel ends on the port half: N panels distributed over the polyline by arc
// length. Vertices turning by more than `corner_deg` (chines, bilge knuckles; the
// keel point when the section has a V bottom) stay panel ends, and the panels are
// cosine-clustered towards them, where the flow is singular and constant-strength
// panels converge slowest; elsewhere the spacing is uniform in arc length.
// How a piece of contour continues beyond one of its ends: by its mirror image in
// the centreplane y = 0, by its image in the free surface z = 0 (a waterline end),
// or by itself (a closed loop).
enum class PieceEnd { centreplane, surface, loop };

// For a closed loop (`start` == loop) the nodes end with a repeat of the first.
std::vector<Point2> panel_nodes(const std::vector<Point2>& input, int panels, double corner_deg, PieceEnd start,
                                PieceEnd end) {
  std::vector<Point2> p;
  for (const Point2& q : input) {
    if (p.empty() || (q - p.back()).norm() > 1e-12) p.push_back(q);
  }
  if (start == PieceEnd::loop) {
    while (p.size() > 1 && (p.back() - p.front()).norm() <= 1e-12) p.pop_back();
    if (p.size() < 3) throw GeometryError("close-fit: a closed wetted contour needs at least three distinct points");
    p.push_back(p.front());
  }
  if (p.size() < 2) throw GeometryError("close-fit: a piece of the wetted contour has no length");
  const std::size_t n = p.size();
  std::vector<double> s(n, 0.0);
  for (std::size_t k = 1; k < n; ++k) s[k] = s[k - 1] + (p[k] - p[k - 1]).norm();
  const double corner = corner_deg * pi / 180.0;
  auto turning = [&](const Point2& u, const Point2& v) {
    return std::abs(std::atan2(u.y() * v.z() - u.z() * v.y(), u.dot(v)));
  };
  std::vector<std::size_t> breaks{0};
  // A centreplane end is a corner (a V keel, a chine at a bulb's top) when the
  // contour and its mirror meet at an angle; waterline and loop starts are not
  // clustered to.
  std::vector<bool> is_corner{start == PieceEnd::centreplane && 2.0 * turning(Point2(1.0, 0.0), p[1] - p[0]) > corner};
  for (std::size_t k = 1; k + 1 < n; ++k) {
    if (turning(p[k] - p[k - 1], p[k + 1] - p[k]) > corner) {
      breaks.push_back(k);
      is_corner.push_back(true);
    }
  }
  breaks.push_back(n - 1);
  is_corner.push_back(end == PieceEnd::centreplane && 2.0 * turning(p[n - 1] - p[n - 2], Point2(-1.0, 0.0)) > corner);
  const std::size_t pieces = breaks.size() - 1;
  // Panels per piece proportional to length, at least one each; the remainder to
  // the piece with the longest panels.
  std::vector<int> count(pieces);
  const double total = s.back();
  int used = 0;
  for (std::size_t i = 0; i < pieces; ++i) {
    const double len = s[breaks[i + 1]] - s[breaks[i]];
    count[i] = std::max(1, static_cast<int>(std::floor(panels * len / total)));
    used += count[i];
  }
  while (used < panels) {
    std::size_t best = 0;
    double best_len = -1.0;
    for (std::size_t i = 0; i < pieces; ++i) {
      const double h = (s[breaks[i + 1]] - s[breaks[i]]) / count[i];
      if (h > best_len) best_len = h, best = i;
    }
    ++count[best];
    ++used;
  }
  auto point_at = [&](double arc) {
    const auto it = std::upper_bound(s.begin(), s.end(), arc);
    const std::size_t k = std::clamp<std::size_t>(static_cast<std::size_t>(it - s.begin()), 1, n - 1);
    const double seg = s[k] - s[k - 1];
    const double t = seg > 0.0 ? std::clamp((arc - s[k - 1]) / seg, 0.0, 1.0) : 0.0;
    return Point2(p[k - 1] + t * (p[k] - p[k - 1]));
  };
  std::vector<Point2> nodes{p.front()};
  for (std::size_t i = 0; i < pieces; ++i) {
    const double s0 = s[breaks[i]], s1 = s[breaks[i + 1]];
    const bool c0 = is_corner[i], c1 = is_corner[i + 1];
    for (int k = 1; k <= count[i]; ++k) {
      const double u = static_cast<double>(k) / count[i];
      double w = u;
      if (c0 && c1) w = 0.5 * (1.0 - std::cos(pi * u));
      else if (c1) w = std::sin(0.5 * pi * u);
      else if (c0) w = 1.0 - std::cos(0.5 * pi * u);
      nodes.push_back(k == count[i] ? p[breaks[i + 1]] : point_at(s0 + w * (s1 - s0)));
    }
  }
  return nodes;
}

// A complex matrix as its real and imaginary parts: the form the influence
// matrices are assembled and eliminated in.
struct SplitMatrix {
  Eigen::MatrixXd re, im;
};

// Solves A X = B (A destroyed, B overwritten by X): Gaussian elimination with
// partial pivoting (docs/references.md#golubvanloan2013, ch. 3) on the real
// and imaginary parts held apart. Why not Eigen::PartialPivLU: at the P ~ 20..80
// unknowns of a section it spends as long as the elimination on std::abs (hypot)
// for the matrix 1-norm it keeps for rcond() and for the pivot search; this pivots
// on |a|^2 and needs neither. Split parts make the rank-1 update four plain real
// multiply-adds over contiguous columns, which vectorise (interleaved std::complex
// products do not, and carry the __muldc3 NaN branch).
//
// Two elimination steps per pass over the trailing columns (a rank-2 update, as
// in the algorithm's block forms, the same chapter): the two pivot columns are
// eliminated first, then every other column has both steps applied while it is
// in registers, one load and one store per entry where the step-by-step form
// has two. The arithmetic is the step-by-step form's, operation
// for operation (the second step reads the entry the first one left), so the
// result is the same bit for bit. Deferring the trailing columns' first step past
// the second pivot's row swap is exact: a swap moves whole rows, multipliers
// included, and a step acts on each row by itself. The swaps leave out the
// columns left of the pivot: those hold multipliers no later step reads.
SEASTRIP_VECTOR_CLONES void solve_in_place(SplitMatrix& A, Eigen::MatrixXd& br, Eigen::MatrixXd& bi) {
  const Index n = A.re.rows(), m = br.cols();
  Eigen::MatrixXd& ar = A.re;
  Eigen::MatrixXd& ai = A.im;
  // x -= l u over a column segment (parts xr, xi, lr, li), u a complex scalar.
  // (__restrict: the columns never overlap, which lets the loops vectorise.)
  auto update = [](double* __restrict xr, double* __restrict xi, const double* __restrict lr,
                   const double* __restrict li, double ur, double ui, Index count) {
    for (Index i = 0; i < count; ++i) {
      xr[i] -= lr[i] * ur - li[i] * ui;
      xi[i] -= lr[i] * ui + li[i] * ur;
    }
  };
  // The two steps for one column: x -= l u, then x -= l' u' (u' the column's
  // entry in the second pivot row, after the first step).
  auto update2 = [](double* __restrict xr, double* __restrict xi, const double* __restrict lr,
                    const double* __restrict li, const double* __restrict l2r, const double* __restrict l2i,
                    double ur, double ui, double u2r, double u2i, Index count) {
    for (Index i = 0; i < count; ++i) {
      const double r = xr[i] - (lr[i] * ur - li[i] * ui);
      const double im = xi[i] - (lr[i] * ui + li[i] * ur);
      xr[i] = r - (l2r[i] * u2r - l2i[i] * u2i);
      xi[i] = im - (l2r[i] * u2i + l2i[i] * u2r);
    }
  };
  // The same for two columns x and y (second-row entries v, v'), which share the
  // multipliers' loads.
  auto update2_pair = [](double* __restrict xr, double* __restrict xi, double* __restrict yr, double* __restrict yi,
                         const double* __restrict lr, const double* __restrict li, const double* __restrict l2r,
                         const double* __restrict l2i, const double (&u)[4], const double (&v)[4], Index count) {
    for (Index i = 0; i < count; ++i) {
      const double xr1 = xr[i] - (lr[i] * u[0] - li[i] * u[1]);
      const double xi1 = xi[i] - (lr[i] * u[1] + li[i] * u[0]);
      const double yr1 = yr[i] - (lr[i] * v[0] - li[i] * v[1]);
      const double yi1 = yi[i] - (lr[i] * v[1] + li[i] * v[0]);
      xr[i] = xr1 - (l2r[i] * u[2] - l2i[i] * u[3]);
      xi[i] = xi1 - (l2r[i] * u[3] + l2i[i] * u[2]);
      yr[i] = yr1 - (l2r[i] * v[2] - l2i[i] * v[3]);
      yi[i] = yi1 - (l2r[i] * v[3] + l2i[i] * v[2]);
    }
  };
  // Row k (from column `from` on) swapped with row p, in A and B.
  auto swap_rows = [&](Index k, Index p, Index from) {
    if (p == k) return;
    for (Index c = from; c < n; ++c) {
      std::swap(ar(k, c), ar(p, c));
      std::swap(ai(k, c), ai(p, c));
    }
    br.row(k).swap(br.row(p));
    bi.row(k).swap(bi.row(p));
  };
  // Step k's pivot (the largest |a_ik|^2, i >= k) brought to row k (the row
  // swapped from column `from` on), and its multipliers l_ik = a_ik / a_kk
  // written over column k below the diagonal.
  auto pivot_and_multipliers = [&](Index k, Index from) __attribute__((always_inline)) {
    Index pivot = k;
    double best = ar(k, k) * ar(k, k) + ai(k, k) * ai(k, k);
    for (Index i = k + 1; i < n; ++i) {
      const double size = ar(i, k) * ar(i, k) + ai(i, k) * ai(i, k);
      if (size > best) best = size, pivot = i;
    }
    if (!(best > 0.0)) throw Error("close-fit: singular influence matrix");
    swap_rows(k, pivot, from);
    const double inv_r = ar(k, k) / best, inv_i = -ai(k, k) / best;
    double* lr = ar.col(k).data() + k + 1;
    double* li = ai.col(k).data() + k + 1;
    for (Index i = 0; i < n - k - 1; ++i) {
      const double r = lr[i], im = li[i];
      lr[i] = r * inv_r - im * inv_i;
      li[i] = r * inv_i + im * inv_r;
    }
  };
  // Column (xr, xi) of A or B through steps k and k + 1 (rows k + 1 on): its
  // entries in the two pivot rows (the second after the first step: U's, final)
  // as u = (Re, Im, Re', Im').
  auto pivot_row_entries = [&](double* xr, double* xi, Index k, double (&u)[4]) {
    const double lr = ar(k + 1, k), li = ai(k + 1, k);
    u[0] = xr[k], u[1] = xi[k];
    xr[k + 1] -= lr * u[0] - li * u[1];
    xi[k + 1] -= lr * u[1] + li * u[0];
    u[2] = xr[k + 1], u[3] = xi[k + 1];
  };
  auto eliminate_column2 = [&](double* xr, double* xi, Index k) {
    double u[4];
    pivot_row_entries(xr, xi, k, u);
    update2(xr + k + 2, xi + k + 2, ar.col(k).data() + k + 2, ai.col(k).data() + k + 2, ar.col(k + 1).data() + k + 2,
            ai.col(k + 1).data() + k + 2, u[0], u[1], u[2], u[3], n - k - 2);
  };
  auto eliminate_columns2 = [&](double* xr, double* xi, double* yr, double* yi, Index k) {
    double u[4], v[4];
    pivot_row_entries(xr, xi, k, u);
    pivot_row_entries(yr, yi, k, v);
    update2_pair(xr + k + 2, xi + k + 2, yr + k + 2, yi + k + 2, ar.col(k).data() + k + 2, ai.col(k).data() + k + 2,
                 ar.col(k + 1).data() + k + 2, ai.col(k + 1).data() + k + 2, u, v, n - k - 2);
  };
  Index k = 0;
  for (; k + 1 < n; k += 2) {
    pivot_and_multipliers(k, k);
    update(ar.col(k + 1).data() + k + 1, ai.col(k + 1).data() + k + 1, ar.col(k).data() + k + 1,
           ai.col(k).data() + k + 1, ar(k, k + 1), ai(k, k + 1), n - k - 1);
    // (Row k + 1's swap moves column k's multipliers with it, which the trailing
    // columns' deferred first step reads.)
    pivot_and_multipliers(k + 1, k);
    Index c = k + 2;
    for (; c + 1 < n; c += 2)
      eliminate_columns2(ar.col(c).data(), ai.col(c).data(), ar.col(c + 1).data(), ai.col(c + 1).data(), k);
    if (c < n) eliminate_column2(ar.col(c).data(), ai.col(c).data(), k);
    for (Index j = 0; j < m; ++j) eliminate_column2(br.col(j).data(), bi.col(j).data(), k);
  }
  if (k < n) {  // odd n: the last step alone (no trailing columns of A)
    pivot_and_multipliers(k, k);
  }
  for (Index j = 0; j < m; ++j) {
    double* xr = br.col(j).data();
    double* xi = bi.col(j).data();
    for (k = n - 1; k >= 0; --k) {
      const double d = ar(k, k) * ar(k, k) + ai(k, k) * ai(k, k);
      const double inv_r = ar(k, k) / d, inv_i = -ai(k, k) / d;
      const double r = xr[k], im = xi[k];
      xr[k] = r * inv_r - im * inv_i;
      xi[k] = r * inv_i + im * inv_r;
      update(xr, xi, ar.col(k).data(), ai.col(k).data(), xr[k], xi[k], k);
    }
  }
}

// The wave part of a body row's entries (field point f, its mirror the second
// image) for `count` panels: the k-th has its ends at a + k and b + k in the
// per-end arrays (a run of consecutive panels, b = a + 1, or a single panel).
// wave_panel_integral written out for what a body row needs: with 1/c = t_z + i t_y
// (green_function.cpp) and nu = n_z + i n_y (the field normal, mirrored),
// d/dn = -2 Re(dH mu) + 2 pi i Re(dE mu), mu = nu / c, and the value
// -2 Re(dPhi / c) / K + 2 pi i Re(dE / c) / K; written to row buffers as the
// symmetric and antisymmetric combinations of the two images (the row of A_s and
// of A_a, of pot_s and of pot_a), which the caller adds into the matrices.
struct BodyRowWave {
  // Per image, H, e^v and Phi = H + ln(-v) at every panel end (complex numbers as
  // pairs of doubles).
  const double *h[2], *exp_v[2], *phi[2];
  const double* tangent_y;  // per panel
  const double* tangent_z;
  double normal_y, normal_z, inv_K;
  // Outputs per panel: d/dn (A_s, A_a) and the value (pot_s, pot_a), real and imaginary parts.
  double *dn_s_re, *dn_s_im, *dn_a_re, *dn_a_im, *value_s_re, *value_s_im, *value_a_re, *value_a_im;
};
template <int Images>
[[gnu::always_inline]] inline void body_row_wave(const BodyRowWave& w, std::size_t j0, std::size_t a, std::size_t b,
                                                 std::size_t count) {
  const double* __restrict ty = w.tangent_y + j0;
  const double* __restrict tz = w.tangent_z + j0;
  const double ny = w.normal_y, nz = w.normal_z, inv_K = w.inv_K;
  // The end values of the two images (the second unused for one).
  const double* __restrict h0 = w.h[0];
  const double* __restrict x0 = w.exp_v[0];
  const double* __restrict p0 = w.phi[0];
  const double* __restrict h1 = w.h[Images - 1];
  const double* __restrict x1 = w.exp_v[Images - 1];
  const double* __restrict p1 = w.phi[Images - 1];
  double* __restrict dn_s_re = w.dn_s_re + j0;
  double* __restrict dn_s_im = w.dn_s_im + j0;
  double* __restrict dn_a_re = w.dn_a_re + j0;
  double* __restrict dn_a_im = w.dn_a_im + j0;
  double* __restrict value_s_re = w.value_s_re + j0;
  double* __restrict value_s_im = w.value_s_im + j0;
  double* __restrict value_a_re = w.value_a_re + j0;
  double* __restrict value_a_im = w.value_a_im + j0;
  // (ivdep: with __restrict alone GCC 12 still finds a dependence it cannot
  // rule out and leaves the loop scalar.)
#pragma GCC ivdep
  for (std::size_t k = 0; k < count; ++k) {
    const double cr = tz[k], ci = ty[k];
    double dn_r[Images], dn_i[Images], value_r[Images], value_i[Images];
    for (int m = 0; m < Images; ++m) {
      const double* hm = m == 0 ? h0 : h1;
      const double* xm = m == 0 ? x0 : x1;
      const double* pm = m == 0 ? p0 : p1;
      const double nu_r = nz, nu_i = m == 0 ? ny : -ny;
      const double mur = cr * nu_r - ci * nu_i, mui = cr * nu_i + ci * nu_r;
      const std::size_t ka = 2 * (a + k), kb = 2 * (b + k);  // (real, imaginary) at the two ends
      const double dh_r = hm[kb] - hm[ka], dh_i = hm[kb + 1] - hm[ka + 1];
      const double de_r = xm[kb] - xm[ka], de_i = xm[kb + 1] - xm[ka + 1];
      const double dp_r = pm[kb] - pm[ka], dp_i = pm[kb + 1] - pm[ka + 1];
      dn_r[m] = -2.0 * (dh_r * mur - dh_i * mui);
      dn_i[m] = 2.0 * pi * (de_r * mur - de_i * mui);
      value_r[m] = -2.0 * inv_K * (dp_r * cr - dp_i * ci);
      value_i[m] = 2.0 * pi * inv_K * (de_r * cr - de_i * ci);
    }
    if constexpr (Images == 2) {
      dn_s_re[k] = dn_r[0] + dn_r[1];
      dn_s_im[k] = dn_i[0] + dn_i[1];
      dn_a_re[k] = dn_r[0] - dn_r[1];
      dn_a_im[k] = dn_i[0] - dn_i[1];
      value_s_re[k] = value_r[0] + value_r[1];
      value_s_im[k] = value_i[0] + value_i[1];
      value_a_re[k] = value_r[0] - value_r[1];
      value_a_im[k] = value_i[0] - value_i[1];
    } else {
      dn_s_re[k] = dn_r[0];
      dn_s_im[k] = dn_i[0];
      value_s_re[k] = value_r[0];
      value_s_im[k] = value_i[0];
    }
  }
}
// The wave term's arguments at a field point p (or its mirror) and every panel
// end q: v = K ((z + zeta) + i (y - eta)), e^v as the product of the point's and
// the end's factors e^{K (z + i y)} e^{K (zeta - i eta)} (both of modulus <= 1;
// one complex exponential per point instead of one per pair), and
// ln(-v) = ln K + ln(-w) from the geometry's ln(-w). Returns how many v are 0.
struct WaveArguments {
  Point2 p;
  cd field_factor;
  double K, log_K;
};
SEASTRIP_VECTOR_CLONES std::size_t wave_arguments(const WaveArguments& args, const double* __restrict end_y,
                                           const double* __restrict end_z, const double* __restrict factor_re,
                                           const double* __restrict factor_im, const cd* __restrict log_minus_w,
                                           std::size_t count, cd* __restrict v, cd* __restrict exp_v,
                                           cd* __restrict log_minus_v) {
  const double py = args.p.y(), pz = args.p.z(), K = args.K, log_K = args.log_K;
  const double fr = args.field_factor.real(), fi = args.field_factor.imag();
  const double* __restrict lw = reinterpret_cast<const double*>(log_minus_w);
  double* __restrict v_parts = reinterpret_cast<double*>(v);
  double* __restrict exp_parts = reinterpret_cast<double*>(exp_v);
  double* __restrict log_parts = reinterpret_cast<double*>(log_minus_v);
  std::size_t zeros = 0;
#pragma GCC ivdep
  for (std::size_t e = 0; e < count; ++e) {
    // (+ 0.0: a real part -0 -> +0, see green_function.cpp)
    const double vr = K * (pz + end_z[e]) + 0.0, vi = K * (py - end_y[e]);
    v_parts[2 * e] = vr;
    v_parts[2 * e + 1] = vi;
    zeros += (vr == 0.0) & (vi == 0.0);
    // (the product of the factors without the __muldc3 branch)
    exp_parts[2 * e] = fr * factor_re[e] - fi * factor_im[e];
    exp_parts[2 * e + 1] = fr * factor_im[e] + fi * factor_re[e];
    log_parts[2 * e] = log_K + lw[2 * e];
    log_parts[2 * e + 1] = lw[2 * e + 1];
  }
  return zeros;
}

// Compiled for the vector extensions (the loop over the panels vectorises).
SEASTRIP_VECTOR_CLONES void body_row_wave_mirrored(const BodyRowWave& w, std::size_t j0, std::size_t a, std::size_t b,
                                                   std::size_t count) {
  body_row_wave<2>(w, j0, a, b, count);
}
SEASTRIP_VECTOR_CLONES void body_row_wave_full(const BodyRowWave& w, std::size_t j0, std::size_t a, std::size_t b,
                                               std::size_t count) {
  body_row_wave<1>(w, j0, a, b, count);
}

}  // namespace

namespace {

// A piece of contour as panelled: its nodes in the contour direction (a closed
// loop's last node repeats its first) and how it continues at its two ends.
struct PanelledPiece {
  std::vector<Point2> nodes;
  PieceEnd start = PieceEnd::surface, end = PieceEnd::surface;
};

// The pieces the solver panels. With symmetry: the port pieces of the section
// (Section::port_pieces), the starboard side being the solver's mirror images.
// Without: every contour in full. A half piece (from the centreplane) gets N
// panels, a full piece 2N, so a demihull or an asymmetric contour is panelled as
// finely as the half of a symmetric one. For a symmetric section solved in full
// (options.use_symmetry = false) the port pieces are panelled and then mirrored,
// so that both solvers see the same panels.
std::vector<PanelledPiece> panelled_pieces(const Section& section, const CloseFitOptions& o, bool mirrored) {
  std::vector<PanelledPiece> out;
  const int N = o.panels;
  const double corner = o.corner_angle_deg;
  if (section.mirror_symmetric) {
    for (const PortPiece& q : section.port_pieces) {
      PanelledPiece piece;
      piece.start = q.closed ? PieceEnd::loop : q.from_centreplane ? PieceEnd::centreplane : PieceEnd::surface;
      piece.end = q.closed ? PieceEnd::loop : q.to_centreplane ? PieceEnd::centreplane : PieceEnd::surface;
      piece.nodes = panel_nodes(q.points, q.from_centreplane ? N : 2 * N, corner, piece.start, piece.end);
      if (mirrored) {
        out.push_back(std::move(piece));
        continue;
      }
      // The same panels in full: the mirror image (reversed, to keep the body on
      // the left) joined at the centreplane, or a separate starboard twin.
      std::vector<Point2> image;
      for (auto it = piece.nodes.rbegin(); it != piece.nodes.rend(); ++it) image.emplace_back(-it->y(), it->z());
      if (q.from_centreplane) {
        PanelledPiece full;
        if (q.to_centreplane) {  // bottom crossing -> top -> (mirror) -> bottom: a closed loop
          full.nodes = piece.nodes;
          full.nodes.insert(full.nodes.end(), image.begin() + 1, image.end());
          full.start = full.end = PieceEnd::loop;
        } else {  // starboard waterline -> keel -> port waterline
          full.nodes = image;
          full.nodes.insert(full.nodes.end(), piece.nodes.begin() + 1, piece.nodes.end());
          full.start = full.end = PieceEnd::surface;
        }
        out.push_back(std::move(full));
      } else {
        PanelledPiece twin{image, piece.start, piece.end};
        out.push_back(std::move(twin));
        out.push_back(std::move(piece));
      }
    }
    return out;
  }
  for (const WettedContour& c : section.contours) {
    PanelledPiece piece;
    piece.start = piece.end = c.closed ? PieceEnd::loop : PieceEnd::surface;
    piece.nodes = panel_nodes(c.points, 2 * N, corner, piece.start, piece.end);
    out.push_back(std::move(piece));
  }
  return out;
}

}  // namespace

CloseFitSection::CloseFitSection(const Section& section, const CloseFitOptions& options) {
  if (section.empty()) throw Error("close-fit: the section is empty (nothing below the waterline)");
  options.validate();
  symmetric_section_ = section.mirror_symmetric;
  mirrored_ = section.mirror_symmetric && options.use_symmetry;
  panels_ = options.panels;
  options_ = options;
  source_ = std::make_shared<const Section>(section);
  const std::vector<PanelledPiece> pieces = panelled_pieces(section, options, mirrored_);
  const double length_scale = std::max({1.0, section.draft, section.waterline_breadth});
  // Body nodes piece after piece (a loop's repeated node not stored twice), and
  // the panels between consecutive nodes of a piece.
  struct PieceRange {
    int first_panel, panels;
    PieceEnd start, end;
  };
  std::vector<PieceRange> ranges;
  for (const PanelledPiece& piece : pieces) {
    const int first_node = static_cast<int>(nodes_.size());
    const bool loop = piece.start == PieceEnd::loop;
    const std::size_t stored = piece.nodes.size() - (loop ? 1 : 0);
    nodes_.insert(nodes_.end(), piece.nodes.begin(), piece.nodes.begin() + static_cast<std::ptrdiff_t>(stored));
    const int panels = static_cast<int>(piece.nodes.size()) - 1;
    ranges.push_back({static_cast<int>(panel_end_.size()), panels, piece.start, piece.end});
    for (int k = 0; k < panels; ++k) {
      const int b = loop && k + 1 == panels ? first_node : first_node + k + 1;
      panel_end_.push_back({first_node + k, b});
    }
    for (PieceEnd e : {piece.start, piece.end}) {
      const Point2& q = e == piece.start ? piece.nodes.front() : piece.nodes.back();
      if (e == PieceEnd::surface && std::abs(q.z()) > 1e-9 * length_scale)
        throw GeometryError("close-fit: a surface-piercing contour does not end on the waterline z = 0");
    }
  }
  n_body_ = static_cast<Index>(panel_end_.size());
  ends_ = nodes_;
  // Interior lids (close_fit.hpp), one per surface-piercing piece, on its waterline
  // chord: from the centreplane to the waterline point for a half piece (its mirror
  // completes it), between the two waterline points for a full one.
  const int lid_half = options.lid_panels_used();
  if (options.suppress_irregular_frequencies && lid_half > 0) {
    for (const PieceRange& r : ranges) {
      if (r.end != PieceEnd::surface) continue;
      const int last = panel_end_[static_cast<std::size_t>(r.first_panel + r.panels - 1)][1];
      const bool half = r.start == PieceEnd::centreplane;
      const int first = half ? -1 : panel_end_[static_cast<std::size_t>(r.first_panel)][0];
      const double y1 = ends_[static_cast<std::size_t>(last)].y();
      const double y0 = half ? 0.0 : ends_[static_cast<std::size_t>(first)].y();
      if (!(std::abs(y1 - y0) > 0.0)) continue;
      const int count = half ? lid_half : 2 * lid_half;
      // Ends ordered by increasing y (the panel integrals do not depend on the
      // direction; this keeps the lid's own normal pointing down).
      const bool forward = y1 > y0;
      const int lo = forward ? first : last, hi = forward ? last : first;
      const double ylo = std::min(y0, y1), yhi = std::max(y0, y1);
      std::vector<int> idx;
      for (int k = 0; k <= count; ++k) {
        if (k == 0 && lo >= 0) {
          idx.push_back(lo);
        } else if (k == count && hi >= 0) {
          idx.push_back(hi);
        } else {
          idx.push_back(static_cast<int>(ends_.size()));
          ends_.emplace_back(ylo + (yhi - ylo) * static_cast<double>(k) / static_cast<double>(count), 0.0);
        }
      }
      const double centre = half ? 0.0 : 0.5 * (y0 + y1);
      const double half_width = half ? y1 : 0.5 * std::abs(y1 - y0);
      for (int k = 0; k < count; ++k) {
        panel_end_.push_back({idx[static_cast<std::size_t>(k)], idx[static_cast<std::size_t>(k + 1)]});
        const double ym = 0.5 * (ends_[static_cast<std::size_t>(idx[static_cast<std::size_t>(k)])].y() +
                                 ends_[static_cast<std::size_t>(idx[static_cast<std::size_t>(k + 1)])].y());
        const double u = (ym - centre) / half_width;
        lid_weight_.push_back(1.0 - u * u);
      }
    }
  }
  n_lid_ = static_cast<Index>(panel_end_.size()) - n_body_;
  for (std::size_t j = 0; j < panel_end_.size(); ++j) {
    const bool continues = j > 0 && panel_end_[j][0] == panel_end_[j - 1][0] + 1 &&
                           panel_end_[j][1] == panel_end_[j - 1][1] + 1;
    if (continues)
      ++panel_runs_.back()[1];
    else
      panel_runs_.push_back({static_cast<int>(j), 1});
  }
  for (const auto& pe : panel_end_) {
    const Point2 a = ends_[static_cast<std::size_t>(pe[0])], b = ends_[static_cast<std::size_t>(pe[1])];
    const double L = (b - a).norm();
    if (!(L > 0.0)) throw GeometryError("close-fit: a panel of zero length (repeated contour point)");
    const Point2 t = (b - a) / L;
    mid_.push_back(0.5 * (a + b));
    tangent_.push_back(t);
    normal_.emplace_back(t.z(), -t.y());  // right of the contour direction: into the fluid
    length_.push_back(L);
  }
  longest_panel_ = *std::max_element(length_.begin(), length_.begin() + n_body_);
  const Index N = n_body_, P = n_body_ + n_lid_;
  const int images = mirrored_ ? 2 : 1;
  log_minus_w_.reserve(static_cast<std::size_t>(images * P) * ends_.size());
  for (Index f = 0; f < P; ++f) {
    for (int m = 0; m < images; ++m) {
      const Point2 p = m == 0 ? mid_[static_cast<std::size_t>(f)] : mirror(mid_[static_cast<std::size_t>(f)]);
      for (const Point2& q : ends_) {
        // ln(-w) as ln|w| + i arg(-w), from |w|^2: -w lies in the right half
        // plane (z, zeta <= 0), away from the branch cut, and the distances
        // are the section's, far from overflow, so clog's guards and its extra
        // precision at |w| ~ 1 buy nothing (its cost was a tenth of the S-175
        // zero-speed run). The argument is clog's own, atan2 of the same
        // parts (signed zeros included), bit for bit.
        const cd w(p.z() + q.z(), p.y() - q.y() + 0.0);
        const double u = -w.real(), v = -w.imag();  // -w
        log_minus_w_.emplace_back(0.5 * std::log(u * u + v * v), std::atan2(v, u));
      }
    }
  }
  mode_normal_.resize(N, 3);
  for (Index i = 0; i < N; ++i) {
    const Point2& n = normal_[static_cast<std::size_t>(i)];
    const Point2& m = mid_[static_cast<std::size_t>(i)];
    mode_normal_(i, 0) = n.y();
    mode_normal_(i, 1) = n.z();
    mode_normal_(i, 2) = m.y() * n.z() - m.z() * n.y();
  }
  // Rankine part: frequency independent. The mirror panel of j at p equals panel j
  // at the mirrored field point, with d/dy reversed. Lid sources (on z = 0) have
  // ln r - ln r' = 0 identically, so their columns are zero here.
  for (int s = 0; s < images; ++s) {
    rankine_normal_[static_cast<std::size_t>(s)] = Eigen::MatrixXd::Zero(N, P);
    rankine_potential_[static_cast<std::size_t>(s)] = Eigen::MatrixXd::Zero(N, P);
  }
  // Up to four field points per row: p, its image above the surface (for -ln r'),
  // its mirror to starboard and the mirror's image; ln of the distance to each node
  // is computed once and shared by the two panels that end there.
  const std::size_t views = mirrored_ ? 4 : 2;
  std::array<std::vector<double>, 4> node_log;
  for (auto& v : node_log) v.resize(nodes_.size());
  // Each body panel's frame once, not per field point and view.
  std::vector<PanelFrame> frame(static_cast<std::size_t>(N));
  for (Index j = 0; j < N; ++j) {
    const auto& pe = panel_end_[static_cast<std::size_t>(j)];
    frame[static_cast<std::size_t>(j)] =
        panel_frame(nodes_[static_cast<std::size_t>(pe[0])], nodes_[static_cast<std::size_t>(pe[1])]);
  }
  for (Index i = 0; i < N; ++i) {
    const Point2& n = normal_[static_cast<std::size_t>(i)];
    const Point2& p = mid_[static_cast<std::size_t>(i)];
    const std::array<Point2, 4> x{p, Point2(p.y(), -p.z()), mirror(p), Point2(-p.y(), -p.z())};
    for (std::size_t v = 0; v < views; ++v) {
      // The surface images' distances (views 1 and 3) are |w| of the wave
      // term's arguments, whose logarithms log_minus_w_ has: the real part
      // of ln(-w) for p (m = 0) and its mirror (m = 1), the body nodes first
      // among the panel ends.
      if (v % 2 == 1) {
        const cd* lw = log_minus_w_.data() + (static_cast<std::size_t>(images) * static_cast<std::size_t>(i) + v / 2) * ends_.size();
        for (std::size_t k = 0; k < nodes_.size(); ++k) node_log[v][k] = std::isfinite(lw[k].real()) ? lw[k].real() : 0.0;
        continue;
      }
      for (std::size_t k = 0; k < nodes_.size(); ++k) {
        const double r = (x[v] - nodes_[k]).norm();
        node_log[v][k] = r > 0.0 ? std::log(r) : 0.0;
      }
    }
    for (Index j = 0; j < N; ++j) {
      const auto& pe = panel_end_[static_cast<std::size_t>(j)];
      const std::size_t ka = static_cast<std::size_t>(pe[0]), kb = static_cast<std::size_t>(pe[1]);
      const PanelFrame& f = frame[static_cast<std::size_t>(j)];
      LogPanel g[4];
      for (std::size_t v = 0; v < views; ++v) {
        g[v] = log_panel_integral(x[v], f, node_log[v][ka], node_log[v][kb], v == 0 && i == j);
      }
      // ln r - ln r' at p (image: d/dz flips) and at the mirror point (d/dy flips).
      const RankinePanel direct{g[0].value - g[1].value, g[0].d_dy - g[1].d_dy, g[0].d_dz + g[1].d_dz};
      const double dn_direct = n.y() * direct.d_dy + n.z() * direct.d_dz;
      if (!mirrored_) {
        rankine_normal_[0](i, j) = dn_direct;
        rankine_potential_[0](i, j) = direct.value;
        continue;
      }
      const RankinePanel image{g[2].value - g[3].value, g[2].d_dy - g[3].d_dy, g[2].d_dz + g[3].d_dz};
      const double dn_image = -n.y() * image.d_dy + n.z() * image.d_dz;
      rankine_normal_[0](i, j) = dn_direct + dn_image;
      rankine_normal_[1](i, j) = dn_direct - dn_image;
      rankine_potential_[0](i, j) = direct.value + image.value;
      rankine_potential_[1](i, j) = direct.value - image.value;
    }
  }
  if (options.curvature_correction) {
    // A flat panel standing for an arc of curvature kappa leaves out that arc's own
    // contribution to the normal derivative at its midpoint: d/dn ln r = kappa/2
    // along a circle, so kappa L / 2 in all. Left out, it makes midpoint collocation
    // only first order on curved contours (the discrete eigenvalue of a circle is
    // pi (1 - h/(2 pi R)) instead of pi: a33 about 0.34/N too high on a semicircle
    // of N panels). kappa L is taken as the mean turning angle at the panel ends,
    // with each piece continued beyond its ends by its mirror image through the
    // centreplane (y = 0), its image in the free surface (z = 0) or, for a loop, by
    // itself; corners (turning > corner angle) count as no curvature.
    const double corner = options.corner_angle_deg * pi / 180.0;
    auto turning = [&](const Point2& u, const Point2& v) {
      const double tau = std::atan2(u.y() * v.z() - u.z() * v.y(), u.dot(v));
      return std::abs(tau) > corner ? 0.0 : tau;
    };
    for (const PieceRange& r : ranges) {
      const auto tangent = [&](int k) -> const Point2& { return tangent_[static_cast<std::size_t>(r.first_panel + k)]; };
      const int n_p = r.panels;
      const Point2& t0 = tangent(0);
      const Point2& tn = tangent(n_p - 1);
      std::vector<double> tau(static_cast<std::size_t>(n_p) + 1);
      const Point2 before = r.start == PieceEnd::centreplane ? Point2(t0.y(), -t0.z())
                            : r.start == PieceEnd::surface   ? Point2(-t0.y(), t0.z())
                                                             : tn;
      const Point2 after = r.end == PieceEnd::centreplane ? Point2(tn.y(), -tn.z())
                           : r.end == PieceEnd::surface   ? Point2(-tn.y(), tn.z())
                                                          : t0;
      tau.front() = turning(before, t0);
      for (int k = 1; k < n_p; ++k) tau[static_cast<std::size_t>(k)] = turning(tangent(k - 1), tangent(k));
      tau.back() = turning(tn, after);
      for (int k = 0; k < n_p; ++k) {
        const Index i = r.first_panel + k;
        const double correction = 0.25 * (tau[static_cast<std::size_t>(k)] + tau[static_cast<std::size_t>(k + 1)]);
        for (int s = 0; s < images; ++s) rankine_normal_[static_cast<std::size_t>(s)](i, i) += correction;
      }
    }
  }
  double y_min = 0.0, y_max = 0.0, z_min = 0.0;
  for (const Point2& e : ends_) {
    y_min = std::min(y_min, e.y());
    y_max = std::max(y_max, e.y());
    z_min = std::min(z_min, e.z());
  }
  deepest_ = -z_min;
  reach_ = mirrored_ ? 2.0 * std::max(std::abs(y_min), std::abs(y_max)) : y_max - y_min;
  half_breadth_ = 0.5 * reach_;
}


// ---- Finite depth (finite_depth_green.hpp) ----
//
// G = G_inf(K) + ln r_b + dG. The solver keeps G_inf's panel integrals as in deep
// water, adds the bottom image's Rankine panel integrals (per depth) and dG as
// matrix products of its node factors: with dG = c + sum_m [a_m E E + b_m C C]
// cos k_m (y - eta), the mirrored problems take cos k(y - eta) +- cos k(y + eta) =
// 2 cos ky cos k eta resp. 2 sin ky sin k eta (two columns per node, E and C), the
// full one cos ky cos k eta + sin ky sin k eta (four columns). The panel integral
// of e^{k (+-zeta + i eta)} along a straight panel is exact from its end values.

namespace {

// Columns per node and problem ([0] symmetric, [1] antisymmetric; full: [0]).
struct DepthFactors {
  int per_node = 2;
  std::array<Eigen::MatrixXd, 2> dn;     // body rows x columns: d/dn at the body midpoints
  std::array<Eigen::MatrixXd, 2> value;  // all rows (body, lid) x columns
  std::array<Eigen::MatrixXd, 2> panel;  // columns x all panels
};

// int_0^L e^{alpha(s)} ds from the end values e_a, e_b and d = alpha_b - alpha_a
// (|e_a|, |e_b| <= 1: no overflow; the series where e_b - e_a would cancel).
cd panel_exponential(cd e_a, cd e_b, cd d, double L) {
  if (std::norm(d) < 1e-4) return L * e_a * (1.0 + d * (0.5 + d * (1.0 / 6.0 + d * (1.0 / 24.0 + d / 120.0))));
  return L * (e_b - e_a) / d;
}

}  // namespace

struct CloseFitDepthTerms {
  CloseFitDepthTerms(double h, double reach, double deepest) : depth(h), grid(h, reach, deepest) {}
  double depth;
  FiniteDepthGrid grid;
  // Rankine part with the bottom image ln r_b added: body rows x all panels.
  std::array<Eigen::MatrixXd, 2> normal, potential;
  // ln r_b at the lid midpoints: lid rows x all panels.
  std::array<Eigen::MatrixXd, 2> lid_potential;
  DepthFactors grid_factors;
};

namespace {

DepthFactors depth_factors(const CloseFitSection& sec, const std::vector<Point2>& ends,
                           const std::vector<std::array<int, 2>>& panel_end, const std::vector<Point2>& mid,
                           const std::vector<Point2>& normal, const std::vector<Point2>& tangent,
                           const std::vector<double>& length, std::span<const double> ks, double h) {
  const Index N = sec.body_panels(), P = N + sec.lid_panels();
  const bool mirrored = sec.mirrored();
  const int per = mirrored ? 2 : 4;
  const Index R = per * static_cast<Index>(ks.size());
  DepthFactors f;
  f.per_node = per;
  for (int c = 0; c < (mirrored ? 2 : 1); ++c) {
    f.dn[static_cast<std::size_t>(c)].resize(N, R);
    f.value[static_cast<std::size_t>(c)].resize(P, R);
    f.panel[static_cast<std::size_t>(c)].resize(R, P);
  }
  const std::size_t n_ends = ends.size();
  // e^{k (zeta + i eta)} and e^{-2kh} e^{k (-zeta + i eta)}: the bottom factor
  // e^{-2kh} inside the one exponent e^{-k (2h + zeta)} <= e^{-kh}, since apart
  // e^{-k zeta} overflows (and e^{-2kh} underflows, 0 * inf) once k |zeta| > 709.
  std::vector<cd> up(n_ends), down(n_ends);
  for (std::size_t m = 0; m < ks.size(); ++m) {
    const double k = ks[m];
    const Index base = per * static_cast<Index>(m);
    for (std::size_t e = 0; e < n_ends; ++e) {
      const double ez = std::exp(k * ends[e].z()), ed = std::exp(-k * (2.0 * h + ends[e].z()));
      const double ce = std::cos(k * ends[e].y()), se = std::sin(k * ends[e].y());
      up[e] = {ez * ce, ez * se};
      down[e] = {ed * ce, ed * se};
    }
    for (Index j = 0; j < P; ++j) {
      const auto& pe = panel_end[static_cast<std::size_t>(j)];
      const auto a = static_cast<std::size_t>(pe[0]), b = static_cast<std::size_t>(pe[1]);
      const Point2& t = tangent[static_cast<std::size_t>(j)];
      const double L = length[static_cast<std::size_t>(j)];
      const cd IE = panel_exponential(up[a], up[b], k * L * cd(t.z(), t.y()), L);
      const cd ID = panel_exponential(down[a], down[b], k * L * cd(-t.z(), t.y()), L);
      const cd IC = 0.5 * (IE + ID);
      if (mirrored) {
        f.panel[0](base, j) = IE.real();
        f.panel[0](base + 1, j) = IC.real();
        f.panel[1](base, j) = IE.imag();
        f.panel[1](base + 1, j) = IC.imag();
      } else {
        f.panel[0](base, j) = IE.real();
        f.panel[0](base + 1, j) = IE.imag();
        f.panel[0](base + 2, j) = IC.real();
        f.panel[0](base + 3, j) = IC.imag();
      }
    }
    for (Index r = 0; r < P; ++r) {
      const Point2& p = mid[static_cast<std::size_t>(r)];
      const double E = std::exp(k * p.z());
      const double Ed = std::exp(-k * (2.0 * h + p.z()));  // e^{-2kh} / E without overflow
      const double C = 0.5 * (E + Ed), S = 0.5 * (E - Ed);
      const double cy = std::cos(k * p.y()), sy = std::sin(k * p.y());
      const bool body = r < N;
      const double ny = body ? normal[static_cast<std::size_t>(r)].y() : 0.0;
      const double nz = body ? normal[static_cast<std::size_t>(r)].z() : 0.0;
      if (mirrored) {
        f.value[0](r, base) = 2.0 * E * cy;
        f.value[0](r, base + 1) = 2.0 * C * cy;
        f.value[1](r, base) = 2.0 * E * sy;
        f.value[1](r, base + 1) = 2.0 * C * sy;
        if (body) {
          f.dn[0](r, base) = 2.0 * k * E * (nz * cy - ny * sy);
          f.dn[0](r, base + 1) = 2.0 * k * (nz * S * cy - ny * C * sy);
          f.dn[1](r, base) = 2.0 * k * E * (nz * sy + ny * cy);
          f.dn[1](r, base + 1) = 2.0 * k * (nz * S * sy + ny * C * cy);
        }
      } else {
        f.value[0](r, base) = E * cy;
        f.value[0](r, base + 1) = E * sy;
        f.value[0](r, base + 2) = C * cy;
        f.value[0](r, base + 3) = C * sy;
        if (body) {
          f.dn[0](r, base) = k * E * (nz * cy - ny * sy);
          f.dn[0](r, base + 1) = k * E * (nz * sy + ny * cy);
          f.dn[0](r, base + 2) = k * (nz * S * cy - ny * C * sy);
          f.dn[0](r, base + 3) = k * (nz * S * sy + ny * C * cy);
        }
      }
    }
  }
  return f;
}

// Column weights of the nodes [first, last) of a remainder: (a, b) per node
// mirrored, (a, a, b, b) in full.
Eigen::VectorXcd column_weights(const FiniteDepthRemainder& r, std::size_t first, std::size_t last, int per) {
  Eigen::VectorXcd w(per * static_cast<Index>(last - first));
  for (std::size_t m = first; m < last; ++m) {
    const FiniteDepthNode& n = r.nodes()[m];
    const Index base = per * static_cast<Index>(m - first);
    if (per == 2) {
      w(base) = n.a;
      w(base + 1) = n.b;
    } else {
      w(base) = w(base + 1) = n.a;
      w(base + 2) = w(base + 3) = n.b;
    }
  }
  return w;
}

}  // namespace

std::shared_ptr<const CloseFitDepthTerms> CloseFitSection::depth_terms(double depth) const {
  {
    const std::lock_guard<std::mutex> lock(depth_mutex_);
    if (depth_terms_ && depth_terms_->depth == depth) return depth_terms_;
  }
  auto t = std::make_shared<CloseFitDepthTerms>(depth, reach_, deepest_);
  const Index N = n_body_, P = n_body_ + n_lid_;
  const int classes = mirrored_ ? 2 : 1;
  for (int c = 0; c < classes; ++c) {
    t->normal[static_cast<std::size_t>(c)] = rankine_normal_[static_cast<std::size_t>(c)];
    t->potential[static_cast<std::size_t>(c)] = rankine_potential_[static_cast<std::size_t>(c)];
    t->lid_potential[static_cast<std::size_t>(c)] = Eigen::MatrixXd::Zero(P - N, P);
  }
  // ln r_b = ln |p_b - q| with p_b = (y, -2h - z) the field point's image in the
  // bottom (an isometry), so the panel integral is Hess & Smith's at p_b, with
  // d/dz reversed; the mirror source at the mirrored field point, d/dy reversed.
  for (Index i = 0; i < P; ++i) {
    const Point2& p = mid_[static_cast<std::size_t>(i)];
    const Point2 pb(p.y(), -2.0 * depth - p.z()), pm(-p.y(), -2.0 * depth - p.z());
    const bool body = i < N;
    const Point2& n = normal_[static_cast<std::size_t>(i)];
    for (Index j = 0; j < P; ++j) {
      const auto& pe = panel_end_[static_cast<std::size_t>(j)];
      const Point2& a = ends_[static_cast<std::size_t>(pe[0])];
      const Point2& b = ends_[static_cast<std::size_t>(pe[1])];
      const LogPanel g = log_panel_integral(pb, a, b, std::log((pb - a).norm()), std::log((pb - b).norm()), false);
      const double dn = n.y() * g.d_dy - n.z() * g.d_dz;
      double value = g.value, value_a = g.value, dn_s = dn, dn_a = dn;
      if (mirrored_) {
        const LogPanel gm = log_panel_integral(pm, a, b, std::log((pm - a).norm()), std::log((pm - b).norm()), false);
        const double dnm = -n.y() * gm.d_dy - n.z() * gm.d_dz;
        value = g.value + gm.value;
        value_a = g.value - gm.value;
        dn_s = dn + dnm;
        dn_a = dn - dnm;
      }
      if (body) {
        t->normal[0](i, j) += dn_s;
        t->potential[0](i, j) += value;
        if (mirrored_) {
          t->normal[1](i, j) += dn_a;
          t->potential[1](i, j) += value_a;
        }
      } else {
        t->lid_potential[0](i - N, j) = value;
        if (mirrored_) t->lid_potential[1](i - N, j) = value_a;
      }
    }
  }
  t->grid_factors = depth_factors(*this, ends_, panel_end_, mid_, normal_, tangent_, length_, t->grid.wavenumbers(),
                                  depth);
  const std::lock_guard<std::mutex> lock(depth_mutex_);
  depth_terms_ = t;
  return t;
}

namespace {

// Throws for a depth the finite-depth solver cannot take.
void check_depth(const CloseFitSection& sec, double depth) {
  if (!(depth > 0.0) || std::isnan(depth))
    throw Error(fmt::format("close-fit: the water depth must be positive (got {} m)", depth));
  if (!(depth > sec.deepest()))
    throw Error(fmt::format("close-fit: the water depth {} m is not greater than the section's draft {} m "
                            "(its deepest point below the waterline)",
                            depth, sec.deepest()));
}

// Deep enough for the deep-water solver (close_fit.hpp): K h >= 150 and h >= 150
// times the section's size, where the finite-depth solution differs from the
// deep one by <= 1.5e-5 of each mode's scale.
bool deep_enough(double K, double h, const CloseFitSection& sec) {
  const double size = std::max(sec.deepest(), 2.0 * sec.half_breadth());
  return K * h >= 150.0 && h >= 150.0 * size;
}

// dG for one problem (c: 0 symmetric or full, 1 antisymmetric): adds its normal
// derivatives to the body rows of A and -i K w (ln r_b + dG) to the lid rows, and
// keeps the factors that give dG's part of the body potentials for any strengths
// (rows (panel sigma) + constant: matrix-vector products instead of a third
// matrix product).
struct RemainderPotential {
  const Eigen::MatrixXd* rows = nullptr;   // grid value factors (all rows; the body rows are used)
  const Eigen::MatrixXd* panel = nullptr;  // grid panel factors
  Eigen::VectorXd weights;                 // grid column weights (real)
  Eigen::MatrixXcd extra_rows, extra_panel;  // the extension and pole nodes, weights applied
  Eigen::RowVectorXd constant;             // c times the panel lengths (and images)
  Index body = 0;
  Eigen::VectorXcd operator()(const Eigen::Ref<const Eigen::VectorXcd>& sigma) const {
    // Real factors times complex strengths, part by part (no complex copies).
    Eigen::VectorXd re = *panel * sigma.real(), im = *panel * sigma.imag();
    re.array() *= weights.array();
    im.array() *= weights.array();
    Eigen::VectorXcd out(body);
    out.real() = rows->topRows(body) * re;
    out.imag() = rows->topRows(body) * im;
    if (extra_rows.cols() > 0) out += extra_rows * (extra_panel * sigma);
    const cd c(constant * sigma.real(), constant * sigma.imag());
    out.array() += c;
    return out;
  }
};

RemainderPotential add_remainder(const CloseFitSection& sec, const CloseFitDepthTerms& depth,
                                 const FiniteDepthRemainder& rem, const DepthFactors& extra, int c, double K,
                                 const std::vector<double>& lid_weight, const std::vector<double>& length,
                                 SplitMatrix& A) {
  const Index N = sec.body_panels(), P = N + sec.lid_panels(), nl = P - N;
  const auto cc = static_cast<std::size_t>(c);
  const DepthFactors& F = depth.grid_factors;
  const int per = F.per_node;
  const std::size_t G = rem.grid_nodes(), all = rem.nodes().size();
  RemainderPotential out;
  out.weights = column_weights(rem, 0, G, per).real();
  const Eigen::VectorXcd wx = column_weights(rem, G, all, per);
  out.rows = &F.value[cc];
  out.panel = &F.panel[cc];
  out.body = N;
  // d/dn: (dn W) panel, W the diagonal of weights, into the body rows' real part.
  const Eigen::MatrixXd weighted_panel = out.weights.asDiagonal() * F.panel[cc];
  Eigen::MatrixXd dn(N, P);
  dn.noalias() = F.dn[cc] * weighted_panel;
  A.re.topRows(N) += dn;
  const bool has_extra = all > G;
  if (has_extra) {
    const Eigen::MatrixXcd panel = extra.panel[cc].cast<cd>();
    const Eigen::MatrixXcd dn_extra = (extra.dn[cc].cast<cd>() * wx.asDiagonal()) * panel;
    A.re.topRows(N) += dn_extra.real();
    A.im.topRows(N) += dn_extra.imag();
    out.extra_rows = extra.value[cc].topRows(N).cast<cd>() * wx.asDiagonal();
    out.extra_panel = panel;
  }
  // The constant c of dG: with the image source, 2c per unit length (symmetric),
  // 0 (antisymmetric), c (full).
  const double image_factor = sec.mirrored() ? (c == 0 ? 2.0 : 0.0) : 1.0;
  out.constant.resize(P);
  for (Index j = 0; j < P; ++j) out.constant(j) = image_factor * rem.constant() * length[static_cast<std::size_t>(j)];
  if (nl > 0) {
    Eigen::MatrixXd lid_grid(nl, P);
    lid_grid.noalias() = F.value[cc].bottomRows(nl) * weighted_panel;
    Eigen::MatrixXcd lid = lid_grid.cast<cd>();
    if (has_extra) lid += (extra.value[cc].bottomRows(nl).cast<cd>() * wx.asDiagonal()) * extra.panel[cc].cast<cd>();
    lid += depth.lid_potential[cc].cast<cd>();
    lid.rowwise() += out.constant.cast<cd>();
    for (Index i = 0; i < nl; ++i) {
      const cd factor(0.0, -K * lid_weight[static_cast<std::size_t>(i)]);
      for (Index j = 0; j < P; ++j) {
        const cd term = factor * lid(i, j);
        A.re(N + i, j) += term.real();
        A.im(N + i, j) += term.imag();
      }
    }
  }
  return out;
}

}  // namespace

void CloseFitOptions::validate() const {
  auto fail = [](const char* field, std::string constraint) {
    throw OptionError("CloseFitOptions", field, std::move(constraint));
  };
  if (panels < 2 || panels > 1000) fail("panels", fmt::format("expected 2 to 1000 panels on the half section, got {}", panels));
  if (!(panels_per_wavelength == 0.0 || (panels_per_wavelength >= 10.0 && panels_per_wavelength <= 1000.0)))
    fail("panels_per_wavelength",
         fmt::format("expected 0 (N fixed) or 10 to 1000 panels per wavelength, got {}", panels_per_wavelength));
  if (max_panels < 2 || max_panels > 1000)
    fail("max_panels", fmt::format("expected 2 to 1000 panels on the half section, got {}", max_panels));
  if (lid_panels < -1 || lid_panels > 1000)
    fail("lid_panels", fmt::format("expected 0 to 1000 panels on the half lid, or -1 for max(3, N/8), got {}", lid_panels));
  // At 0 every vertex would count as a corner (no curvature correction
  // anywhere), at 180 none would (the correction across real corners).
  if (!(corner_angle_deg > 0.0 && corner_angle_deg < 180.0))
    fail("corner_angle_deg", fmt::format("expected an angle between 0 and 180 deg (exclusive), got {}", corner_angle_deg));
}

CloseFit::CloseFit(CloseFitOptions options) : options_(options) { options_.validate(); }

NumericSettings CloseFit::settings() const {
  return {{"panels", options_.panels},
          {"panels_per_wavelength", options_.panels_per_wavelength},
          {"max_panels", std::max(options_.panels, options_.max_panels)},
          {"lid_panels", options_.lid_panels_used()},
          {"irregular_frequency_lid", options_.suppress_irregular_frequencies},
          {"corner_angle_deg", options_.corner_angle_deg},
          {"curvature_correction", options_.curvature_correction},
          {"use_symmetry", options_.use_symmetry}};
}

// Panels per wavelength. Constant-strength panels of length h misstate the
// coefficients by about C (k h)^2 (on the semicircle in heave C = 0.75 of b33 and
// much less of a33, with N from 16 to 128 and KR from 0.5 to 3: the error is a
// function of k h alone, so a fixed N that is fine at low frequency is not at
// high), and the damping of a box falls below zero at high frequency for the
// same reason. So the hull panels are kept shorter than lambda / n (n =
// panels_per_wavelength, lambda = 2 pi / k): N grows with k from `panels`, in
// steps of 2^(1/4) so that a run makes a few panellings only, each made once and
// kept. The corner clustering keeps its shape as N grows, so the longest panel
// shrinks as 1 / N.
int CloseFitSection::panels_needed(double wavenumber, double panels_per_wavelength) const {
  const double n = panels_ * longest_panel_ * wavenumber * panels_per_wavelength / (2.0 * pi);
  if (!(n > panels_)) return panels_;
  return n > 1e6 ? 1000000 : static_cast<int>(std::ceil(n));
}

std::shared_ptr<const CloseFitSection> CloseFitSection::refined(int panels) const {
  std::lock_guard<std::mutex> lock(refined_mutex_);
  if (panels <= panels_) return nullptr;
  auto& slot = refined_[panels];
  if (!slot) {
    CloseFitOptions o = options_;
    o.panels = panels;
    slot = std::make_shared<const CloseFitSection>(*source_, o);
  }
  return slot;
}

std::shared_ptr<const CloseFitSection> CloseFit::prepare(const Section& section) const {
  return std::make_shared<const CloseFitSection>(section, options_);
}

namespace {
class PanelledSection final : public PreparedSection {
 public:
  PanelledSection(const CloseFit& model, std::shared_ptr<const CloseFitSection> panels)
      : model_(model), panels_(std::move(panels)) {}
  std::unique_ptr<SectionSolution> solve(double omega, const Environment& env) const override {
    return model_.solve(panels_, omega, env);
  }

 private:
  const CloseFit& model_;
  std::shared_ptr<const CloseFitSection> panels_;
};
}  // namespace

std::unique_ptr<PreparedSection> CloseFit::prepare_section(const Section& section) const {
  return std::make_unique<PanelledSection>(*this, prepare(section));
}

std::unique_ptr<SectionSolution> CloseFit::solve(const Section& section, double omega, const Environment& env) const {
  return solve(prepare(section), omega, env);
}

SectionCoefficients CloseFit::infinite_frequency(const Section& section, const Environment& env) const {
  return infinite_frequency(*prepare(section), env);
}

namespace {

// a_ij - i b_ij / omega = -rho int phi_j n_i ds (pressure -rho i omega Phi of
// Phi = i omega xi_j phi_j, force -int p n), over the whole contour. Mirrored: the
// port side's sum doubled for the pairs of equal parity; the parity-mixing pairs
// (heave with sway or roll) vanish on the whole contour.
void pressure_coefficients(const CloseFitSection& sec, const Eigen::MatrixX3cd& phi, double rho, double omega,
                           Eigen::Matrix3d& a, Eigen::Matrix3d& b) {
  const Eigen::Index N = sec.body_panels();
  const Eigen::Map<const Eigen::VectorXd> L(sec.lengths().data(), N);
  const double factor = sec.mirrored() ? 2.0 : 1.0;
  for (Eigen::Index i = 0; i < 3; ++i) {
    const Eigen::ArrayXcd weight = (sec.mode_normals().col(i).array() * L.array()).cast<cd>();
    for (Eigen::Index j = 0; j < 3; ++j) {
      if (sec.mirrored() && (i == 1) != (j == 1)) {
        a(i, j) = b(i, j) = 0.0;
        continue;
      }
      const cd q = factor * (phi.col(j).array() * weight).sum();
      a(i, j) = -rho * q.real();
      b(i, j) = std::isfinite(omega) ? rho * omega * q.imag() : 0.0;
    }
  }
}

// The damping matrix as radiated energy requires it. Exactly, b_ij = s Re(A_i
// conj A_j + A'_i conj A'_j) with the far-field amplitudes A, A' (s = rho omega^2
// C_g / g; CloseFitSolution::far_field_amplitude): positive semi-definite, so no
// combination of motions (roll about G, a strip sum) has negative damping. The
// pressure integral is the more accurate of the two (by 2-3x on the semicircle)
// but only nearly so: where a combination's damping has a zero, as roll about G
// of a box at the frequency its radiated waves cancel (the North Sea barge at
// 1.51-1.54 rad/s), its b22 b44 - b24^2 < 0 by 1e-3 of b22 b44 gave -1.6e-3 of the
// peak B44 and did not shrink with N (-2.9e-3 at 128 panels). So the pressure
// integral's diagonal is kept and the couplings are set from the far field's
// correlation:
// b_ij = sqrt(b_ii b_jj) F_ij / sqrt(F_ii F_jj), F the far field's Re(A A^H + A' A'^H);
// D^(1/2) C D^(1/2) with C a correlation matrix is positive semi-definite.
void make_damping_positive(Eigen::Matrix3d& b, const std::array<cd, 3>& A, const std::array<cd, 3>& A_starboard) {
  Eigen::Matrix3d F;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      F(i, j) = (A[static_cast<std::size_t>(i)] * std::conj(A[static_cast<std::size_t>(j)]) +
                 A_starboard[static_cast<std::size_t>(i)] * std::conj(A_starboard[static_cast<std::size_t>(j)]))
                    .real();
  // A negative diagonal is left as it is (the sign of a discretisation that
  // does not resolve the mode, which its users check for); its couplings are 0.
  std::array<double, 3> d{};
  for (int i = 0; i < 3; ++i) d[static_cast<std::size_t>(i)] = std::max(b(i, i), 0.0);
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      if (i == j) continue;
      const double f = F(i, i) * F(j, j);
      b(i, j) = f > 0.0 ? std::sqrt(d[static_cast<std::size_t>(i)] * d[static_cast<std::size_t>(j)]) * F(i, j) / std::sqrt(f) : 0.0;
    }
  }
}

SectionCoefficients coefficients_from(double omega, const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  SectionCoefficients c;
  c.omega = omega;
  c.a22 = a(0, 0), c.b22 = b(0, 0);
  c.a33 = a(1, 1), c.b33 = b(1, 1);
  c.a44 = a(2, 2), c.b44 = b(2, 2);
  c.a24 = a(0, 2), c.b24 = b(0, 2);
  c.a23 = a(0, 1), c.b23 = b(0, 1);
  c.a34 = a(1, 2), c.b34 = b(1, 2);
  return c;
}

}  // namespace

SectionCoefficients CloseFit::infinite_frequency(const CloseFitSection& sec, const Environment& env) const {
  // K -> inf: G = ln r - ln r' (phi = 0 on the free surface), real; no lid needed
  // (the interior problem with phi = 0 on the waterplane has no eigenvalues).
  // Finite depth: K -> inf in G = G_inf + ln r_b + dG, i.e. ln r - ln r' + ln r_b
  // + dG(K = inf) (finite_depth_green.hpp), phi = 0 on z = 0 and d phi/dz = 0 on
  // the bottom.
  const Index N = sec.n_body_;
  const int classes = sec.mirrored_ ? 2 : 1;
  std::array<Eigen::MatrixXd, 2> A, pot;
  for (int c = 0; c < classes; ++c) {
    A[static_cast<std::size_t>(c)] = sec.rankine_normal_[static_cast<std::size_t>(c)].leftCols(N);
    pot[static_cast<std::size_t>(c)] = sec.rankine_potential_[static_cast<std::size_t>(c)].leftCols(N);
  }
  if (!env.deep_water()) check_depth(sec, env.depth);
  if (!env.deep_water() && !deep_enough(std::numeric_limits<double>::infinity(), env.depth, sec)) {
    const auto depth = sec.depth_terms(env.depth);
    const FiniteDepthRemainder rem(std::numeric_limits<double>::infinity(), depth->grid);
    const DepthFactors& F = depth->grid_factors;
    const Eigen::VectorXd w = column_weights(rem, 0, rem.grid_nodes(), F.per_node).real();
    for (int c = 0; c < classes; ++c) {
      const auto cc = static_cast<std::size_t>(c);
      const Eigen::MatrixXd panel = F.panel[cc].leftCols(N);
      A[cc] = depth->normal[cc].leftCols(N) + (F.dn[cc] * w.asDiagonal()) * panel;
      pot[cc] = depth->potential[cc].leftCols(N) + (F.value[cc].topRows(N) * w.asDiagonal()) * panel;
      const double image_factor = sec.mirrored_ ? (c == 0 ? 2.0 : 0.0) : 1.0;
      for (Index j = 0; j < N; ++j) pot[cc].col(j).array() += image_factor * rem.constant() * sec.length_[static_cast<std::size_t>(j)];
    }
  }
  Eigen::MatrixX3d phi(N, 3);
  if (sec.mirrored_) {
    const Eigen::VectorXd sigma3 = Eigen::PartialPivLU<Eigen::MatrixXd>(A[0]).solve(sec.mode_normal_.col(1));
    Eigen::MatrixXd rhs(N, 2);
    rhs << sec.mode_normal_.col(0), sec.mode_normal_.col(2);
    const Eigen::MatrixXd sigma24 = Eigen::PartialPivLU<Eigen::MatrixXd>(A[1]).solve(rhs);
    phi.col(1) = pot[0] * sigma3;
    const Eigen::MatrixXd phi24 = pot[1] * sigma24;
    phi.col(0) = phi24.col(0);
    phi.col(2) = phi24.col(1);
  } else {
    phi = pot[0] * Eigen::PartialPivLU<Eigen::MatrixXd>(A[0]).solve(sec.mode_normal_);
  }
  Eigen::Matrix3d a, b;
  const double inf = std::numeric_limits<double>::infinity();
  pressure_coefficients(sec, phi.cast<cd>(), env.rho, inf, a, b);
  return coefficients_from(inf, a, Eigen::Matrix3d::Zero());
}

std::unique_ptr<CloseFitSolution> CloseFit::solve(std::shared_ptr<const CloseFitSection> panels, double omega,
                                                  const Environment& env) const {
  if (!(omega > 0.0) || !std::isfinite(omega)) {
    throw Error("close-fit: the frequency must be positive and finite (got " + std::to_string(omega) + " rad/s)");
  }
  const double ppw = options_.panels_per_wavelength;
  if (!(ppw > 0.0)) return solve_panelled(std::move(panels), omega, env);
  if (!env.deep_water()) check_depth(*panels, env.depth);
  const PanelLevel level = panel_level(*panels, omega, env);
  std::unique_ptr<CloseFitSolution> sol = solve_panelled(
      level.used > panels->panels_per_half() ? panels->refined(level.used) : std::move(panels), omega, env);
  sol->panels_needed_ = level.needed;
  sol->under_resolved_ = level.under_resolved();
  sol->panels_per_wavelength_ = ppw;
  return sol;
}

CloseFit::PanelLevel CloseFit::panel_level(const CloseFitSection& panels, double omega, const Environment& env) const {
  const int base = panels.panels_per_half();
  const double ppw = options_.panels_per_wavelength;
  if (!(ppw > 0.0)) return {base, base};
  // The levels: panels 2^(j/4), j = 1, 2, ..., the first at or above the need,
  // but not above the cap.
  const int needed = panels.panels_needed(wavenumber(omega, env), ppw);
  const int cap = std::max(base, options_.max_panels);
  int level = base;
  for (int j = 1; level < needed && level < cap; ++j)
    level = std::min(cap, static_cast<int>(std::ceil(base * std::exp2(0.25 * j) - 1e-9)));
  return {level, needed};
}

std::unique_ptr<CloseFitSolution> CloseFit::solve_panelled(std::shared_ptr<const CloseFitSection> panels, double omega,
                                                           const Environment& env) const {
  const CloseFitSection& sec = *panels;
  const double K = omega * omega / env.g;
  if (!env.deep_water()) check_depth(sec, env.depth);
  const bool finite = !env.deep_water() && !deep_enough(K, env.depth, sec);
  std::shared_ptr<const CloseFitDepthTerms> depth;
  if (finite) depth = sec.depth_terms(env.depth);
  const double log_K = std::log(K);
  const double inv_K = 1.0 / K;
  const Index N = sec.n_body_, P = sec.n_body_ + sec.n_lid_;
  const bool mirrored = sec.mirrored_;
  const int images = mirrored ? 2 : 1;

  // Influence matrices. Rows: the N body midpoints (normal velocity), then the lid
  // midpoints (the damped lid condition, close_fit.hpp). Columns: body then lid
  // panels. Mirrored, each panel has a mirror twin of equal (symmetric problem,
  // A_s) or opposite (antisymmetric, A_a) strength; otherwise A_s is the one
  // matrix of the full contour. Started from the frequency-independent Rankine
  // part; the wave part is added.
  SplitMatrix A_s{Eigen::MatrixXd(P, P), Eigen::MatrixXd(P, P)}, A_a;
  // (In finite depth with the bottom image's Rankine part added.)
  const std::array<Eigen::MatrixXd, 2>& rankine_normal = finite ? depth->normal : sec.rankine_normal_;
  const std::array<Eigen::MatrixXd, 2>& rankine_potential = finite ? depth->potential : sec.rankine_potential_;
  A_s.re.topRows(N) = rankine_normal[0];
  A_s.re.bottomRows(P - N).setZero();
  A_s.im.setZero();
  Eigen::MatrixXcd pot_s = rankine_potential[0].cast<cd>(), pot_a;
  if (mirrored) {
    A_a.re.resize(P, P);
    A_a.im.resize(P, P);
    A_a.re.topRows(N) = rankine_normal[1];
    A_a.re.bottomRows(P - N).setZero();
    A_a.im.setZero();
    pot_a = rankine_potential[1].cast<cd>();
  }
  const std::size_t n_ends = sec.ends_.size();
  // The panel ends' factors of e^v (wave_arguments) and coordinates, parts apart.
  // (As std::complex copied inside the loop, GCC went through a stack slot, two
  // 8-byte stores read back by one 16-byte load, which stalls the store
  // forwarding: a tenth of the solve.)
  std::vector<double> end_factor_re(n_ends), end_factor_im(n_ends);
  // Per field point f, both images' panel ends side by side, per_row arguments;
  // the field points in blocks of about batch_points arguments, each block's in one
  // batch (which sorts them by the work each needs; a block, not all rows, so that
  // its arrays stay in the core's cache at a few hundred panels too).
  constexpr std::size_t batch_points = 4096;
  const std::size_t per_row = static_cast<std::size_t>(images) * n_ends;
  const Index block_rows = std::max<Index>(1, static_cast<Index>(batch_points / per_row));
  const std::size_t n_args = static_cast<std::size_t>(std::min(block_rows, P)) * per_row;
  // (Per thread and kept from solve to solve: zeroing 5 x 16 bytes per argument
  // afresh cost 3% of a solve.)
  thread_local std::vector<cd> v, exp_v, log_minus_v, h, phi;
  for (std::vector<cd>* x : {&v, &exp_v, &log_minus_v, &h, &phi}) x->resize(n_args);
  std::vector<double> end_y(n_ends), end_z(n_ends);
  for (std::size_t e = 0; e < n_ends; ++e) {
    const cd factor = std::exp(K * cd(sec.ends_[e].z(), -sec.ends_[e].y()));
    end_factor_re[e] = factor.real();
    end_factor_im[e] = factor.imag();
    end_y[e] = sec.ends_[e].y();
    end_z[e] = sec.ends_[e].z();
  }
  // A body row's wave part (8 per panel, BodyRowWave), before it goes into the
  // column-major matrices; the panels' tangents, parts apart.
  std::vector<double> row(8 * static_cast<std::size_t>(P)), tangent_y(static_cast<std::size_t>(P)),
      tangent_z(static_cast<std::size_t>(P));
  for (Index j = 0; j < P; ++j) {
    tangent_y[static_cast<std::size_t>(j)] = sec.tangent_[static_cast<std::size_t>(j)].y();
    tangent_z[static_cast<std::size_t>(j)] = sec.tangent_[static_cast<std::size_t>(j)].z();
  }
  const auto buffer = [&](int k) { return row.data() + static_cast<std::size_t>(k) * static_cast<std::size_t>(P); };
  // (f0: the block's first row)
  const auto parts = [&](const std::vector<cd>& x, Index f, Index f0, int m) {
    return reinterpret_cast<const double*>(x.data() + static_cast<std::size_t>(f - f0) * per_row +
                                           static_cast<std::size_t>(m) * n_ends);
  };
  const BodyRowWave row_wave_template{{nullptr, nullptr}, {nullptr, nullptr}, {nullptr, nullptr},
                                      tangent_y.data(), tangent_z.data(), 0.0, 0.0, inv_K,
                                      buffer(0), buffer(1), buffer(2), buffer(3),
                                      buffer(4), buffer(5), buffer(6), buffer(7)};
  for (Index f0 = 0; f0 < P; f0 += block_rows) {
    const Index f1 = std::min(P, f0 + block_rows);
    std::size_t zero_arguments = 0;  // of the block's v
    for (Index f = f0; f < f1; ++f) {
      const Point2& p = sec.mid_[static_cast<std::size_t>(f)];
      // (log_minus_w_ holds both images of f one after the other, as v does.)
      const std::size_t row_base = static_cast<std::size_t>(f - f0) * per_row;
      const cd* log_minus_w = sec.log_minus_w_.data() + static_cast<std::size_t>(f) * per_row;
      // (The mirror's factor e^{K (z - i y)} is the conjugate of the point's:
      // cos and sin of -K y are those of K y, the sine negated.)
      const cd field_factor = std::exp(K * cd(p.z(), p.y()));
      for (int m = 0; m < images; ++m) {
        const Point2 pm = m == 0 ? p : mirror(p);
        const std::size_t at = row_base + static_cast<std::size_t>(m) * n_ends;
        const WaveArguments args{pm, m == 0 ? field_factor : std::conj(field_factor), K, log_K};
        zero_arguments += wave_arguments(args, end_y.data(), end_z.data(), end_factor_re.data(),
                                         end_factor_im.data(), log_minus_w + static_cast<std::size_t>(m) * n_ends,
                                         n_ends, v.data() + at, exp_v.data() + at, log_minus_v.data() + at);
      }
    }
    const std::size_t count = static_cast<std::size_t>(f1 - f0) * per_row;
    // H and Phi = H + ln(-v) (green_function.hpp).
    continued_scaled_exponential_integral_e1(std::span<const cd>(v.data(), count),
                                             std::span<const cd>(exp_v.data(), count),
                                             std::span<const cd>(log_minus_v.data(), count),
                                             std::span<cd>(h.data(), count), std::span<cd>(phi.data(), count));
    // v = 0 (a field point on a panel end of the waterplane) never occurs for
    // midpoints, but is taken care of.
    for (std::size_t i = 0; zero_arguments > 0 && i < count; ++i) {
      if (v[i] != cd(0.0, 0.0)) continue;
      const WaveEndpoint end = wave_endpoint(v[i], exp_v[i]);
      h[i] = end.h;
      exp_v[i] = end.exp_v;
      phi[i] = end.phi;
    }
    for (Index f = f0; f < f1; ++f) {
      const Point2& n = sec.normal_[static_cast<std::size_t>(f)];
      const bool body = f < N;
      const double w = body ? 0.0 : sec.lid_weight_[static_cast<std::size_t>(f - N)];
      if (body) {
        BodyRowWave row_wave = row_wave_template;
        for (int m = 0; m < 2; ++m) {
          const int image = std::min(m, images - 1);
          row_wave.h[m] = parts(h, f, f0, image);
          row_wave.exp_v[m] = parts(exp_v, f, f0, image);
          row_wave.phi[m] = parts(phi, f, f0, image);
        }
        row_wave.normal_y = n.y();
        row_wave.normal_z = n.z();
        for (const std::array<int, 2>& run : sec.panel_runs_) {
          const auto j0 = static_cast<std::size_t>(run[0]);
          const auto& pe = sec.panel_end_[j0];
          const auto a = static_cast<std::size_t>(pe[0]), b = static_cast<std::size_t>(pe[1]);
          const auto run_panels = static_cast<std::size_t>(run[1]);
          if (mirrored)
            body_row_wave_mirrored(row_wave, j0, a, b, run_panels);
          else
            body_row_wave_full(row_wave, j0, a, b, run_panels);
        }
        for (Index j = 0; j < P; ++j) {
          A_s.re(f, j) += row_wave.dn_s_re[j];
          A_s.im(f, j) += row_wave.dn_s_im[j];
          pot_s(f, j) += cd(row_wave.value_s_re[j], row_wave.value_s_im[j]);
        }
        if (mirrored) {
          for (Index j = 0; j < P; ++j) {
            A_a.re(f, j) += row_wave.dn_a_re[j];
            A_a.im(f, j) += row_wave.dn_a_im[j];
            pot_a(f, j) += cd(row_wave.value_a_re[j], row_wave.value_a_im[j]);
          }
        }
        continue;
      }
      // (d/dz - K (1 + i w)) phi = 0. Body sources satisfy the free-surface
      // condition there exactly (and have no Rankine part on z = 0), so only
      // -i K w G is left of them; lid sources add their own jump.
      for (Index j = 0; j < P; ++j) {
        const auto& pe = sec.panel_end_[static_cast<std::size_t>(j)];
        const auto ia = static_cast<std::size_t>(pe[0]), ib = static_cast<std::size_t>(pe[1]);
        cd lid[2];
        for (std::size_t m = 0; m < static_cast<std::size_t>(images); ++m) {
          const std::size_t a = static_cast<std::size_t>(f - f0) * per_row + m * n_ends + ia;
          const std::size_t b = static_cast<std::size_t>(f - f0) * per_row + m * n_ends + ib;
          const GreenValue g = wave_panel_integral(WaveEndpoint{phi[a], h[a], exp_v[a]}, WaveEndpoint{phi[b], h[b], exp_v[b]},
                                                   sec.tangent_[static_cast<std::size_t>(j)], K);
          lid[m] = j < N ? cd(0.0, -K * w) * g.value : g.d_dz - cd(K, K * w) * g.value;
        }
        const cd sym = mirrored ? lid[0] + lid[1] : lid[0];
        A_s.re(f, j) += sym.real();
        A_s.im(f, j) += sym.imag();
        if (mirrored) {
          const cd anti = lid[0] - lid[1];
          A_a.re(f, j) += anti.real();
          A_a.im(f, j) += anti.imag();
        }
      }
    }
  }

  // Finite depth: the remainder dG (finite_depth_green.hpp) and the bottom image at
  // the lid rows.
  std::array<RemainderPotential, 2> remainder_potential;
  std::optional<FiniteDepthRemainder> remainder;
  if (finite) {
    remainder.emplace(K, depth->grid);
    std::vector<double> extra_k;
    for (std::size_t m = remainder->grid_nodes(); m < remainder->nodes().size(); ++m)
      extra_k.push_back(remainder->nodes()[m].k);
    const DepthFactors extra = depth_factors(sec, sec.ends_, sec.panel_end_, sec.mid_, sec.normal_, sec.tangent_,
                                             sec.length_, extra_k, env.depth);
    remainder_potential[0] = add_remainder(sec, *depth, *remainder, extra, 0, K, sec.lid_weight_, sec.length_, A_s);
    if (mirrored)
      remainder_potential[1] = add_remainder(sec, *depth, *remainder, extra, 1, K, sec.lid_weight_, sec.length_, A_a);
  }

  // Source strengths per mode (columns sway, heave, roll).
  Eigen::MatrixXcd sigma = Eigen::MatrixXcd::Zero(P, 3);
  auto sol = std::unique_ptr<CloseFitSolution>(new CloseFitSolution());
  sol->potential_.resize(N, 3);
  // The right-hand sides (the modes' normal velocities), parts apart; the
  // solutions in their place.
  auto normal_velocities = [&](std::initializer_list<Index> modes) {
    std::array<Eigen::MatrixXd, 2> rhs{Eigen::MatrixXd::Zero(P, static_cast<Index>(modes.size())),
                                       Eigen::MatrixXd::Zero(P, static_cast<Index>(modes.size()))};
    Index c = 0;
    for (Index mode : modes) rhs[0].col(c++).head(N) = sec.mode_normal_.col(mode);
    return rhs;
  };
  auto strengths = [&](const std::array<Eigen::MatrixXd, 2>& x, Index c) {
    Eigen::VectorXcd out(P);
    out.real() = x[0].col(c);
    out.imag() = x[1].col(c);
    return out;
  };
  if (mirrored) {
    std::array<Eigen::MatrixXd, 2> rhs_s = normal_velocities({section_mode::heave});
    std::array<Eigen::MatrixXd, 2> rhs_a = normal_velocities({section_mode::sway, section_mode::roll});
    solve_in_place(A_s, rhs_s[0], rhs_s[1]);
    solve_in_place(A_a, rhs_a[0], rhs_a[1]);
    sigma.col(section_mode::sway) = strengths(rhs_a, 0);
    sigma.col(section_mode::heave) = strengths(rhs_s, 0);
    sigma.col(section_mode::roll) = strengths(rhs_a, 1);
    sol->potential_.col(0) = pot_a * sigma.col(0);
    sol->potential_.col(1) = pot_s * sigma.col(1);
    sol->potential_.col(2) = pot_a * sigma.col(2);
    if (finite) {
      sol->potential_.col(0) += remainder_potential[1](sigma.col(0));
      sol->potential_.col(1) += remainder_potential[0](sigma.col(1));
      sol->potential_.col(2) += remainder_potential[1](sigma.col(2));
    }
  } else {
    std::array<Eigen::MatrixXd, 2> rhs = normal_velocities({section_mode::sway, section_mode::heave, section_mode::roll});
    solve_in_place(A_s, rhs[0], rhs[1]);
    for (Index k = 0; k < 3; ++k) sigma.col(k) = strengths(rhs, k);
    sol->potential_ = pot_s * sigma;
    if (finite) {
      for (Index k = 0; k < 3; ++k) sol->potential_.col(k) += remainder_potential[0](sigma.col(k));
    }
  }
  sol->section_ = std::move(panels);
  sol->rho_ = env.rho;
  sol->g_ = env.g;
  sol->depth_ = finite ? env.depth : std::numeric_limits<double>::infinity();
  pressure_coefficients(sec, sol->potential_, env.rho, omega, sol->added_mass_, sol->damping_);
  sol->coefficients_ = coefficients_from(omega, sol->added_mass_, sol->damping_);

  // Far field: G -> 2 pi i e^{K(z + zeta)} e^{-/+ iK(y - eta)} for y -> +/- inf, so
  // A = 2 pi i int sigma e^{K(zeta + i eta)} ds and A' = 2 pi i int sigma
  // e^{K(zeta - i eta)} ds over all sources, mirrors included. Finite depth:
  // G -> i gamma_0 C0(z) C0(zeta) e^{-/+ i k0 (y - eta)} (finite_depth_green.hpp),
  // C0(z) = f(z) (1 + e^{-2 k0 h}) / 2 with f = cosh k0(z + h) / cosh k0 h, so
  // A = i gamma_0 (1 + e^{-2 k0 h}) / 2 int sigma C0(zeta) e^{+/- i k0 eta} ds, with
  // C0 = (e^{k0 zeta} + e^{-2 k0 h} e^{-k0 zeta}) / 2.
  const double k_far = finite ? remainder->propagating_wavenumber() : K;
  const double e2_far = finite ? std::exp(-2.0 * k_far * env.depth) : 0.0;
  const cd far_factor = finite ? cd(0.0, remainder->far_field_coefficient() * (1.0 + e2_far) / 4.0) : cd(0.0, 2.0 * pi);
  std::array<cd, 3> amp{}, amp_starboard{};
  for (Index j = 0; j < P; ++j) {
    const auto& pe = sec.panel_end_[static_cast<std::size_t>(j)];
    const Point2& a = sec.ends_[static_cast<std::size_t>(pe[0])];
    const Point2& b = sec.ends_[static_cast<std::size_t>(pe[1])];
    const double Lj = sec.length_[static_cast<std::size_t>(j)];
    cd plus, minus;
    if (!finite) {
      // Deep water: e^{K (zeta - i eta)} at the panel ends are the wave term's end
      // factors, e^{K (zeta + i eta)} their conjugates; the panel integrals from
      // them (panel_exponential) need no exponential of their own.
      const auto ia = static_cast<std::size_t>(pe[0]), ib = static_cast<std::size_t>(pe[1]);
      const cd fa(end_factor_re[ia], end_factor_im[ia]), fb(end_factor_re[ib], end_factor_im[ib]);
      const Point2& t = sec.tangent_[static_cast<std::size_t>(j)];
      plus = panel_exponential(std::conj(fa), std::conj(fb), K * Lj * cd(t.z(), t.y()), Lj);
      minus = panel_exponential(fa, fb, K * Lj * cd(t.z(), -t.y()), Lj);
    } else {
      plus = segment_exponential_integral(k_far * cd(a.z(), a.y()), k_far * cd(b.z(), b.y()), Lj);
      minus = segment_exponential_integral(k_far * cd(a.z(), -a.y()), k_far * cd(b.z(), -b.y()), Lj);
      // e^{-2 k0 h} e^{-k0 zeta} as one exponent (it cannot overflow; apart it can).
      const double shift = -2.0 * k_far * env.depth;
      plus += segment_exponential_integral(cd(shift - k_far * a.z(), k_far * a.y()),
                                           cd(shift - k_far * b.z(), k_far * b.y()), Lj);
      minus += segment_exponential_integral(cd(shift - k_far * a.z(), -k_far * a.y()),
                                            cd(shift - k_far * b.z(), -k_far * b.y()), Lj);
    }
    if (mirrored) {
      // The mirror source (at -eta) has strength -sigma (sway, roll) resp. sigma
      // (heave); towards -inf the amplitudes are -A resp. A (set below).
      const cd odd = plus - minus, even = plus + minus;
      amp[0] += sigma(j, 0) * odd;
      amp[1] += sigma(j, 1) * even;
      amp[2] += sigma(j, 2) * odd;
    } else {
      for (Index k = 0; k < 3; ++k) {
        amp[static_cast<std::size_t>(k)] += sigma(j, k) * plus;
        amp_starboard[static_cast<std::size_t>(k)] += sigma(j, k) * minus;
      }
    }
  }
  if (mirrored) amp_starboard = {-amp[0], amp[1], -amp[2]};
  for (std::size_t k = 0; k < 3; ++k) {
    amp[k] *= far_factor;
    amp_starboard[k] *= far_factor;
  }
  sol->far_field_ = amp;
  sol->far_field_starboard_ = amp_starboard;
  sol->pressure_damping_ = sol->damping_;
  make_damping_positive(sol->damping_, amp, amp_starboard);
  sol->coefficients_ = coefficients_from(omega, sol->added_mass_, sol->damping_);
  return sol;
}

std::vector<std::string> CloseFitSolution::warnings() const {
  std::vector<std::string> out;
  if (under_resolved_)
    out.push_back(fmt::format(
        "close-fit: section under-resolved at omega = {:.6g} rad/s: {} panels on the half section (the cap, "
        "analysis.numerics.max_panels) where {} would keep every panel below 1/{:g} of the wavelength; the "
        "high-frequency coefficients are less accurate there",
        coefficients_.omega, section_->panels_per_half(), panels_needed_, panels_per_wavelength_));
  if (section_->symmetric_section_) return out;
  out.push_back("close-fit: the section is not mirror-symmetric; solved in full, its heave couples with sway and roll "
          "(a23, b23, a34, b34 in the section coefficients; strip theory integrates them without STF speed "
          "corrections, which assume symmetric sections)");
  return out;
}

SectionWaveForce CloseFitSolution::wave_force(double heading_rad) const {
  return wave_force_at_speed(heading_rad, coefficients_.omega);
}

SectionWaveForce CloseFitSolution::wave_force_at_speed(double heading_rad, double wave_frequency) const {
  // Incident wave zeta = e^{-i k_y y} at x = 0 (k_y = k sin beta), potential
  // Phi0 = (i g / omega) e^{k z} e^{-i k_y y}, pressure rho g e^{k z} e^{-i k_y y}.
  //  Froude-Krylov: F_j = -int p n_j ds.
  //  Diffraction (Salvesen, Tuck & Faltinsen 1970, sec. 4, by Green's theorem
  //  between the diffraction and the 2D radiation potential): F_j = -i omega rho
  //  int phi_j dPhi0/dn ds = rho g int phi_j (k n_z - i k_y n_y) e^{k z - i k_y y} ds.
  // For k_y = k (beam seas, no speed) the result is exact 2D theory (equal to the
  // Haskind form from the far field). With forward speed the radiation potentials
  // are those of the encounter frequency omega_e (this solution) and the incident
  // wave has omega_0: the diffraction pressure oscillates at omega_e, so rho g k =
  // rho omega^2 above becomes rho g k omega_e / omega_0 (STF 1970 sec. 3).
  // Finite depth h: the incident potential's vertical factor e^{kz} becomes
  // cosh k(z + h) / cosh kh (pressure, n_y) and sinh k(z + h) / cosh kh (its
  // z-derivative / k, n_z), k from omega_0^2 = g k tanh kh, and rho g k = rho
  // omega_0^2 / tanh kh; both factors as (e^{kz} +- e^{-2kh} e^{-kz}) / (1 + e^{-2kh}).
  const double k = incident_wavenumber(wave_frequency);
  const double diffraction_factor = rho_ * g_ * k * coefficients_.omega / wave_frequency;  // rho omega^2 = rho g k without speed, deep
  return panel_wave_force(heading_rad, k, diffraction_factor, 1.0,
                          [this](Index i, Index j) { return potential_(i, j); });
}

SectionWaveForce CloseFitSolution::weighted_wave_force_at_speed(std::span<const WeightedSolution> stencil,
                                                                double heading_rad, double wave_frequency) const {
  // Solutions on this panelling in the same water share the incident wave's
  // panel integrals and Froude-Krylov force; their diffraction forces are one
  // integral of the weighted sum of their potentials (times each one's factor
  // rho g k omega_e / omega_0).
  std::vector<const CloseFitSolution*> same;
  double froude_krylov_weight = 0.0;
  for (const WeightedSolution& n : stencil) {
    const auto* c = dynamic_cast<const CloseFitSolution*>(n.solution);
    if (!c || c->section_ != section_ || c->depth_ != depth_ || c->rho_ != rho_ || c->g_ != g_)
      return SectionSolution::weighted_wave_force_at_speed(stencil, heading_rad, wave_frequency);
    same.push_back(c);
    froude_krylov_weight += n.froude_krylov_weight;
  }
  const double k = incident_wavenumber(wave_frequency);
  const double scale = rho_ * g_ * k / wave_frequency;
  std::vector<double> weight(stencil.size());
  for (std::size_t n = 0; n < stencil.size(); ++n)
    weight[n] = stencil[n].diffraction_weight * scale * same[n]->coefficients_.omega;
  return panel_wave_force(heading_rad, k, 1.0, froude_krylov_weight, [&](Index i, Index j) {
    cd sum = 0.0;
    for (std::size_t n = 0; n < same.size(); ++n) sum += weight[n] * same[n]->potential_(i, j);
    return sum;
  });
}

double CloseFitSolution::incident_wavenumber(double wave_frequency) const {
  if (!std::isfinite(depth_)) return wave_frequency * wave_frequency / g_;
  Environment env;
  env.rho = rho_;
  env.g = g_;
  env.depth = depth_;
  return wavenumber(wave_frequency, env);
}

template <class Potential>
SectionWaveForce CloseFitSolution::panel_wave_force(double heading_rad, double k, double diffraction_factor,
                                                    double froude_krylov_weight, const Potential& potential) const {
  // (wave_force_at_speed: the incident wave's panel integrals on this panelling,
  // the Froude-Krylov force times froude_krylov_weight, and the diffraction
  // force with potential(i, j) of mode j at panel i times diffraction_factor.)
  const CloseFitSection& sec = *section_;
  const bool finite = std::isfinite(depth_);
  const double e2 = finite ? std::exp(-2.0 * k * depth_) : 0.0;
  const double normalise = 1.0 / (1.0 + e2);
  const double sin_beta = std::sin(heading_rad);
  const double ky = k * sin_beta;
  const double rho_g = rho_ * g_;
  SectionWaveForce force;
  const Index N = sec.body_panels();
  const int images = sec.mirrored() ? 2 : 1;
  for (Index i = 0; i < N; ++i) {
    const auto& pe = sec.panel_end_[static_cast<std::size_t>(i)];
    const Point2& n = sec.normal_[static_cast<std::size_t>(i)];
    const Point2& mid = sec.mid_[static_cast<std::size_t>(i)];
    const Point2& a = sec.ends_[static_cast<std::size_t>(pe[0])];
    const Point2& b = sec.ends_[static_cast<std::size_t>(pe[1])];
    const double L = sec.length_[static_cast<std::size_t>(i)];
    // The panel integrals of the incident wave on the port panel; on its
    // starboard mirror (y -> -y) they are the complex conjugates, so they cost no
    // second set of complex exponentials. Bit for bit the same as evaluating them
    // (glibc: every step of segment_exponential_integral treats the sign of the
    // imaginary parts alike, exp, sincos and hypot and the complex products and
    // quotient); with another C library at most the last bit differs.
    const cd E0 = segment_exponential_integral(cd(k * a.z(), -ky * a.y()), cd(k * b.z(), -ky * b.y()), L);
    cd Ed0;
    if (finite) {
      // e^{-2kh} e^{-kz} as one exponent: apart, e^{-kz} overflows and e^{-2kh}
      // underflows (0 * inf) for short incident waves (omega_0 >> omega_e at speed).
      const double shift = -2.0 * k * depth_;
      Ed0 = segment_exponential_integral(cd(shift - k * a.z(), -ky * a.y()), cd(shift - k * b.z(), -ky * b.y()), L);
    }
    for (int m = 0; m < images; ++m) {
      const double s = m == 0 ? 1.0 : -1.0;  // y -> s y on the starboard mirror
      const cd E = m == 0 ? E0 : std::conj(E0);
      cd pressure = E, vertical = E;  // int cosh k(z+h)/cosh kh e^{-i k_y y}, the same with sinh
      if (finite) {
        const cd Ed = m == 0 ? Ed0 : std::conj(Ed0);
        pressure = (E + Ed) * normalise;
        vertical = (E - Ed) * normalise;
      }
      const double ny = s * n.y(), nz = n.z();
      const double n4 = s * mid.y() * nz - mid.z() * ny;
      force.froude_krylov[section_mode::sway] += -rho_g * ny * pressure;
      force.froude_krylov[section_mode::heave] += -rho_g * nz * pressure;
      force.froude_krylov[section_mode::roll] += -rho_g * n4 * pressure;
      const cd w = diffraction_factor * (nz * vertical - cd(0.0, sin_beta * ny) * pressure);
      force.diffraction[section_mode::sway] += s * potential(i, section_mode::sway) * w;
      force.diffraction[section_mode::heave] += potential(i, section_mode::heave) * w;
      force.diffraction[section_mode::roll] += s * potential(i, section_mode::roll) * w;
    }
  }
  if (froude_krylov_weight != 1.0)
    for (cd& f : force.froude_krylov) f *= froude_krylov_weight;
  return force;
}

}  // namespace seastrip
