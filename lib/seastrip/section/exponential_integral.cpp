#include "seastrip/section/exponential_integral.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <cstdint>
#include <numbers>
#include <vector>

#include "seastrip/section/vector_clones.hpp"

namespace seastrip {
namespace {

using cd = std::complex<double>;
constexpr double euler_gamma = 0.577215664901532860606512090082402431;
constexpr double eps = std::numeric_limits<double>::epsilon();

// Power series (A&S 5.1.11): E1(z) = -gamma - ln z - sum_{n>=1} (-z)^n / (n n!).
// The terms peak near n ~ |z| at about e^{|z|}/|z|, so the rounding error of the
// sum is ~eps e^{|z|}, while |E1(z)| ~ e^{-Re z}/|z|: the relative error grows like
// eps e^{|z| + Re z}. Harmless in the left half plane (no cancellation at all on the
// negative real axis, where all terms add up), ruinous for large Re z > 0.
// 1/n for the series, so that its loop has no divisions.
constexpr int max_series_terms = 160;
constexpr auto inverse_integers = [] {
  std::array<double, max_series_terms + 1> inv{};
  for (int n = 1; n <= max_series_terms; ++n) inv[static_cast<std::size_t>(n)] = 1.0 / n;
  return inv;
}();

// Complex reciprocal without the overflow-guarded division of the runtime
// (__divdc3 costs as much as the rest of a series step); the callers' arguments
// stay within 1e-100 < |w| < 1e100.
cd reciprocal(cd w) {
  const double n = std::norm(w);
  return {w.real() / n, -w.imag() / n};
}

// ln z via the squared modulus: as std::log(z) (same branch, same signed-zero
// rule through atan2) without hypot, for |z| < 1e150.
cd fast_log(cd z) { return {0.5 * std::log(std::norm(z)), std::atan2(z.imag(), z.real())}; }

// sum_{n>=1} (-z)^n / (n n!), the non-logarithmic part of the series. At most
// ~|z| e + 40 terms: 60 in the series region for |z| <= 8, 150 at |z| = 50.
cd e1_series_sum(cd z) {
  // Real arithmetic, two terms per convergence test: the loop is the hot spot of
  // the close-fit solver (std::complex products carry NaN-recovery branches).
  const double xr = -z.real(), xi = -z.imag();
  double tr = 1.0, ti = 0.0;  // (-z)^n / n!
  double sr = 0.0, si = 0.0;
  constexpr double tol2 = 0.0625 * eps * eps;
  for (std::size_t n = 1; n + 1 <= max_series_terms; n += 2) {
    const double a = inverse_integers[n], b = inverse_integers[n + 1];
    double ur = (tr * xr - ti * xi) * a, ui = (tr * xi + ti * xr) * a;
    sr += ur * a;
    si += ui * a;
    tr = (ur * xr - ui * xi) * b;
    ti = (ur * xi + ui * xr) * b;
    const double cr = tr * b, ci = ti * b;
    sr += cr;
    si += ci;
    if (cr * cr + ci * ci <= tol2 * (sr * sr + si * si)) break;
  }
  return {sr, si};
}

// e1_series_sum for up to `lanes` points side by side, by the Goertzel (Knuth)
// recurrence: the series is a polynomial with real coefficients
// c_n = (-1)^n / (n n!), and such a polynomial at complex z reduces modulo
// (x - z)(x - conj z) = x^2 - 2 Re z x + |z|^2 to real arithmetic,
//   b_k = c_k + 2 Re z b_{k+1} - |z|^2 b_{k+2},  p(z) = b_1 z - |z|^2 b_2,
// four real operations a term instead of the dozen of the term-by-term sum. Its
// rounding, checked against 40-digit values (mpmath) over the series region with
// |z| <= 12, stays below 1e-14 relative to gamma + ln(-z) + the sum. The
// degree comes a priori from |z| (degree_table); the lanes are independent, which
// hides the latency of the recurrence and lets it vectorise.
// 32 lanes: four AVX-512 octuples (eight AVX2 quadruples) of independent chains
// cover the multiply-add latency (a step is two dependent multiply-adds); the
// batch sorts its points by degree, so that the lanes of a group need about the
// same number of terms, and the close-fit solver hands over all the points of a
// frequency at once, so few lanes idle. Measured at 32 panels (bench_closefit,
// sorted groups, AVX-512): 16 lanes 4% slower, 64 lanes no faster.
constexpr std::size_t lanes = 32;
// Beyond |z| ~ 12 on the cut the recurrence's rounding grows past that of the
// term-by-term sum (1.5e-13 at |z| = 50 against 2e-14), so it serves |z| <= 12 only
// (the whole series region of a close-fit section up to K T ~ 6); the point
// function takes the rest.
constexpr double goertzel_radius = 12.0;
constexpr auto series_coefficients = [] {
  std::array<double, max_series_terms + 1> c{};
  double factorial = 1.0;
  for (int n = 1; n <= max_series_terms; ++n) {
    factorial *= n;
    c[static_cast<std::size_t>(n)] = (n % 2 == 0 ? 1.0 : -1.0) / (n * factorial);
  }
  return c;
}();
// Degree N for |z|^2 < (i + 1) / 8: the first N with |z|^N / (N N!) <= 2^-55 min(1, |z|),
// i.e. the first neglected term below a quarter ulp of the sum (~ -z for small z).
// Indexed by |z|^2, which the batch has, so that it needs no square root to
// classify a point.
constexpr double degree_bins_per_unit_squared = 8.0;
constexpr std::size_t degree_bins = 1153;  // |z|^2 < 144.125, beyond goertzel_radius^2
constexpr double constexpr_sqrt(double x) {  // Newton's iteration, for the table below
  double y = x > 1.0 ? x : 1.0;
  for (int k = 0; k < 100; ++k) y = 0.5 * (y + x / y);
  return y;
}
constexpr auto degree_table = [] {
  std::array<std::uint8_t, degree_bins> table{};
  for (std::size_t i = 0; i < degree_bins; ++i) {
    const double a = constexpr_sqrt(static_cast<double>(i + 1) / degree_bins_per_unit_squared);
    const double tol = 0x1p-55 * (a < 1.0 ? a : 1.0);
    double power_over_factorial = 1.0;  // a^N / N!
    int N = 1;
    for (; N < max_series_terms; ++N) {
      power_over_factorial *= a / N;
      if (power_over_factorial / N <= tol) break;
    }
    table[i] = static_cast<std::uint8_t>(N);
  }
  return table;
}();

// (degree: at least the degree_table entry of every point's |z|.)
SEASTRIP_VECTOR_CLONES void e1_series_sums(const cd* z, cd* sum, std::size_t count, int degree) {
  double r[lanes], s[lanes], b1[lanes], b2[lanes];
  for (std::size_t l = 0; l < lanes; ++l) {
    // Idle lanes get z = 0 and a zero sum.
    const cd zl = l < count ? z[l] : cd(0.0, 0.0);
    r[l] = 2.0 * zl.real();
    s[l] = -std::norm(zl);
  }
  for (std::size_t l = 0; l < lanes; ++l) b1[l] = series_coefficients[static_cast<std::size_t>(degree)], b2[l] = 0.0;
  // Two steps at a time with b1 and b2 trading roles, so that the recurrence
  // needs no register moves; the odd step last.
  auto k = static_cast<std::size_t>(degree - 1);
  for (; k >= 2; k -= 2) {
    const double c0 = series_coefficients[k], c1 = series_coefficients[k - 1];
    for (std::size_t l = 0; l < lanes; ++l) b2[l] = c0 + r[l] * b1[l] + s[l] * b2[l];  // b_k
    for (std::size_t l = 0; l < lanes; ++l) b1[l] = c1 + r[l] * b2[l] + s[l] * b1[l];  // b_{k-1}
  }
  if (k == 1) {
    for (std::size_t l = 0; l < lanes; ++l) {
      const double b0 = series_coefficients[1] + r[l] * b1[l] + s[l] * b2[l];
      b2[l] = b1[l];
      b1[l] = b0;
    }
  }
  for (std::size_t l = 0; l < count; ++l) sum[l] = b1[l] * z[l] + s[l] * b2[l];
}

// e1_series_sum for up to `long_lanes` points side by side, each lane exactly the
// point function's arithmetic and stopping test (so the sums are bit for bit
// those of e1_series_sum): for the series points beyond goertzel_radius, where a
// point needs 60 to 150 terms of a serial recurrence whose latency, not its
// operation count, sets the time; independent lanes overlap it.
constexpr std::size_t long_lanes = 4;
void e1_series_sums_long(const cd* z, cd* sum, std::size_t count) {
  double xr[long_lanes], xi[long_lanes], tr[long_lanes], ti[long_lanes], sr[long_lanes], si[long_lanes];
  bool live[long_lanes];
  constexpr double tol2 = 0.0625 * eps * eps;
  for (std::size_t l = 0; l < long_lanes; ++l) {
    const cd zl = l < count ? z[l] : cd(0.0, 0.0);
    xr[l] = -zl.real(), xi[l] = -zl.imag();
    tr[l] = 1.0, ti[l] = 0.0, sr[l] = 0.0, si[l] = 0.0;
    live[l] = l < count;
  }
  std::size_t running = count;
  for (std::size_t n = 1; n + 1 <= max_series_terms && running > 0; n += 2) {
    const double a = inverse_integers[n], b = inverse_integers[n + 1];
    for (std::size_t l = 0; l < long_lanes; ++l) {
      if (!live[l]) continue;
      double ur = (tr[l] * xr[l] - ti[l] * xi[l]) * a, ui = (tr[l] * xi[l] + ti[l] * xr[l]) * a;
      sr[l] += ur * a;
      si[l] += ui * a;
      tr[l] = (ur * xr[l] - ui * xi[l]) * b;
      ti[l] = (ur * xi[l] + ui * xr[l]) * b;
      const double cr = tr[l] * b, ci = ti[l] * b;
      sr[l] += cr;
      si[l] += ci;
      if (cr * cr + ci * ci <= tol2 * (sr[l] * sr[l] + si[l] * si[l])) {
        live[l] = false;
        --running;
      }
    }
  }
  for (std::size_t l = 0; l < count; ++l) sum[l] = {sr[l], si[l]};
}

cd e1_series(cd z) { return -euler_gamma - fast_log(z) - e1_series_sum(z); }

// Continued fraction (A&S 5.1.22, even contraction) for e^z E1(z):
//   e^z E1(z) = 1/(z+1 - 1^2/(z+3 - 2^2/(z+5 - ...))),
// evaluated by the modified Lentz algorithm (Numerical Recipes 3rd ed. 5.2, 6.3).
// It converges for |arg z| < pi, fast for large |z| away from the negative real
// axis and ever more slowly towards it (the approximants then oscillate), and not at
// all on the cut itself.
cd scaled_e1_continued_fraction(cd z) {
  constexpr double tiny = 1e-100;  // Lentz's guard against zero denominators
  cd b = z + 1.0;
  cd c = 1.0 / tiny;
  cd d = reciprocal(b);
  cd h = d;
  for (int i = 1; i < 5000; ++i) {
    const double an = -static_cast<double>(i) * static_cast<double>(i);
    b += 2.0;
    d = an * d + b;
    if (std::norm(d) < tiny * tiny) d = tiny;
    d = reciprocal(d);
    c = b + an * reciprocal(c);
    if (std::norm(c) < tiny * tiny) c = tiny;
    const cd delta = c * d;
    h *= delta;
    if (std::norm(delta - 1.0) <= eps * eps) break;
  }
  return h;
}

// Asymptotic series (A&S 5.1.51) for large |z|: e^z E1(z) ~ sum_n (-1)^n n!/z^{n+1},
// cut at its smallest term n ~ |z|, where the error is ~ e^{-|z|}: below 1e-21 for
// |z| > 50, anywhere on the sheet. Near the negative real axis it misses the
// exponentially small Stokes term -i pi sgn(Im z) e^z, which is far below rounding
// relative to e^z E1(z) ~ 1/z there, but is the whole imaginary part of E1 on the
// cut (E1(-x +- i0) = -Ei(x) -+ i pi), so it is added back in that sector.
cd scaled_e1_asymptotic(cd z) {
  const cd u = reciprocal(z);
  cd term = u;
  cd sum = u;
  double last = std::norm(term);
  for (int n = 1; n < 200; ++n) {
    term *= -static_cast<double>(n) * u;
    const double size = std::norm(term);
    if (size > last) break;  // past the smallest term
    sum += term;
    last = size;
    if (size <= 0.0625 * eps * eps * std::norm(sum)) break;
  }
  return sum;
}

constexpr double asymptotic_radius = 50.0;

// Switch between the algorithms. The series where its cancellation loss e^{|z| + Re z}
// stays below e^{4.5} ~ 90 (relative error < 2e-14): that is |z| <= 2.25 on the
// positive real axis, |z| <= 4.5 on the imaginary axis, and a parabola-shaped
// neighbourhood of the negative real axis, |Im z|^2 <= 9 |Re z| + 20 roughly,
// exactly where the fraction is slow (and useless on the cut). The fraction
// everywhere else, where it needs at most a few hundred steps (worst just outside
// that parabola at large |z|; see the test's iteration check).
bool use_series(cd z) { return std::sqrt(std::norm(z)) + z.real() <= 4.5; }  // includes all of |z| <= 2.25

cd stokes_term(cd z, cd exp_z) { return (std::signbit(z.imag()) ? -1.0 : 1.0) * cd(0.0, std::numbers::pi) * exp_z; }

cd scaled_large(cd z) {
  cd value = scaled_e1_asymptotic(z);
  if (use_series(z)) value -= stokes_term(z, std::exp(z));
  return value;
}

}  // namespace

cd exponential_integral_e1(cd z) {
  if (z == cd(0.0, 0.0)) return {std::numeric_limits<double>::infinity(), 0.0};
  if (std::norm(z) > asymptotic_radius * asymptotic_radius) {
    // e^{-z} times the asymptotic sum, but the Stokes term separately so that it
    // stays exactly -+ i pi on the cut instead of picking up e^{-z} e^{z} rounding.
    cd value = std::exp(-z) * scaled_e1_asymptotic(z);
    if (use_series(z)) value -= (std::signbit(z.imag()) ? -1.0 : 1.0) * cd(0.0, std::numbers::pi);
    return value;
  }
  if (use_series(z)) return e1_series(z);
  return scaled_e1_continued_fraction(z) * std::exp(-z);
}

cd scaled_exponential_integral_e1(cd z) {
  if (z == cd(0.0, 0.0)) return {std::numeric_limits<double>::infinity(), 0.0};
  if (std::norm(z) > asymptotic_radius * asymptotic_radius) return scaled_large(z);
  if (use_series(z)) return std::exp(z) * e1_series(z);
  return scaled_e1_continued_fraction(z);
}

ExponentialIntegralParts exponential_integral_parts(cd z) { return exponential_integral_parts(z, std::exp(z)); }

ExponentialIntegralParts exponential_integral_parts(cd z, cd exp_z) {
  ExponentialIntegralParts p;
  p.exp_z = exp_z;
  if (std::norm(z) > asymptotic_radius * asymptotic_radius) {
    p.log_z = std::log(z);
    p.scaled = scaled_e1_asymptotic(z);
    if (use_series(z)) p.scaled -= stokes_term(z, p.exp_z);
  } else if (z == cd(0.0, 0.0)) {
    p.log_z = {-std::numeric_limits<double>::infinity(), 0.0};
    p.scaled = {std::numeric_limits<double>::infinity(), 0.0};
  } else {
    p.log_z = fast_log(z);
    p.scaled = use_series(z) ? p.exp_z * (-euler_gamma - p.log_z - e1_series_sum(z)) : scaled_e1_continued_fraction(z);
  }
  return p;
}

cd continued_scaled_exponential_integral_e1(cd z, cd exp_z, cd log_minus_z) {
  const double sgn = std::signbit(z.imag() + 0.0) ? -1.0 : 1.0;
  if (std::norm(z) > asymptotic_radius * asymptotic_radius) {
    // The asymptotic sum lacks exactly the Stokes term that H adds near the cut.
    const cd sum = scaled_e1_asymptotic(z);
    return use_series(z) ? sum : sum + sgn * cd(0.0, std::numbers::pi) * exp_z;
  }
  if (use_series(z)) return -exp_z * (euler_gamma + log_minus_z + e1_series_sum(z));
  return scaled_e1_continued_fraction(z) + sgn * cd(0.0, std::numbers::pi) * exp_z;
}

namespace {

// ---- Tabulated H for |z| >= 4.5 (the batch's path beyond the short series) ----
//
// Where the short series stops (|z| > goertzel_radius) or does not apply (the
// continued fraction's region, all of it at |z| > 4.5 on Re z <= 0), H costs 60
// to 150 series terms or as many Lentz steps one point at a time: most of a
// close-fit run on a ship-sized section. There H is taken from Taylor
// expansions on tiles instead, in the variable u = ln(-z) that the caller
// already has (z = -e^u; Re z <= 0 is the strip |Im u| <= pi/2, Im z >= 0 its
// half Im u <= 0). The function tabulated is
//   S(u) = H(z) - i pi e^z = e^z E1(z)   (Im z >= 0),
// entire in u (E1 = -gamma - ln z + Ein with Ein entire, ln z = u + i pi), and
// unlike H free of the wave e^z, which oscillates at |z| per unit of Im u where
// |e^z| ~ 1 (by the imaginary axis); the lower half follows from
// H(conj z) = conj H(z). The Taylor coefficients at a tile centre u0 come
// from Cauchy's integral over a circle |u - u0| = rho (twice the tile's
// half-diagonal), by the trapezoidal rule on M = 24 points (exact to rounding
// for a polynomial of degree < M, and S's coefficients fall off like 1/k!), of
// the point function's values; their rounding then reaches the polynomial on the
// tile only as ~2 eps max|S| over the circle. (The recurrence S' = z S - 1 from
// one exact value would be cheaper, but it carries that value's error along as
// the homogeneous solution e^{z - z0}, up to e^{|z0| r} on a tile of half-size r.)
// On the circle S is continued analytically: e^z E1(z) for Im z >= 0, and
// e^z E1(z) - 2 pi i e^z below the negative real axis (Im u > 0), where the
// continued H = S + i pi e^z is the principal e^z E1(z) - i pi e^z.
// What limits the tiles: near the negative real axis S carries the Stokes term
// of E1, a multiple of e^z of size ~ e^{-|z|}, which varies at the rate |z| in
// u; degree 12 on tiles of 0.125 in u resolves it ("fine", 4.5 <= |z| < 64);
// beyond |z| = 64 it is below rounding and S ~ 1/z is smooth ("coarse", tiles
// of 0.35). Beyond the coarse grid (|z| >= 4096) the asymptotic series needs a
// handful of terms. Measured against the point function over the tiled region
// (test_exponential_integral.cpp): below 3e-14 relative to |H|, the accuracy
// of the point function itself.
constexpr int tile_degree = 12;
constexpr double table_min_modulus = 4.5;

struct TileGrid {
  double re0 = 0.0, step_re = 0.0, step_im = 0.0;  // the grid starts at (re0, -pi/2)
  int n_re = 0, n_im = 0;
  std::vector<cd> coefficients;  // per tile (row-major in Re u, Im u) tile_degree + 1, constant term first

