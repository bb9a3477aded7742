#pragma once
// The 2D pulsating-source Green function of water of finite depth h, for the
// Frank close-fit method (close_fit.hpp) in finite depth.
//
// Field p = (y, z), source q = (eta, zeta), both in the fluid -h < z, zeta <= 0;
// K = omega^2 / g; e^{i omega t}; k0 the propagating wavenumber, k0 tanh k0 h = K;
// k_n (n >= 1) the evanescent ones, k_n tan k_n h = -K (dispersion.hpp).
// G satisfies lap G = 2 pi delta(p - q) (G ~ ln r at the source), G_z = K G on
// z = 0, G_z = 0 on the bottom z = -h, and radiates waves outward
// (John 1950, Comm. Pure Appl. Math. 3; Wehausen & Laitone 1960, Surface Waves,
// sec. 13; derived again here for e^{i omega t}, y to port, z up).
//
// Eigenfunction form (John 1950), X = |y - eta| > 0. Matching the jump of G_y
// across X = 0 to 2 pi delta(z - zeta) with the modes normalised by
// N_0 = h/2 + sinh(2 k0 h)/(4 k0), N_n = h/2 + sin(2 k_n h)/(4 k_n):
//
//   G = (i pi / (k0 N_0)) cosh k0(z + h) cosh k0(zeta + h) e^{-i k0 X}
//       - sum_n (pi / (k_n N_n)) cos k_n(z + h) cos k_n(zeta + h) e^{-k_n X}.      (1)
//
// The n-th term decays as e^{-n pi X / h}: fast far from the source, useless near
// it (the sum is the logarithm there). The solver therefore uses the
// wave-integral form, obtained by writing G = ln r + ln r_b + R, r_b = |p - q_b|
// with q_b = (eta, -2h - zeta) the image in the bottom (so that ln r + ln r_b has
// zero normal derivative on z = -h), R = int A(k) cosh k(z + h) cos kX dk
// regular, and fitting A to the free-surface condition with
// ln r = -int_0^inf (e^{-k|z - zeta|} cos kX - e^{-k}) / k dk:
//
//   G = ln r + ln r_b + PV int_0^inf [ -(k + K) S(k) cos kX / (k D(k)) - 2 e^{-k}/k ] dk
//       + i gamma_0 C0(z) C0(zeta) cos k0 X,                                    (2)
//   D(k) = (k - K) - (k + K) e^{-2kh}   (= 2 e^{-kh} (k sinh kh - K cosh kh), zero at k0),
//   S(k) = 4 C(z) C(zeta),  C(z) = C_k(z) = e^{-kh} cosh k(z + h) = (e^{kz} + e^{-k(z + 2h)}) / 2,
//   gamma_0 = 8 pi / (1 - e^{-4 k0 h} + 4 k0 h e^{-2 k0 h})   (= pi e^{2 k0 h} / (k0 N_0)).
// The imaginary part is what makes the PV integral's far field -pi Res sin k0 X
// into the outgoing wave of (1); the two forms agree (checked in the tests).
//
// Deep part split off. The solver already integrates the deep-water source
// G_inf(K) = ln r - ln r' + wave term (green_function.hpp) over panels exactly,
// with one E1 per panel end. Its integrand is -(k + K) e^{k(z + zeta)} cos kX /
// (k (k - K)) - e^{-k}/k, so (2) becomes
//
//   G = G_inf(p, q; K) + ln r_b + dG,
//   dG = PV int_0^inf { [p(k) e^{kz} e^{k zeta} + q(k) C(z) C(zeta)] cos kX - e^{-k}/k } dk
//        + i [gamma_0 C0(z) C0(zeta) cos k0 X - 2 pi e^{Kz} e^{K zeta} cos KX],        (3)
//   p(k) = (k + K) / (k (k - K)),   q(k) = -4 (k + K) / (k D(k)).
//
// The singular parts are now analytic: ln r and the surface image in G_inf, ln r_b
// in the Rankine panel integral (frequency independent, made once per depth). dG
// is regular in the fluid: p e^{k(z + zeta)} + q C C = -(k + K)/(k D) [S - e^{k(z + zeta)}
// + (k + K) e^{-2kh} e^{k(z + zeta)} / (k - K)], whose terms decay at least as
// e^{-k (2h - d)} for points no deeper than d; at k -> 0 the 1/k of p + q
// cancels e^{-k}/k. What is left: simple poles at K (in p, residue 2, cancelling
// G_inf's) and at k0 (in q, residue r_0 = -gamma_0 / pi), and, for h large,
// singularities of q near the imaginary axis at +-i k_n (n pi / h scale).
//
// Quadrature. dG is written as a sum of products of a function of the field
// point and one of the source point, over wavenumber nodes:
//   dG = c + sum_m [a_m e^{k_m z} e^{k_m zeta} + b_m C_m(z) C_m(zeta)] cos k_m (y - eta),
// so that the solver assembles its panel integrals as matrix products (the panel
// integral of e^{k (+-zeta + i eta)} along a straight panel is exact). The nodes
// are Gauss-Legendre on intervals of [0, k_end]:
//  - graded from 0 (widths pi/(2h), then doubling), since the integrand's
//    nearest complex singularities are the poles of q at +-i k_1, k_1 > pi/(2h);
//  - no wider than the phase span Theta = width X_max the rule resolves (X_max the
//    largest |y - eta| the nodes are used at): Theta/2 = (1e-10 n! e^{k l})^{1/n}
//    for the n-point rule (error ~ (Theta/2)^{2n}/(2n)!, allowed to grow where the
//    envelope e^{-k l} has decayed); 8 points where that suffices, else 16;
//  - the poles subtracted over the whole of [0, k_end]: with F the rest of the
//    integrand, PV int F/(k - k_p) = int [F(k) - F(k_p)]/(k - k_p) + F(k_p)
//    ln((k_end - k_p)/k_p), so the integrand left is analytic at the poles and
//    they need not be interval ends; this leaves two extra nodes at K and k0
//    (a_K = 2 [ln((k_end - K)/K) - sum_m w_m/(k_m - K)], b_0 likewise with r_0)
//    that also carry the imaginary part of (3). q also has a pole at -k0 (q is
//    even but for (k + K)/k and e^{-kh}), residue r_0 (K - k0)/(K + k0) e^{2 k0 h}
//    in q C C, which lies close to the first interval in long waves on shallow
//    water (k0 h small) and is subtracted the same way there (k0 h < 2);
//  - k_end = max(27 / l, 1.5 k0), l = 2h - d: beyond, the integrand is below
//    e^{-27} of its size at k = 0. The nodes on [0, 27/l] depend on h, X_max and d
//    only (FiniteDepthGrid: a section's factors at them are made once per depth),
//    those on [27/l, 1.5 k0] (short waves) per frequency. The regulariser e^{-k}/k
//    is replaced by e^{-k l}/k (int_0^inf (e^{-k} - e^{-kl})/k dk = ln l),
//    integrated with the same nodes, its tail beyond k_end added as E1(k_end l).
// When K / 2 > 27 / l (then K h > 27), the two poles and the imaginary part
// cancel to e^{-2Kh} < 1e-23 and are left out, and [0, 27/l] has no pole.
// K = inf (the high-frequency limit, phi = 0 on z = 0; G_inf = ln r - ln r'):
// p = -1/k, q = 4 / (k (1 + e^{-2kh})), no poles, no imaginary part.
// Accuracy: G to 2e-9 of (1 + |G|) against (1) at |y - eta| >= h/5, over h = 5.25
// to 20 and K = 0.002 to 1.5 (test_finite_depth_green.cpp); the free-surface and
// bottom conditions to 1e-9. Cost: for a 20 m x 5 m section (X_max = 20 m),
// 114 / 82 / 58 nodes at h = 5.25 / 7.5 / 15 m; for a unit semicircle 72 / 48 at
// h/T = 1.5 / 3.

