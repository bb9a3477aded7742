#include "seastrip/section/lewis.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <boost/math/quadrature/gauss.hpp>
#include <cmath>
#include <fmt/format.h>
#include <limits>
#include <mutex>
#include <numbers>

#include "seastrip/core/error.hpp"
#include "seastrip/section/close_fit.hpp"
#include "seastrip/section/exponential_integral.hpp"
#include "seastrip/section/vector_clones.hpp"

namespace seastrip {
namespace {

using cd = std::complex<double>;
constexpr double pi = std::numbers::pi;
constexpr cd I{0.0, 1.0};

// ---------------------------------------------------------------------------
// Conformality of the Lewis map.
//
// dQ/dvarsigma = M_s (1 + a1 varsigma^-2 - 3 a3 varsigma^-4) vanishes where
// t = varsigma^-2 solves -3 a3 t^2 + a1 t + 1 = 0. The map is one to one on the
// fluid (|varsigma| >= 1) iff both roots have |t| > 1:
//  - a3 > 0: real roots of opposite sign; outside [-1, 1] iff the quadratic is
//    positive at t = +-1, i.e. a3 < (1 - |a1|) / 3;
//  - a3 < 0: for |a1| < 1 the roots are complex with |t|^2 = -1/(3 a3), > 1 iff
//    a3 > -1/3 (real roots inside the unit disc would need a1^2 > 4).
// Eliminating a1 with eq. 7.93 these two limits are exactly the two bounds of
// eq. 7.95 (a3 = -1/3 is where 9 - 2 c1 = 0, the square root of eq. 7.92 dies).
// At either limit the contour has a cusp (a re-entrant corner) and beyond it
// loops through itself.
// ---------------------------------------------------------------------------
bool conformal(double a1, double a3) { return a3 > -1.0 / 3.0 && a3 < (1.0 - std::abs(a1)) / 3.0; }

LewisForm make_form(double breadth, double draft, double sigma) {
  LewisForm f;
  f.breadth = breadth;
  f.draft = draft;
  f.area_coefficient = sigma;
  const double h0 = breadth / (2.0 * draft);
  f.half_breadth_draft_ratio = h0;
  // Journee & Massie (2001) eqs. 7.91-7.93.
  const double r = (h0 - 1.0) / (h0 + 1.0);
  const double c1 = 3.0 + 4.0 * sigma / pi + (1.0 - 4.0 * sigma / pi) * r * r;
  f.a3 = (-c1 + 3.0 + std::sqrt(std::max(0.0, 9.0 - 2.0 * c1))) / c1;
  f.a1 = r * (f.a3 + 1.0);
  f.scale = breadth / (2.0 * (1.0 + f.a1 + f.a3));  // eq. 7.90
  return f;
}

// Gauss-Legendre nodes on the port half, theta in [0, pi/2]; the integrands
// (potentials times contour derivatives) are analytic in theta, so the rule
// converges exponentially. 96 nodes give the force integrals to ~1e-12 and at
// least twice as many collocation equations as unknowns up to 40 multipoles;
// the second pass (up to 70 multipoles, see solve_state) uses 160.
constexpr unsigned coarse_nodes = 96, fine_nodes = 160;

struct Node {
  double theta = 0.0, weight = 0.0;
  cd varsigma;          // e^{i theta}
  double u = 0.0, y = 0.0;    // dimensionless (/M_s): u = -z depth, y to port
  double du = 0.0, dy = 0.0;  // d/dtheta
};

template <unsigned node_count>
std::vector<Node> make_nodes(const LewisForm& f) {
  using rule = boost::math::quadrature::gauss<double, node_count>;
  const auto& x = rule::abscissa();
  const auto& w = rule::weights();
  std::vector<Node> nodes;
  nodes.reserve(node_count);
  auto add = [&](double xi, double wi) {
    Node n;
    n.theta = 0.25 * pi * (1.0 + xi);
    n.weight = 0.25 * pi * wi;
    n.varsigma = std::polar(1.0, n.theta);
    const double s1 = std::sin(n.theta), c1 = std::cos(n.theta);
    const double s3 = std::sin(3.0 * n.theta), c3 = std::cos(3.0 * n.theta);
    n.u = (1.0 - f.a1) * c1 + f.a3 * c3;
    n.y = (1.0 + f.a1) * s1 - f.a3 * s3;
    n.du = -(1.0 - f.a1) * s1 - 3.0 * f.a3 * s3;
    n.dy = (1.0 + f.a1) * c1 - 3.0 * f.a3 * c3;
    nodes.push_back(n);
  };
  for (std::size_t i = 0; i < x.size(); ++i) {
    add(x[i], w[i]);
    if (x[i] != 0.0) add(-x[i], w[i]);
  }
  return nodes;
}

// ---------------------------------------------------------------------------
// Basis functions. Each is a real harmonic function phi = Re g(Q) with stream
// function psi = Im g(Q) (Cauchy-Riemann in (u, y): phi_u = psi_y, phi_y = -psi_u;
// along the contour from keel to waterline d psi/ds = d phi/dn with n pointing
// into the fluid). Free-surface condition (deep water, z up, e^{i omega t}):
// phi_z = K phi, i.e. d phi/du = -K phi at u = 0; in the varsigma plane on the
// line varsigma = i s it reads d phi/d Re(varsigma) = -K Q'(i s) phi with
// Q'(i s) = M_s (1 - a1/s^2 - 3 a3/s^4). Matching powers of s gives the
// multipoles (all lengths / M_s, K~ = K M_s):
//  heave (even in y), m >= 1:
//   varsigma^-2m + K~ [varsigma^-(2m-1)/(2m-1) + a1 varsigma^-(2m+1)/(2m+1) - 3 a3 varsigma^-(2m+3)/(2m+3)]
//  sway/roll (odd in y), m >= 1: i times
//   varsigma^-(2m+1) + K~ [varsigma^-2m/(2m) + a1 varsigma^-(2m+2)/(2m+2) - 3 a3 varsigma^-(2m+4)/(2m+4)]
// (Tasai's forms; for a1 = a3 = 0 Ursell's 1949 cos(2m theta)/r^2m + ...).
//
// The wave terms sit at the origin of the physical plane. With
//   G(Q) = PV int_0^inf e^{-k Q}/(k - K) dk = conj(e^{K w} [E1(K w) + i pi]),
//   w = z + i y (y >= 0),
// (substitute t = k - K, s = -t w; the straight path through s = 0 is the
// principal value, which is the principal-branch E1 plus i pi), the heave
// source potential is Re G = PV int e^{kz} cos(ky)/(k - K) dk and the
// standing wave Re(pi e^{-K Q}) = pi e^{Kz} cos(Ky). Far away Re G ->
// -pi e^{Kz} sin(K|y|), so Re(pi e^{-KQ}) + i Re G -> pi e^{Kz} e^{-iK|y|}: an
// outgoing wave for e^{i omega t}. The sway dipole is the y-derivative kind:
// Re[i (1/Q + K G)] = PV int k e^{kz} sin(ky)/(k - K) dk -> pi K e^{Kz} cos(Ky),
// with the standing wave Re(i pi K e^{-KQ}) = pi K e^{Kz} sin(Ky); the outgoing
// combination is dipole - i standing -> pi K e^{Kz} e^{-iKy} (y > 0).
// ---------------------------------------------------------------------------

struct WaveTerms {
  cd standing;  // pi e^{-K Q}
  cd source;    // G(Q)
};

WaveTerms wave_terms(double K, const Node& n) {
  // w = z + i y with y >= +0, so that on the keel (y = 0) E1 is taken from
  // above the cut, as the formula for G requires.
  const cd kw(-K * n.u, std::max(K * n.y, 0.0));
  const cd F = scaled_exponential_integral_e1(kw) + I * pi * std::exp(kw);
  const cd Q(n.u, n.y);
  return {pi * std::exp(-K * Q), std::conj(F)};
}

// x -= tau v (v^T x) with v = [1; essential] (count entries of x, count - 1 of
// essential): one Householder reflection of the least squares below, compiled
// for the vector extensions. The dot product in eight partial sums, each in a
// vector lane (the sums combined in a fixed order: every clone rounds alike);
// Eigen's dot and update, on the SSE2 baseline, ran two lanes wide and were a
// third of an S-175 Lewis run.
SEASTRIP_VECTOR_CLONES void householder_reflect(double* __restrict x, const double* __restrict essential, double tau,
                                                Eigen::Index count) {
  const Eigen::Index len = count - 1;
  double* __restrict rest = x + 1;
  double partial[8] = {};
  Eigen::Index i = 0;
  for (; i + 8 <= len; i += 8)
    for (int l = 0; l < 8; ++l) partial[l] += essential[i + l] * rest[i + l];
  for (; i < len; ++i) partial[0] += essential[i] * rest[i];
  const double dot = ((partial[0] + partial[1]) + (partial[2] + partial[3])) +
                     ((partial[4] + partial[5]) + (partial[6] + partial[7]));
  const double w = tau * (x[0] + dot);
  x[0] -= w;
  for (i = 0; i < len; ++i) rest[i] -= w * essential[i];
}

// Least-squares fit of one symmetry class, min || C a + Psi_k p - b || over the
// complex wave strength C and multipole strengths p, with the real stream-function
// columns Psi (constant and multipoles), one complex wave column a and real
// right-hand sides b. One unpivoted Householder QR of Psi serves every
// truncation k: Psi_k = Q_k R_k with R_k the leading block, so projecting out
// Psi_k costs O(k) per vector and C = (P a)^H (P b) / |P a|^2, p = R_k^-1 Q_k^T (b - a C).
// (The multipole columns are near-orthogonal trigonometric functions on the
// contour, so no pivoting is needed.) Real arithmetic throughout: the complex
// unknowns come only from the one complex column.
//
// The QR is built a column at a time (left-looking: a new column first takes
// the reflections of the columns before it, then gets its own). Reflection j
// and column j of R are made from columns 0..j alone, so the leading k
// columns' factors are those of the whole basis and the truncation loop
// factors only the multipoles it reaches: typically 16-40 of the 40 (or 42-70
// of the 70) a pass allows, at 2 n k^2 flops for k columns on n nodes.
// Reflection j acts on rows j.. only, so the first j + 1 entries of Q^T a
// and Q^T b are final once column j is in.
class ClassFit {
 public:
  ClassFit(Eigen::Index capacity, const Eigen::VectorXcd& wave, const Eigen::MatrixXd& rhs)
      : qr_(wave.size(), capacity), tau_(capacity), projected_(wave.size(), 2 + rhs.cols()), gain_(3, capacity) {
    projected_.col(0) = wave.real();
    projected_.col(1) = wave.imag();
    projected_.rightCols(rhs.cols()) = rhs;
    wave_norm2_ = wave.squaredNorm();
    wave_dot_rhs_ = wave.adjoint() * rhs.cast<cd>();
  }