  TileGrid(double modulus_from, double modulus_to, double step) {
    re0 = std::log(modulus_from);
    n_re = static_cast<int>(std::ceil((std::log(modulus_to) - re0) / step));
    step_re = (std::log(modulus_to) - re0) / n_re;
    n_im = static_cast<int>(std::ceil(0.5 * std::numbers::pi / step));
    step_im = 0.5 * std::numbers::pi / n_im;
    coefficients.resize(static_cast<std::size_t>(n_re * n_im * (tile_degree + 1)));
    constexpr int M = 24;
    const double rho = std::hypot(step_re, step_im);  // twice the half-diagonal
    std::array<cd, M> values{}, roots{};
    for (int m = 0; m < M; ++m) roots[static_cast<std::size_t>(m)] = std::polar(1.0, 2.0 * std::numbers::pi * m / M);
    for (int i = 0; i < n_re; ++i) {
      for (int j = 0; j < n_im; ++j) {
        const cd u0 = centre(i, j);
        for (int m = 0; m < M; ++m) {
          const cd u = u0 + rho * roots[static_cast<std::size_t>(m)];
          const cd z = -std::exp(u);
          values[static_cast<std::size_t>(m)] = scaled_exponential_integral_e1(z);
          if (u.imag() > 0.0) values[static_cast<std::size_t>(m)] -= cd(0.0, 2.0 * std::numbers::pi) * std::exp(z);
        }
        cd* c = &coefficients[static_cast<std::size_t>((i * n_im + j) * (tile_degree + 1))];
        double scale = 1.0;  // rho^-k
        for (int k = 0; k <= tile_degree; ++k, scale /= rho) {
          cd sum = 0.0;
          for (int m = 0; m < M; ++m) sum += values[static_cast<std::size_t>(m)] * std::conj(roots[static_cast<std::size_t>((k * m) % M)]);
          c[k] = sum * (scale / M);
        }
      }
    }
  }
  cd centre(int i, int j) const {
    return {re0 + (i + 0.5) * step_re, -0.5 * std::numbers::pi + (j + 0.5) * step_im};
  }
  double re_end() const { return re0 + n_re * step_re; }
};

// The two grids, made at first use (thread-safe static initialisation): 390
// tiles, 80 kB, about 10^4 point evaluations; and their coefficients in one flat
// array of doubles (the fine grid's, then the coarse grid's; real and imaginary
// parts in turn), which the vectorised Horner below reads by index.
constexpr double fine_to = 64.0, coarse_to = 4096.0;
struct TileTables {
  TileGrid fine{table_min_modulus, fine_to, 0.125}, coarse{fine_to, coarse_to, 0.35};
  std::vector<double> flat;
  TileTables() {
    for (const TileGrid* g : {&fine, &coarse})
      for (const cd& c : g->coefficients) flat.push_back(c.real()), flat.push_back(c.imag());
  }
};
const TileTables& tile_tables() {
  static const TileTables tables;
  return tables;
}

// H at up to `table_lanes` tabulated points side by side, from z, e^z and
// u = ln(-z) given as parts (re, im, re, im, ...): each lane's tile found, then one
// Horner chain per lane, the lanes in vector registers (the coefficients
// gathered by index), which hides the chains' latency.
constexpr std::size_t table_lanes = 16;
SEASTRIP_VECTOR_CLONES void tabulated_h(const double* __restrict z, const double* __restrict exp_z,
                                        const double* __restrict u, double* __restrict h, const double* __restrict flat,
                                        const TileGrid& fine, const TileGrid& coarse) {
  constexpr int stride = 2 * (tile_degree + 1);  // doubles per tile
  const int coarse_first = fine.n_re * fine.n_im;  // the coarse grid's first tile in `flat`
  // (The grids' constants as plain scalars and the tile search as selects, min
  // and max: the form of the loop GCC 12 vectorises.)
  const double fine_end = fine.re_end(), fine_re0 = fine.re0, coarse_re0 = coarse.re0;
  const double fine_step_re = fine.step_re, coarse_step_re = coarse.step_re;
  const double fine_step_im = fine.step_im, coarse_step_im = coarse.step_im;
  const int fine_n_re = fine.n_re, coarse_n_re = coarse.n_re, fine_n_im = fine.n_im, coarse_n_im = coarse.n_im;
  std::int32_t base[table_lanes];
  double tr[table_lanes], ti[table_lanes], pr[table_lanes], qi[table_lanes], sgn[table_lanes];
  for (std::size_t l = 0; l < table_lanes; ++l) {
    const bool lower = z[2 * l + 1] + 0.0 < 0.0;  // signbit of Im z, -0 taken as +0
    sgn[l] = lower ? -1.0 : 1.0;
    const double ur = u[2 * l], ui = lower ? -u[2 * l + 1] : u[2 * l + 1];  // Im u <= 0 (upper half)
    const bool in_fine = ur < fine_end;
    const double re0 = in_fine ? fine_re0 : coarse_re0, step_re = in_fine ? fine_step_re : coarse_step_re;
    const double step_im = in_fine ? fine_step_im : coarse_step_im;
    const int n_re = in_fine ? fine_n_re : coarse_n_re, n_im = in_fine ? fine_n_im : coarse_n_im;
    const int i = std::min(std::max(static_cast<int>((ur - re0) / step_re), 0), n_re - 1);
    const int j = std::min(std::max(static_cast<int>((ui + 0.5 * std::numbers::pi) / step_im), 0), n_im - 1);
    // (TileGrid::centre, written out)
    tr[l] = ur - (re0 + (i + 0.5) * step_re);
    ti[l] = ui - (-0.5 * std::numbers::pi + (j + 0.5) * step_im);
    base[l] = ((in_fine ? 0 : coarse_first) + i * n_im + j) * stride;
  }
  for (std::size_t l = 0; l < table_lanes; ++l) {
    pr[l] = flat[base[l] + 2 * tile_degree];
    qi[l] = flat[base[l] + 2 * tile_degree + 1];
  }
  for (int k = tile_degree - 1; k >= 0; --k) {
    for (std::size_t l = 0; l < table_lanes; ++l) {
      const double r = pr[l] * tr[l] - qi[l] * ti[l] + flat[base[l] + 2 * k];
      qi[l] = pr[l] * ti[l] + qi[l] * tr[l] + flat[base[l] + 2 * k + 1];
      pr[l] = r;
    }
  }
  for (std::size_t l = 0; l < table_lanes; ++l) {
    // Upper half: H = S + i pi e^z; lower: H = conj S(conj u) - i pi e^z.
    const double s_im = sgn[l] < 0.0 ? -qi[l] : qi[l];
    h[2 * l] = pr[l] - sgn[l] * std::numbers::pi * exp_z[2 * l + 1];
    h[2 * l + 1] = s_im + sgn[l] * std::numbers::pi * exp_z[2 * l];
  }
}

}  // namespace

namespace {

// The batch's paths, as the sort key of a point: the short series by its
// degree_table bin (|z|^2 in steps of 1/8), then the tables, the longer series and
// the point function.
constexpr int path_table = static_cast<int>(degree_bins), path_long = path_table + 1, path_point = path_table + 2;
constexpr int path_count = path_point + 1;

// (Written as selects between doubles, the one form of it GCC 12 vectorises: the
// series test |z| + Re z <= 4.5 of use_series as |z|^2 <= (4.5 - Re z)^2, no
// square root.)
SEASTRIP_VECTOR_CLONES void classify(const double* __restrict z_parts, std::int32_t* __restrict path, std::size_t count) {
  constexpr double table_from = table_min_modulus * table_min_modulus, table_to = coarse_to * coarse_to;
  for (std::size_t i = 0; i < count; ++i) {
    const double re = z_parts[2 * i], im = z_parts[2 * i + 1];
    const double m = re * re + im * im;
    const double room = 4.5 - re;
    const double series_bound = room >= 0.0 ? room * room : -1.0;
    // Short series by bin, or the longer series, or none.
    const double series = m <= series_bound ? (m <= goertzel_radius * goertzel_radius ? m * degree_bins_per_unit_squared
                                                                                       : path_long)
                                            : path_point;
    const double longer = m <= asymptotic_radius * asymptotic_radius ? series : path_point;
    const double table = (re <= 0.0 ? m : 0.0) >= table_from ? path_table : longer;
    const double key = series < path_table ? series : m < table_to ? table : longer;
    path[i] = static_cast<std::int32_t>(key);
  }
}

}  // namespace

void continued_scaled_exponential_integral_e1(std::span<const cd> z, std::span<const cd> exp_z,
                                              std::span<const cd> log_minus_z, std::span<cd> h, std::span<cd> phi) {
  // The points sorted by path (a counting sort): the short series in groups of
  // `lanes` of about equal degree, the tables and the longer series in groups of
  // their own lanes, the rest one by one.
  const std::size_t n = z.size();
  thread_local std::vector<std::int32_t> path;
  thread_local std::vector<std::uint32_t> order;
  path.resize(n);
  order.resize(n);
  classify(reinterpret_cast<const double*>(z.data()), path.data(), n);
  std::array<std::uint32_t, path_count + 1> first{};
  for (std::size_t i = 0; i < n; ++i) ++first[static_cast<std::size_t>(path[i]) + 1];
  for (int k = 0; k < path_count; ++k) first[static_cast<std::size_t>(k + 1)] += first[static_cast<std::size_t>(k)];
  {
    std::array<std::uint32_t, path_count> next{};
    std::copy(first.begin(), first.end() - 1, next.begin());
    for (std::size_t i = 0; i < n; ++i) order[next[static_cast<std::size_t>(path[i])]++] = static_cast<std::uint32_t>(i);
  }
  const std::size_t series_end = first[path_table], table_end = first[path_long], long_end = first[path_point];
  // The short series: each group's degree is its last (largest) point's.
  cd group[lanes], sum[lanes];
  for (std::size_t g = 0; g < series_end; g += lanes) {
    const std::size_t count = std::min(lanes, series_end - g);
    for (std::size_t l = 0; l < count; ++l) group[l] = z[order[g + l]];
    e1_series_sums(group, sum, count, degree_table[static_cast<std::size_t>(path[order[g + count - 1]])]);
    for (std::size_t l = 0; l < count; ++l) {
      const std::size_t i = order[g + l];
      const cd a = exp_z[i], b = euler_gamma + log_minus_z[i] + sum[l];
      h[i] = {a.imag() * b.imag() - a.real() * b.real(), -(a.real() * b.imag() + a.imag() * b.real())};  // -a b
      phi[i] = h[i] + log_minus_z[i];
    }
  }
  // Tabulated points (|z| >= 4.5 but for the short series); idle lanes repeat
  // the group's first point.
  const TileTables& tables = tile_tables();
  cd table_z[table_lanes], table_exp[table_lanes], table_u[table_lanes], table_h[table_lanes];
  for (std::size_t g = series_end; g < table_end; g += table_lanes) {
    const std::size_t count = std::min(table_lanes, table_end - g);
    for (std::size_t l = 0; l < table_lanes; ++l) {
      const std::size_t i = order[g + (l < count ? l : 0)];
      table_z[l] = z[i], table_exp[l] = exp_z[i], table_u[l] = log_minus_z[i];
    }
    tabulated_h(reinterpret_cast<const double*>(table_z), reinterpret_cast<const double*>(table_exp),
                reinterpret_cast<const double*>(table_u), reinterpret_cast<double*>(table_h), tables.flat.data(),
                tables.fine, tables.coarse);
    for (std::size_t l = 0; l < count; ++l) {
      const std::size_t i = order[g + l];
      h[i] = table_h[l];
      phi[i] = table_h[l] + table_u[l];
    }
  }
  // The longer series (goertzel_radius < |z| <= asymptotic_radius), each value as
  // the point function gives it.
  cd long_group[long_lanes], long_sum[long_lanes];
  for (std::size_t g = table_end; g < long_end; g += long_lanes) {
    const std::size_t count = std::min(long_lanes, long_end - g);
    for (std::size_t l = 0; l < count; ++l) long_group[l] = z[order[g + l]];
    e1_series_sums_long(long_group, long_sum, count);
    for (std::size_t l = 0; l < count; ++l) {
      const std::size_t i = order[g + l];
      h[i] = -exp_z[i] * (euler_gamma + log_minus_z[i] + long_sum[l]);
      phi[i] = h[i] + log_minus_z[i];
    }
  }
  for (std::size_t g = long_end; g < n; ++g) {
    const std::size_t i = order[g];
    h[i] = continued_scaled_exponential_integral_e1(z[i], exp_z[i], log_minus_z[i]);
    phi[i] = h[i] + log_minus_z[i];
  }
}

}  // namespace seastrip