#include <complex>
#include <vector>

#include "seastrip/section/green_function.hpp"

namespace seastrip {

// One wavenumber node of dG: a e^{kz} e^{k zeta} + b C_k(z) C_k(zeta), times cos k(y - eta).
struct FiniteDepthNode {
  double k = 0.0;
  std::complex<double> a{};  // weight of e^{kz} e^{k zeta}
  std::complex<double> b{};  // weight of C_k(z) C_k(zeta), C_k(z) = e^{-kh} cosh k(z + h)
};

// The frequency-independent wavenumber nodes of dG on [0, 27 / (2h - d)] for a
// depth, the largest |y - eta| (reach) and the deepest point d: a section's
// panel factors at these nodes are made once per depth.
class FiniteDepthGrid {
 public:
  FiniteDepthGrid(double depth, double reach, double deepest);
  double depth() const noexcept { return depth_; }
  double reach() const noexcept { return reach_; }
  double decay_length() const noexcept { return decay_length_; }        // l = 2h - d
  double decay_wavenumber() const noexcept { return k_decay_; }         // 27 / l
  const std::vector<double>& wavenumbers() const noexcept { return k_; }
  const std::vector<double>& weights() const noexcept { return w_; }

 private:
  double depth_ = 0.0, reach_ = 0.0, decay_length_ = 0.0, k_decay_ = 0.0;
  std::vector<double> k_, w_;
};

// dG of (3) for one frequency and depth, as nodes: first those of the grid (the
// same wavenumbers, in order), then any on [27 / l, 1.5 k0] (high frequencies,
// where the poles lie beyond the grid), then the two pole nodes at K and k0.
class FiniteDepthRemainder {
 public:
  FiniteDepthRemainder(double K, const FiniteDepthGrid& grid);
  // K = omega^2/g > 0, or +inf for the high-frequency limit; depth h > 0; reach:
  // the largest |y - eta| the nodes are used at; deepest: the largest depth -z of
  // any field or source point (0 <= deepest <= h). Throws Error otherwise.
  FiniteDepthRemainder(double K, double depth, double reach, double deepest);