  Eigen::Index columns() const { return columns_; }

  // Appends the next column of Psi and factors it; `integrals` are the three
  // contour integrals of the same basis function's potential.
  void add_column(const Eigen::Ref<const Eigen::VectorXd>& column, const Eigen::Vector3d& integrals) {
    const Eigen::Index n = qr_.rows(), j = columns_;
    auto a = qr_.col(j);
    a = column;
    for (Eigen::Index i = 0; i < j; ++i) reflect(i, a.tail(n - i));
    // Householder vector v = [1; essential] of a(j..) with H a(j..) = beta e_1
    // (the convention of Eigen's makeHouseholder, which the QR used before).
    const double c0 = a(j);
    const double tail_norm2 = a.tail(n - j - 1).squaredNorm();
    double beta = c0, tau = 0.0;
    if (tail_norm2 > std::numeric_limits<double>::min()) {
      beta = std::sqrt(c0 * c0 + tail_norm2);
      if (c0 >= 0.0) beta = -beta;
      a.tail(n - j - 1) /= c0 - beta;
      tau = (beta - c0) / beta;
    } else {
      a.tail(n - j - 1).setZero();
    }
    a(j) = beta;
    tau_(j) = tau;
    for (Eigen::Index c = 0; c < projected_.cols(); ++c) reflect(j, projected_.col(c).tail(n - j));
    // G R = J (J the integrals, one column per basis function) by forward
    // substitution: column j of G needs columns 0..j of J and R only.
    gain_.col(j) = (integrals - gain_.leftCols(j) * qr_.col(j).head(j)) / beta;
    ++columns_;
  }

  // The wave strength C with the first k columns for right-hand side j.
  cd wave_strength(Eigen::Index k, Eigen::Index j) const {
    const auto ar = projected_.col(0).head(k), ai = projected_.col(1).head(k), b = projected_.col(2 + j).head(k);
    const cd at_b(ar.dot(b), -ai.dot(b));  // (Q_k^T a)^H (Q_k^T b)
    const double at_norm2 = ar.squaredNorm() + ai.squaredNorm();
    return (wave_dot_rhs_(j) - at_b) / (wave_norm2_ - at_norm2);
  }

  // J_k p for the multipole strengths p of solve(k, j, C, p), without p:
  // J_k R_k^-1 = G_k, so J_k p = G_k Q_k^T (b - a C), O(k) per truncation
  // instead of the two triangular solves.
  Eigen::Vector3cd multipole_integrals(Eigen::Index k, Eigen::Index j, cd C) const {
    const auto ar = projected_.col(0).head(k), ai = projected_.col(1).head(k), b = projected_.col(2 + j).head(k);
    const auto G = gain_.leftCols(k);
    const Eigen::Vector3d re = G * (b - ar * C.real() + ai * C.imag()), im = G * (-ar * C.imag() - ai * C.real());
    return re.cast<cd>() + I * im.cast<cd>();
  }

  // Solution with the first k columns of Psi for right-hand side j (k <= columns()).
  void solve(Eigen::Index k, Eigen::Index j, cd& C, Eigen::VectorXcd& p) const {
    const auto ar = projected_.col(0).head(k), ai = projected_.col(1).head(k), b = projected_.col(2 + j).head(k);
    C = wave_strength(k, j);
    const auto R = qr_.topLeftCorner(k, k).triangularView<Eigen::Upper>();
    const Eigen::VectorXd pr = R.solve(b - ar * C.real() + ai * C.imag());
    const Eigen::VectorXd pi_ = R.solve(-ar * C.imag() - ai * C.real());
    p = pr.cast<cd>() + I * pi_.cast<cd>();
  }

 private:
  // x -= tau_i v_i (v_i^T x) for the reflection of column i, x = rows i.. of a vector.
  // (x: a column segment, contiguous.)
  template <typename Segment>
  void reflect(Eigen::Index i, Segment&& x) const {
    householder_reflect(x.data(), qr_.col(i).data() + qr_.rows() - (x.size() - 1), tau_(i), x.size());
  }