  double free_surface_wavenumber() const noexcept { return K_; }
  double depth() const noexcept { return h_; }
  // k0 (k0 tanh k0 h = K); +inf for K = inf.
  double propagating_wavenumber() const noexcept { return k0_; }
  const std::vector<FiniteDepthNode>& nodes() const noexcept { return nodes_; }
  // How many of nodes() are the grid's (with real weights).
  std::size_t grid_nodes() const noexcept { return grid_nodes_; }
  // c: the constant part of dG (from the regulariser).
  double constant() const noexcept { return constant_; }
  // gamma_0 of (2): G -> i gamma_0 C0(z) C0(zeta) e^{-i k0 |y - eta|} far from the
  // source (0 for K = inf).
  double far_field_coefficient() const noexcept { return gamma0_; }

  // dG and its gradient in the field point, from the nodes (tests, one-off use).
  GreenValue operator()(const Point2& field, const Point2& source) const;

 private:
  double K_ = 0.0, h_ = 0.0, k0_ = 0.0, constant_ = 0.0, gamma0_ = 0.0;
  std::size_t grid_nodes_ = 0;
  std::vector<FiniteDepthNode> nodes_;
};

// G(p, q) of (3), the whole finite-depth Green function with its gradient, from
// deep_water_green, ln r_b and FiniteDepthRemainder (tests, one-off use).
GreenValue finite_depth_green(const Point2& field, const Point2& source, double K, double depth);

// G(p, q) by the eigenfunction series (1) with `modes` evanescent terms, for
// |y - eta| > 0 (at |y - eta| >= h/5, 60 modes give 1e-15 of the leading term).
GreenValue finite_depth_green_series(const Point2& field, const Point2& source, double K, double depth,
                                     int modes);

}  // namespace seastrip