  Eigen::MatrixXd qr_;          // R above the diagonal, the essential parts of the reflections below
  Eigen::VectorXd tau_;
  Eigen::MatrixXd projected_;   // Q^T [Re a, Im a, b], final in rows < columns_
  Eigen::MatrixXd gain_;       // G = J R^-1 (3 x columns), J the basis functions' contour integrals
  Eigen::Index columns_ = 0;
  double wave_norm2_ = 0.0;
  Eigen::RowVectorXcd wave_dot_rhs_;
};

// Everything the solver produces at one frequency.
struct State {
  LewisRadiation radiation;
  std::vector<Node> nodes;
  Eigen::VectorXcd phi2, phi3, phi4;  // dimensionless unit-velocity potentials at the nodes
};

// One truncation: its wave strengths and radiation coefficients (the
// multipole strengths are solved for only where potentials are kept).
struct Strengths {
  int multipoles = 0;
  cd C2, C3, C4;
  LewisRadiation radiation;
};

// One pass with at most `cap` multipoles, starting the truncation at `start`.
State solve_stage(const LewisForm& f, double omega, const Environment& env, const UrsellTasaiOptions& opt, int cap,
                  int start) {
  if (!(omega > 0.0) || !std::isfinite(omega)) throw Error(fmt::format("Ursell-Tasai: omega must be > 0, got {}", omega));
  if (!env.deep_water())
    throw Error(fmt::format("Ursell-Tasai: the multipole solution is for deep water (depth {} m given); the Lewis "
                            "section model solves finite depth by close-fit on the Lewis contour",
                            env.depth));
  if (!(f.scale > 0.0)) throw Error("Ursell-Tasai: Lewis form has no size");
  if (!conformal(f.a1, f.a3))
    throw Error(fmt::format("Ursell-Tasai: Lewis form a1 = {}, a3 = {} is not conformal", f.a1, f.a3));
  const int max_m = cap;
  const int step = std::max(opt.step, 1);

  const std::vector<Node> nodes = cap <= 40 ? make_nodes<coarse_nodes>(f) : make_nodes<fine_nodes>(f);
  const auto rows = static_cast<Eigen::Index>(nodes.size());
  const double Ms = f.scale;
  const double K = omega * omega / env.g * Ms;  // K~ = K M_s
  const double a1 = f.a1, a3 = f.a3;

  // Wave terms and body conditions at the nodes; the multipole columns follow
  // on demand (add_multipoles): symmetric class columns = multipoles 1..m,
  // antisymmetric = constant, multipoles 1..m.
  Eigen::VectorXcd sym_wave_phi(rows), sym_wave_psi(rows), anti_wave_phi(rows), anti_wave_psi(rows);
  Eigen::MatrixXd sym_rhs(rows, 1), anti_rhs(rows, 2);
  // Powers varsigma^-n = e^{-i n theta} on |varsigma| = 1, one column per n,
  // made up to the highest a multipole needs (2m + 4); the product written out:
  // std::complex's carries the __muldc3 NaN branch.
  Eigen::ArrayXXd power_re(rows, 2 * max_m + 5), power_im(rows, 2 * max_m + 5);
  Eigen::ArrayXd v_re(rows), v_im(rows);
  for (Eigen::Index i = 0; i < rows; ++i) {
    const Node& n = nodes[static_cast<std::size_t>(i)];
    const WaveTerms wt = wave_terms(K, n);
    const cd Q(n.u, n.y);
    sym_wave_phi(i) = wt.standing.real() + I * wt.source.real();
    sym_wave_psi(i) = wt.standing.imag() + I * wt.source.imag();
    const cd dipole = I * (1.0 / Q + K * wt.source);
    const cd standing_dipole = I * K * wt.standing;
    anti_wave_phi(i) = dipole.real() - I * standing_dipole.real();
    anti_wave_psi(i) = dipole.imag() - I * standing_dipole.imag();
    v_re(i) = n.varsigma.real();
    v_im(i) = -n.varsigma.imag();
    // Body conditions on the stream function (unit velocities; see lewis.hpp):
    // heave psi = -y, sway psi = z = -u (+ const), roll psi = -r^2/2 (+ const).
    sym_rhs(i, 0) = -n.y;
    anti_rhs(i, 0) = -n.u;
    anti_rhs(i, 1) = -0.5 * (n.u * n.u + n.y * n.y);
  }
  power_re.col(0).setOnes();
  power_im.col(0).setZero();
  Eigen::Index powers = 1;

  // The three contour integrals int phi du, int phi dy, int phi d(r^2/2) over the
  // port half (dimensionless) are linear in the strengths: integrate each basis
  // function once.
  Eigen::MatrixXd weights(3, rows);
  for (Eigen::Index i = 0; i < rows; ++i) {
    const Node& n = nodes[static_cast<std::size_t>(i)];
    weights(0, i) = n.weight * n.du;
    weights(1, i) = n.weight * n.dy;
    weights(2, i) = n.weight * (n.u * n.du + n.y * n.dy);
  }
  const Eigen::Vector3cd sym_wave_int = weights.cast<cd>() * sym_wave_phi;
  const Eigen::Vector3cd anti_wave_int = weights.cast<cd>() * anti_wave_phi;

  ClassFit sym_fit(max_m, sym_wave_psi, sym_rhs), anti_fit(1 + max_m, anti_wave_psi, anti_rhs);
  Eigen::MatrixXd sym_phi(rows, max_m), anti_phi(rows, 1 + max_m);
  anti_phi.col(0).setZero();  // the constant stream function: no potential
  anti_fit.add_column(Eigen::VectorXd::Ones(rows), Eigen::Vector3d::Zero());
  int multipoles = 0;
  Eigen::ArrayXd sym_psi(rows), anti_psi(rows);
  // Multipoles up to m in both classes (Tasai's forms above), 1 / (2m + j)
  // multiplied rather than divided (the divisions were a third of a solve).
  auto add_multipoles = [&](int m) {
    for (; powers <= 2 * m + 4; ++powers) {
      const auto pr = power_re.col(powers - 1), pi_ = power_im.col(powers - 1);
      power_re.col(powers) = pr * v_re - pi_ * v_im;
      power_im.col(powers) = pr * v_im + pi_ * v_re;
    }
    for (int mm = multipoles + 1; mm <= m; ++mm) {
      const Eigen::Index m2 = 2 * mm;
      std::array<double, 6> q{};  // q[j + 1] = 1 / (2m + j)
      for (int j = -1; j <= 4; ++j) q[static_cast<std::size_t>(j + 1)] = 1.0 / (2.0 * mm + j);
      auto term = [&](const Eigen::ArrayXXd& p, Eigen::Index first, std::size_t qi) {
        return p.col(first) + K * (p.col(first - 1) * q[qi] + a1 * q[qi + 2] * p.col(first + 1) -
                                   3.0 * a3 * q[qi + 4] * p.col(first + 3));
      };
      // symmetric: varsigma^-2m + K~ [...]; antisymmetric: i (varsigma^-(2m+1) + K~ [...]).
      sym_phi.col(mm - 1) = term(power_re, m2, 0).matrix();
      sym_psi = term(power_im, m2, 0);
      anti_phi.col(mm) = -term(power_im, m2 + 1, 1).matrix();
      anti_psi = term(power_re, m2 + 1, 1);
      sym_fit.add_column(sym_psi.matrix(), weights * sym_phi.col(mm - 1));
      anti_fit.add_column(anti_psi.matrix(), weights * anti_phi.col(mm));
    }
    multipoles = std::max(multipoles, m);
  };

  const double rho = env.rho;
  auto strengths_with = [&](int m) {
    add_multipoles(m);
    Strengths s;
    s.multipoles = m;
    s.C3 = sym_fit.wave_strength(m, 0);
    s.C2 = anti_fit.wave_strength(1 + m, 0);
    s.C4 = anti_fit.wave_strength(1 + m, 1);
    const Eigen::Vector3cd i3 = s.C3 * sym_wave_int + sym_fit.multipole_integrals(m, 0, s.C3);
    const Eigen::Vector3cd i2 = s.C2 * anti_wave_int + anti_fit.multipole_integrals(1 + m, 0, s.C2);
    const Eigen::Vector3cd i4 = s.C4 * anti_wave_int + anti_fit.multipole_integrals(1 + m, 1, s.C4);
    // a_ij = -rho Re int phi_j n_i ds, b_ij = rho omega Im int phi_j n_i ds over
    // the whole contour (n into the fluid); on the port half n_y ds = dz = -M_s du,
    // n_z ds = -M_s dy, n_4 ds = -d(r^2/2), and both halves contribute alike.
    LewisRadiation& r = s.radiation;
    SectionCoefficients& c = r.coefficients;
    c.omega = omega;
    const double M2 = Ms * Ms, M3 = M2 * Ms, M4 = M2 * M2;
    c.a33 = 2.0 * rho * M2 * i3(1).real();
    c.b33 = -2.0 * rho * omega * M2 * i3(1).imag();
    c.a22 = 2.0 * rho * M2 * i2(0).real();
    c.b22 = -2.0 * rho * omega * M2 * i2(0).imag();
    c.a44 = 2.0 * rho * M4 * i4(2).real();
    c.b44 = -2.0 * rho * omega * M4 * i4(2).imag();
    c.a24 = 2.0 * rho * M3 * i4(0).real();
    c.b24 = -2.0 * rho * omega * M3 * i4(0).imag();
    r.a42 = 2.0 * rho * M3 * i2(2).real();
    r.b42 = -2.0 * rho * omega * M3 * i2(2).imag();
    // Far field: heave phi -> M_s C pi e^{Kz} e^{-iK|y|} per unit velocity, so the
    // wave per unit displacement is (omega^2/g) M_s pi |C| = K~ pi |C|; sway and
    // roll carry the dipole's extra factor pi K~.
    r.heave_wave_ratio = K * pi * std::abs(s.C3);
    r.sway_wave_ratio = K * K * pi * std::abs(s.C2);
    r.roll_wave_ratio = Ms * K * K * pi * std::abs(s.C4);
    r.multipoles = m;
    return s;
  };
  // Real basis times complex strengths as two real products (a cast to complex
  // makes Eigen build a complex copy of the basis).
  auto combine = [](cd C, const Eigen::VectorXcd& wave, const auto& basis, const Eigen::VectorXcd& strengths) {
    Eigen::VectorXcd out = C * wave;
    out.real() += basis * strengths.real();
    out.imag() += basis * strengths.imag();
    return out;
  };
  // The multipole strengths themselves only for the truncations whose
  // potentials are kept.
  auto potentials = [&](const Strengths& s, State& out) {
    const Eigen::Index m = s.multipoles;
    cd C2, C3, C4;
    Eigen::VectorXcd p2, p3, p4;
    sym_fit.solve(m, 0, C3, p3);
    anti_fit.solve(1 + m, 0, C2, p2);
    anti_fit.solve(1 + m, 1, C4, p4);
    out.phi3 = combine(C3, sym_wave_phi, sym_phi.leftCols(m), p3);
    out.phi2 = combine(C2, anti_wave_phi, anti_phi.leftCols(1 + m), p2);
    out.phi4 = combine(C4, anti_wave_phi, anti_phi.leftCols(1 + m), p4);
  };

  // Adaptive truncation: relative change against the size of each mode's
  // coefficients (a and b/omega), with a floor of 1e-3 of the natural scale
  // rho M_s^(2,3,4) so that identically vanishing ones (a circle's roll) do not
  // stall on round-off.
  auto change = [&](const LewisRadiation& p0, const LewisRadiation& q0) {
    const SectionCoefficients &x = p0.coefficients, &y = q0.coefficients;
    auto rel = [&](double a0, double b0, double a1_, double b1_, double floor) {
      const double scale = std::max({std::abs(a1_), std::abs(b1_) / omega, floor});
      return std::max(std::abs(a1_ - a0), std::abs(b1_ - b0) / omega) / scale;
    };
    const double M2 = rho * Ms * Ms;
    return std::max({rel(x.a22, x.b22, y.a22, y.b22, 1e-3 * M2), rel(x.a33, x.b33, y.a33, y.b33, 1e-3 * M2),
                     rel(x.a44, x.b44, y.a44, y.b44, 1e-3 * M2 * Ms * Ms),
                     rel(x.a24, x.b24, y.a24, y.b24, 1e-3 * M2 * Ms)});
  };

  // Truncation error. The multipoles are analytic at the waterline point but the
  // potential is not: where the body meets the free surface at a right angle the
  // free-surface condition leaves terms like K r^2 log r (as for Ursell's
  // circle), so the series converges only algebraically; measured on the
  // semicircle the error falls as 1/M^2 (M multipoles; report and
  // test_lewis_radiation.cpp). Each value is therefore Richardson-extrapolated
  // from M and M/2 multipoles, E(M) = (4 v(M) - v(M/2)) / 3, which gains about
  // two orders of magnitude, and the truncation stops when E changes by less than
  // the tolerance from M - step to M.
  std::vector<Strengths> plain(static_cast<std::size_t>(max_m) + 1);
  std::vector<bool> have(plain.size(), false);
  auto plain_at = [&](int mm) -> const Strengths& {
    const auto idx = static_cast<std::size_t>(mm);
    if (!have[idx]) {
      plain[idx] = strengths_with(mm);
      have[idx] = true;
    }
    return plain[idx];
  };
  auto mix = [](double x, double y) { return (4.0 * x - y) / 3.0; };
  auto extrapolated = [&](int mm) {
    const LewisRadiation& p0 = plain_at(mm).radiation;
    if (!opt.extrapolate) return p0;
    const LewisRadiation& q0 = plain_at(std::max(mm / 2, 1)).radiation;
    LewisRadiation r = p0;
    SectionCoefficients& c = r.coefficients;
    const SectionCoefficients &x = p0.coefficients, &y = q0.coefficients;
    c.a22 = mix(x.a22, y.a22), c.b22 = mix(x.b22, y.b22);
    c.a33 = mix(x.a33, y.a33), c.b33 = mix(x.b33, y.b33);
    c.a44 = mix(x.a44, y.a44), c.b44 = mix(x.b44, y.b44);
    c.a24 = mix(x.a24, y.a24), c.b24 = mix(x.b24, y.b24);
    r.a42 = mix(p0.a42, q0.a42), r.b42 = mix(p0.b42, q0.b42);
    r.sway_wave_ratio = mix(p0.sway_wave_ratio, q0.sway_wave_ratio);
    r.heave_wave_ratio = mix(p0.heave_wave_ratio, q0.heave_wave_ratio);
    r.roll_wave_ratio = mix(p0.roll_wave_ratio, q0.roll_wave_ratio);
    return r;
  };

  int m = std::min(start, max_m);
  LewisRadiation best = extrapolated(m);
  while (m < max_m) {
    const int m_next = std::min(m + step, max_m);
    LewisRadiation next = extrapolated(m_next);
    const double d = change(best, next);
    best = next;
    best.last_change = d;
    m = m_next;
    if (d < opt.tolerance) {
      best.converged = true;
      break;
    }
  }
  State st;
  st.radiation = best;
  potentials(plain_at(m), st);
  if (opt.extrapolate) {
    State half;
    potentials(plain_at(std::max(m / 2, 1)), half);
    st.phi2 = (4.0 * st.phi2 - half.phi2) / 3.0;
    st.phi3 = (4.0 * st.phi3 - half.phi3) / 3.0;
    st.phi4 = (4.0 * st.phi4 - half.phi4) / 3.0;
  }
  st.nodes = nodes;
  return st;
}

// Most forms converge within 40 multipoles; the QR of the whole basis is the
// main cost, so a first pass takes at most 40 and only a form that needs more
// (extreme H0, where a zero of dQ/dvarsigma comes close to the unit circle)
// pays for the full basis.
State solve_state(const LewisForm& f, double omega, const Environment& env, const UrsellTasaiOptions& opt) {
  constexpr int first_pass = 40;
  const int full = std::min(std::max({opt.max_multipoles, opt.min_multipoles, 2}), 70);
  const int start = std::min(std::max(opt.min_multipoles, 2), full);
  const int cap = std::min(full, std::max(first_pass, start));
  State st = solve_stage(f, omega, env, opt, cap, start);
  if (!st.radiation.converged && full > cap) st = solve_stage(f, omega, env, opt, full, cap);
  return st;
}

// The solved section: radiation coefficients plus the unit-velocity potentials
// on the contour nodes, from which the wave force of any heading follows.
class LewisSolution final : public SectionSolution {
 public:
  LewisSolution(const LewisForm& form, State state, const Environment& env) : env_(env) {
    const double Ms = form.scale;
    coefficients_ = state.radiation.coefficients;
    warnings_ = form.warnings;
    if (!state.radiation.converged)
      warnings_.push_back(fmt::format(
          "Ursell-Tasai: multipole series not converged at omega = {:.4g} rad/s (K M_s = {:.3g}) with {} multipoles; "
          "last relative change {:.2g}",
          coefficients_.omega, coefficients_.omega * coefficients_.omega / env.g * Ms, state.radiation.multipoles,
          state.radiation.last_change));
    nodes_.reserve(state.nodes.size());
    for (std::size_t i = 0; i < state.nodes.size(); ++i) {
      const Node& n = state.nodes[i];
      const auto j = static_cast<Eigen::Index>(i);
      NodeData d;
      d.y = Ms * n.y;
      d.z = -Ms * n.u;
      d.w_dy = n.weight * Ms * n.dy;
      d.w_dz = -n.weight * Ms * n.du;
      d.w_dr = n.weight * Ms * Ms * (n.u * n.du + n.y * n.dy);
      d.phi2 = Ms * state.phi2(j);
      d.phi3 = Ms * state.phi3(j);
      d.phi4 = Ms * Ms * state.phi4(j);
      nodes_.push_back(d);
    }
  }

  const SectionCoefficients& coefficients() const override { return coefficients_; }
  std::vector<std::string> warnings() const override { return warnings_; }

  // Froude-Krylov: F_j = -int p n_j ds with the incident pressure
  // p = rho g e^{kz} e^{-i k y sin(beta)} per unit amplitude, over both halves of
  // the Lewis contour. Diffraction in the Salvesen-Tuck-Faltinsen (1970) form:
  // by Green's theorem between the diffraction potential and the radiation
  // potential phi_j (unit velocity), F_j^D = i omega rho int phi_j d phi_7/dn ds
  // = -i omega rho int phi_j d phi_0/dn ds, and with the incident potential
  // phi_0 = (i g/omega) e^{kz - i k y sin(beta)} (x = 0),
  //   F_j^D = omega^2 rho int phi_j e^{kz - i k y sin(beta)} (n_z - i sin(beta) n_y) ds.
  // Exact in beam seas (the 2D Haskind relation); for other headings it is STF's
  // slender-body approximation (2D diffraction potential at the wave frequency).
  SectionWaveForce wave_force(double heading_rad) const override {
    return wave_force_at_speed(heading_rad, coefficients_.omega);
  }

  // With forward speed (STF 1970 sec. 3) the radiation potentials are those of
  // the encounter frequency omega_e = coefficients().omega and the incident wave
  // has its own omega_0, k_0 = omega_0^2/g: the pressure of the diffraction
  // potential oscillates at omega_e while its normal velocity comes from the
  // wave, so omega^2 above becomes omega_e omega_0 (STF's rho omega_0 times their
  // unit-displacement potential, i.e. omega_e times ours per unit velocity).
  SectionWaveForce wave_force_at_speed(double heading_rad, double wave_frequency) const override {
    const double factor = coefficients_.omega * wave_frequency * env_.rho;
    return node_wave_force(heading_rad, wave_frequency, factor, 1.0, [this](std::size_t i) {
      return std::array<cd, 3>{nodes_[i].phi2, nodes_[i].phi3, nodes_[i].phi4};
    });
  }

  // Solutions of one form share its contour's nodes (the quadrature does not
  // depend on the frequency): the incident wave and the Froude-Krylov force are
  // taken there once, the diffraction from the weighted sum of the potentials
  // (each times its omega_e omega_0 rho).
  SectionWaveForce weighted_wave_force_at_speed(std::span<const WeightedSolution> stencil, double heading_rad,
                                                double wave_frequency) const override {
    std::vector<const LewisSolution*> same;
    std::vector<double> weight;
    double froude_krylov_weight = 0.0;
    for (const WeightedSolution& n : stencil) {
      const auto* l = dynamic_cast<const LewisSolution*>(n.solution);
      if (!l || !l->on_the_same_nodes(*this))
        return SectionSolution::weighted_wave_force_at_speed(stencil, heading_rad, wave_frequency);
      same.push_back(l);
      weight.push_back(n.diffraction_weight * l->coefficients_.omega * wave_frequency * env_.rho);
      froude_krylov_weight += n.froude_krylov_weight;
    }
    return node_wave_force(heading_rad, wave_frequency, 1.0, froude_krylov_weight, [&](std::size_t i) {
      std::array<cd, 3> sum{};
      for (std::size_t n = 0; n < same.size(); ++n) {
        const NodeData& d = same[n]->nodes_[i];
        sum[0] += weight[n] * d.phi2;
        sum[1] += weight[n] * d.phi3;
        sum[2] += weight[n] * d.phi4;
      }
      return sum;
    });
  }

 private:
  // The node loop of the wave force: potential(i) gives the potentials (sway,
  // heave, roll) at port node i, taken times factor; the Froude-Krylov force
  // comes times froude_krylov_weight.
  template <class Potential>
  SectionWaveForce node_wave_force(double heading_rad, double wave_frequency, double factor,
                                   double froude_krylov_weight, const Potential& potential) const {
    const double omega = wave_frequency;
    const double k = omega * omega / env_.g;
    const double sb = std::sin(heading_rad);
    const double q = k * sb;
    const double rho = env_.rho;
    SectionWaveForce f;
    for (std::size_t i = 0; i < nodes_.size(); ++i) {
      const NodeData& n = nodes_[i];
      const std::array<cd, 3> phi = potential(i);
      // e^{kz - i q y} on the port side; the starboard node (-y) has the
      // conjugate phase: one exp and one sincos per node, not two complex exps.
      const double amplitude = std::exp(k * n.z), c = std::cos(q * n.y), s = std::sin(q * n.y);
      for (const double side : {1.0, -1.0}) {
        const cd e(amplitude * c, -side * amplitude * s);
        // Normals (into the fluid) times ds on this side: n_y flips, n_z does not,
        // n_4 = y n_z - z n_y flips.
        const double ny = side * n.w_dz, nz = -n.w_dy, n4 = -side * n.w_dr;
        const cd phi2 = side * phi[0], phi3 = phi[1], phi4 = side * phi[2];
        f.froude_krylov[section_mode::sway] -= rho * env_.g * e * ny;
        f.froude_krylov[section_mode::heave] -= rho * env_.g * e * nz;
        f.froude_krylov[section_mode::roll] -= rho * env_.g * e * n4;
        const cd w = factor * e * (nz - I * sb * ny);
        f.diffraction[section_mode::sway] += w * phi2;
        f.diffraction[section_mode::heave] += w * phi3;
        f.diffraction[section_mode::roll] += w * phi4;
      }
    }
    if (froude_krylov_weight != 1.0)
      for (cd& x : f.froude_krylov) x *= froude_krylov_weight;
    return f;
  }
  // The same contour nodes (the same form, so the same quadrature).
  bool on_the_same_nodes(const LewisSolution& other) const {
    if (other.nodes_.size() != nodes_.size() || other.env_.rho != env_.rho || other.env_.g != env_.g) return false;
    for (std::size_t i = 0; i < nodes_.size(); ++i) {
      const NodeData &a = nodes_[i], &b = other.nodes_[i];
      if (a.y != b.y || a.z != b.z || a.w_dy != b.w_dy || a.w_dz != b.w_dz || a.w_dr != b.w_dr) return false;
    }
    return true;
  }

  struct NodeData {
    double y = 0.0, z = 0.0;           // port-side node [m]
    double w_dy = 0.0, w_dz = 0.0, w_dr = 0.0;  // weight times dy, dz, d(r^2/2) [m, m, m^2]
    cd phi2, phi3, phi4;               // unit-velocity potentials [m^2/s per m/s, m^3/s per rad/s]
  };
  Environment env_;
  SectionCoefficients coefficients_;
  std::vector<std::string> warnings_;
  std::vector<NodeData> nodes_;
};

}  // namespace

Point2 LewisForm::point(double theta) const {
  const double y = scale * ((1.0 + a1) * std::sin(theta) - a3 * std::sin(3.0 * theta));
  const double z = -scale * ((1.0 - a1) * std::cos(theta) + a3 * std::cos(3.0 * theta));
  return {y, z};
}

std::vector<Point2> LewisForm::port_half(int n) const {
  std::vector<Point2> pts;
  pts.reserve(static_cast<std::size_t>(n) + 1);
  for (int i = 0; i <= n; ++i) pts.push_back(point(0.5 * pi * i / n));
  pts.front().y() = 0.0;
  pts.back().z() = 0.0;
  return pts;
}

LewisSigmaRange lewis_sigma_range(double h0) {
  const double hm = std::min(h0, 1.0 / h0);
  return {3.0 * pi / 32.0 * (2.0 - hm), pi / 32.0 * (10.0 + h0 + 1.0 / h0)};
}

LewisForm fit_lewis_form(double breadth, double draft, double sigma) {
  if (!(breadth > 0.0) || !(draft > 0.0) || !(sigma > 0.0) || !std::isfinite(breadth) || !std::isfinite(draft) ||
      !std::isfinite(sigma))
    throw Error(fmt::format("Lewis form needs B > 0, T > 0, sigma > 0 (got B = {}, T = {}, sigma = {})", breadth,
                            draft, sigma));
  const double h0 = breadth / (2.0 * draft);
  const LewisSigmaRange range = lewis_sigma_range(h0);
  // Nearest valid form: same B and T, sigma moved 1% of the range's width
  // inside it. Right at a bound the contour has a cusp and the multipole series
  // converges ever more slowly; 1% keeps the cusp's dQ/dvarsigma zero clearly
  // inside the body while changing the area by at most ~1%.
  const double margin = 0.01 * (range.max - range.min);
  double s = sigma;
  std::string reason;
  if (sigma <= range.min + margin) {
    s = range.min + margin;
    reason = fmt::format(
        "Lewis form: sigma = {:.4f} is below the least area coefficient {:.4f} of a conformal Lewis form with "
        "H0 = B/2T = {:.4f} (Journee & Massie eq. 7.95; a3 >= (1 - |a1|)/3: re-entrant contour); using sigma = {:.4f}",
        sigma, range.min, h0, s);
  } else if (sigma >= range.max - margin) {
    s = range.max - margin;
    reason = fmt::format(
        "Lewis form: sigma = {:.4f} is above the largest area coefficient {:.4f} of a conformal Lewis form with "
        "H0 = B/2T = {:.4f} (Journee & Massie eq. 7.95; a3 <= -1/3: no real solution / looped contour); using "
        "sigma = {:.4f}",
        sigma, range.max, h0, s);
  }
  LewisForm f = make_form(breadth, draft, s);
  if (!reason.empty()) {
    f.adjusted = true;
    f.warnings.push_back(std::move(reason));
  }
  if (!conformal(f.a1, f.a3))  // cannot happen inside eq. 7.95's range; kept as a guard
    throw Error(fmt::format("Lewis form: a1 = {}, a3 = {} not conformal for B = {}, T = {}, sigma = {}", f.a1, f.a3,
                            breadth, draft, s));
  return f;
}

LewisForm lewis_form(const Section& section) {
  if (section.empty() || !(section.waterline_breadth > 0.0) || !(section.draft > 0.0))
    throw Error("Lewis form: the section has no wetted breadth or draft");
  LewisForm f = fit_lewis_form(section.waterline_breadth, section.draft, section.area_coefficient);
  if (section.multiple_contours())
    f.warnings.push_back(fmt::format(
        "Lewis form: section has {} contours; fitted to their summed waterline breadth, draft and area",
        section.contours.size()));
  else if (!section.symmetric)
    f.warnings.emplace_back("Lewis form: section is not symmetric; fitted to its breadth, draft and area");
  return f;
}

LewisForm semicircle_form(double radius) {
  if (!(radius > 0.0)) throw Error(fmt::format("semicircle needs a radius > 0, got {}", radius));
  LewisForm f;
  f.breadth = 2.0 * radius;
  f.draft = radius;
  f.area_coefficient = pi / 4.0;
  f.half_breadth_draft_ratio = 1.0;
  f.scale = radius;
  return f;
}

// Infinite frequency: phi = 0 on z = 0, so only the multipoles' K~ parts
// survive (odd powers for heave, even for sway and roll), and on |varsigma| = 1
// the body condition becomes a Fourier series in theta:
//  - heave: psi = -y is matched exactly by -M_s((1 + a1) varsigma^-1 - a3 varsigma^-3)
//    (use Im varsigma^-n = -sin(n theta)); a33 = 2 rho M_s^2 int phi dy =
//    rho pi M_s^2 ((1 + a1)^2 + 3 a3^2) / 2, i.e. C33 = ((1+a1)^2 + 3 a3^2)/(1+a1+a3)^2.
//  - roll: r^2 = M_s^2 (1 + a1^2 + a3^2 - 2 a1 (1 + a3) cos 2theta + 2 a3 cos 4theta)
//    is matched exactly by varsigma^-2 and varsigma^-4: phi = M_s^2 (a1 (1 + a3) sin 2theta
//    - a3 sin 4theta); a44 = rho pi M_s^4 (a1^2 (1 + a3)^2 + 2 a3^2), and the sway force
//    of that potential a24 = 2 rho M_s^3 int phi du gives the formula in lewis.hpp
//    (int_0^{pi/2} sin 2m theta sin theta = (-1)^{m+1} 2m/(4m^2-1),
//     int_0^{pi/2} sin 2m theta sin 3theta = (-1)^m 2m/(4m^2-9)).
//  - sway: psi = -u needs the whole series: cos theta and cos 3theta on [0, pi/2] in
//    cos 2m theta have coefficients (4/pi)(-1)^{m+1}/(4m^2-1) and (4/pi) 3(-1)^m/(4m^2-9);
//    a22 = (16 rho M_s^2/pi) sum_m m ((1-a1)/(4m^2-1) - 3 a3/(4m^2-9))^2, and the sums
//    telescope: sum m/(4m^2-1)^2 = 1/8, sum m/(4m^2-9)^2 = 19/216,
//    sum m/((4m^2-1)(4m^2-9)) = -1/24.
SectionCoefficients lewis_infinite_frequency(const LewisForm& f, const Environment& env) {
  const double rho = env.rho, Ms = f.scale, a1 = f.a1, a3 = f.a3;
  SectionCoefficients c;
  c.omega = std::numeric_limits<double>::infinity();
  c.a33 = 0.5 * rho * pi * Ms * Ms * ((1.0 + a1) * (1.0 + a1) + 3.0 * a3 * a3);
  const double b = 1.0 - a1;
  c.a22 = 2.0 * rho * Ms * Ms / pi * (b * b + 2.0 * b * a3 + 19.0 / 3.0 * a3 * a3);
  c.a44 = rho * pi * std::pow(Ms, 4) * (a1 * a1 * (1.0 + a3) * (1.0 + a3) + 2.0 * a3 * a3);
  const double p1 = a1 * (1.0 + a3), p2 = -a3;
  // int phi dz / M_s^3 with phi = p1 sin 2theta + p2 sin 4theta and
  // dz/dtheta = M_s((1 - a1) sin theta + 3 a3 sin 3theta).
  const double phi_dz = p1 * (b * 2.0 / 3.0 + 3.0 * a3 * 2.0 / 5.0) + p2 * (b * (-4.0 / 15.0) + 3.0 * a3 * 4.0 / 7.0);
  c.a24 = -2.0 * rho * std::pow(Ms, 3) * phi_dz;
  return c;
}

void UrsellTasaiOptions::validate() const {
  auto fail = [](const char* field, std::string constraint) {
    throw OptionError("UrsellTasaiOptions", field, std::move(constraint));
  };
  if (!(tolerance > 0.0 && tolerance < 1.0))
    fail("tolerance", fmt::format("expected a relative change between 0 and 1 (exclusive), got {}", tolerance));
  // The Richardson step takes M and M/2 multipoles: at least 2.
  if (min_multipoles < 2) fail("min_multipoles", fmt::format("expected at least 2, got {}", min_multipoles));
  if (max_multipoles > 70)
    fail("max_multipoles", fmt::format("expected at most 70 (the 160 contour nodes resolve harmonics up to 2M + 4), got {}",
                                       max_multipoles));
  if (max_multipoles < min_multipoles)
    fail("max_multipoles",
         fmt::format("expected at least min_multipoles = {}, got {}", min_multipoles, max_multipoles));
  if (step < 1) fail("step", fmt::format("expected at least 1 multipole per step, got {}", step));
}

NumericSettings LewisSectionModel::settings() const {
  return {{"multipole_tolerance", options_.tolerance},
          {"min_multipoles", options_.min_multipoles},
          {"max_multipoles", options_.max_multipoles},
          {"multipole_step", options_.step},
          {"multipole_extrapolation", options_.extrapolate}};
}

LewisRadiation solve_ursell_tasai(const LewisForm& form, double omega, const Environment& env,
                                  const UrsellTasaiOptions& options) {
  options.validate();
  return solve_state(form, omega, env, options).radiation;
}

namespace {

// The exact Lewis contour as a section (port half, keel to waterline, 200
// points uniform in the mapping angle) for close-fit in finite depth.
Section lewis_contour(const LewisForm& form) {
  std::vector<Point2> half = form.port_half(200);
  half.front().y() = 0.0;  // on the centreplane and the waterline exactly
  half.back().z() = 0.0;
  return section_from_port_half(half);
}

// A close-fit solution of the Lewis contour with the form's own warnings.
class LewisContourSolution final : public SectionSolution {
 public:
  LewisContourSolution(std::unique_ptr<CloseFitSolution> solution, std::vector<std::string> warnings)
      : solution_(std::move(solution)), warnings_(std::move(warnings)) {}
  const SectionCoefficients& coefficients() const override { return solution_->coefficients(); }
  SectionWaveForce wave_force(double heading_rad) const override { return solution_->wave_force(heading_rad); }
  SectionWaveForce wave_force_at_speed(double heading_rad, double wave_frequency) const override {
    return solution_->wave_force_at_speed(heading_rad, wave_frequency);
  }
  std::vector<std::string> warnings() const override { return warnings_; }

 private:
  std::unique_ptr<CloseFitSolution> solution_;
  std::vector<std::string> warnings_;
};

class PreparedLewis final : public PreparedSection {
 public:
  PreparedLewis(const LewisSectionModel& model, LewisForm form) : model_(model), form_(std::move(form)) {}
  std::unique_ptr<SectionSolution> solve(double omega, const Environment& env) const override {
    if (env.deep_water()) return model_.solve(form_, omega, env);
    // The close-fit panels of the contour, made at the first finite-depth solve.
    std::call_once(panelled_, [this] { panels_ = CloseFit().prepare(lewis_contour(form_)); });
    return std::make_unique<LewisContourSolution>(CloseFit().solve(panels_, omega, env), form_.warnings);
  }

 private:
  const LewisSectionModel& model_;
  LewisForm form_;
  mutable std::once_flag panelled_;
  mutable std::shared_ptr<const CloseFitSection> panels_;
};

}  // namespace

std::unique_ptr<SectionSolution> LewisSectionModel::solve(const LewisForm& form, double omega,
                                                          const Environment& env) const {
  if (!env.deep_water()) {
    return std::make_unique<LewisContourSolution>(CloseFit().solve(CloseFit().prepare(lewis_contour(form)), omega, env),
                                                  form.warnings);
  }
  return std::make_unique<LewisSolution>(form, solve_state(form, omega, env, options_), env);
}

std::unique_ptr<SectionSolution> LewisSectionModel::solve(const Section& section, double omega,
                                                          const Environment& env) const {
  return solve(lewis_form(section), omega, env);
}

SectionCoefficients LewisSectionModel::infinite_frequency(const LewisForm& form, const Environment& env) const {
  if (!env.deep_water()) return CloseFit().infinite_frequency(lewis_contour(form), env);
  return lewis_infinite_frequency(form, env);
}

SectionCoefficients LewisSectionModel::infinite_frequency(const Section& section, const Environment& env) const {
  return infinite_frequency(lewis_form(section), env);
}

std::unique_ptr<PreparedSection> LewisSectionModel::prepare_section(const Section& section) const {
  return std::make_unique<PreparedLewis>(*this, lewis_form(section));
}

}  // namespace seastrip
