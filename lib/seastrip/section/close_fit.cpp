#include "seastrip/section/close_fit.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "seastrip/core/error.hpp"
#include "seastrip/section/exponential_integral.hpp"
#include "seastrip/section/green_function.hpp"

namespace seastrip {
namespace {

using cd = std::complex<double>;
using Eigen::Index;
constexpr double pi = std::numbers::pi;

Point2 mirror(const Point2& p) { return {-p.x(), p.y()}; }

// int_0^L e^{alpha(s)} ds for alpha linear from alpha_a to alpha_b: L e^{alpha_a}
// (e^d - 1)/d, d = alpha_b - alpha_a, with the series where d is small (the exact
// integral of the incident-wave and far-field exponentials over a straight panel).
cd segment_exponential_integral(cd alpha_a, cd alpha_b, double L) {
  const cd d = alpha_b - alpha_a;
  const cd rel = std::abs(d) < 1e-4 ? 1.0 + d * (0.5 + d / 6.0) : (std::exp(d) - 1.0) / d;
  return L * std::exp(alpha_a) * rel;
}

// Panel ends on the port half: N panels distributed over the polyline by arc
// length. Vertices turning by more than `corner_deg` (chines, bilge knuckles; the
// keel point when the section has a V bottom) stay panel ends, and the panels are
// cosine-clustered towards them, where the flow is singular and constant-strength
// panels converge slowest; elsewhere the spacing is uniform in arc length.
std::vector<Point2> panel_nodes(const std::vector<Point2>& input, int panels, double corner_deg) {
  std::vector<Point2> p;
  for (const Point2& q : input) {
    if (p.empty() || (q - p.back()).norm() > 1e-12) p.push_back(q);
  }
  if (p.size() < 2) throw GeometryError("close-fit: the port half of the section has no length");
  const std::size_t n = p.size();
  std::vector<double> s(n, 0.0);
  for (std::size_t k = 1; k < n; ++k) s[k] = s[k - 1] + (p[k] - p[k - 1]).norm();
  const double corner = corner_deg * pi / 180.0;
  auto turning = [&](const Point2& u, const Point2& v) {
    return std::abs(std::atan2(u.x() * v.y() - u.y() * v.x(), u.dot(v)));
  };
  std::vector<std::size_t> breaks{0};
  std::vector<bool> is_corner{2.0 * turning(Point2(1.0, 0.0), p[1] - p[0]) > corner};
  for (std::size_t k = 1; k + 1 < n; ++k) {
    if (turning(p[k] - p[k - 1], p[k + 1] - p[k]) > corner) {
      breaks.push_back(k);
      is_corner.push_back(true);
    }
  }
  breaks.push_back(n - 1);
  is_corner.push_back(false);  // the waterline end: no clustering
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

// Solves A X = B (B overwritten by X): Gaussian elimination with partial pivoting
// (Golub & Van Loan, Matrix Computations, alg. 3.4.1) on the real and imaginary
// parts held apart. Why not Eigen::PartialPivLU: at the P ~ 20..80 unknowns of a
// section it spends as long as the elimination on std::abs (hypot) for the matrix
// 1-norm it keeps for rcond() and for the pivot search; this pivots on |a|^2 and
// needs neither. Split parts make the rank-1 update four plain real
// multiply-adds over contiguous columns, which vectorise (interleaved std::complex
// products do not, and carry the __muldc3 NaN branch).
void solve_in_place(const Eigen::MatrixXcd& A, Eigen::Ref<Eigen::MatrixXcd> B) {
  const Index n = A.rows(), m = B.cols();
  Eigen::MatrixXd ar = A.real(), ai = A.imag();
  Eigen::MatrixXd br = B.real(), bi = B.imag();
  // x -= l u over a column segment (parts xr, xi, lr, li), u a complex scalar.
  // (__restrict: the four columns never overlap, which lets the loop vectorise.)
  auto update = [](double* __restrict xr, double* __restrict xi, const double* __restrict lr,
                   const double* __restrict li, double ur, double ui, Index count) {
    for (Index i = 0; i < count; ++i) {
      xr[i] -= lr[i] * ur - li[i] * ui;
      xi[i] -= lr[i] * ui + li[i] * ur;
    }
  };
  for (Index k = 0; k < n; ++k) {
    Index pivot = k;
    double best = ar(k, k) * ar(k, k) + ai(k, k) * ai(k, k);
    for (Index i = k + 1; i < n; ++i) {
      const double size = ar(i, k) * ar(i, k) + ai(i, k) * ai(i, k);
      if (size > best) best = size, pivot = i;
    }
    if (!(best > 0.0)) throw Error("close-fit: singular influence matrix");
    if (pivot != k) {
      ar.row(k).swap(ar.row(pivot));
      ai.row(k).swap(ai.row(pivot));
      br.row(k).swap(br.row(pivot));
      bi.row(k).swap(bi.row(pivot));
    }
    const double inv_r = ar(k, k) / best, inv_i = -ai(k, k) / best;
    const Index below = n - k - 1;
    double* lr = ar.col(k).data() + k + 1;  // the multipliers, in place
    double* li = ai.col(k).data() + k + 1;
    for (Index i = 0; i < below; ++i) {
      const double r = lr[i], im = li[i];
      lr[i] = r * inv_r - im * inv_i;
      li[i] = r * inv_i + im * inv_r;
    }
    for (Index j = k + 1; j < n; ++j) update(ar.col(j).data() + k + 1, ai.col(j).data() + k + 1, lr, li, ar(k, j), ai(k, j), below);
    for (Index j = 0; j < m; ++j) update(br.col(j).data() + k + 1, bi.col(j).data() + k + 1, lr, li, br(k, j), bi(k, j), below);
  }
  for (Index j = 0; j < m; ++j) {
    double* xr = br.col(j).data();
    double* xi = bi.col(j).data();
    for (Index k = n - 1; k >= 0; --k) {
      const double d = ar(k, k) * ar(k, k) + ai(k, k) * ai(k, k);
      const double inv_r = ar(k, k) / d, inv_i = -ai(k, k) / d;
      const double r = xr[k], im = xi[k];
      xr[k] = r * inv_r - im * inv_i;
      xi[k] = r * inv_i + im * inv_r;
      update(xr, xi, ar.col(k).data(), ai.col(k).data(), xr[k], xi[k], k);
    }
  }
  B.real() = br;
  B.imag() = bi;
}

}  // namespace

CloseFitSection::CloseFitSection(const Section& section, const CloseFitOptions& options) {
  if (section.empty()) throw Error("close-fit: the section is empty (nothing below the waterline)");
  if (section.multiple_contours()) {
    throw Error(
        "close-fit: sections of several wetted contours (twin hulls, appendages, submerged loops) are not yet "
        "supported");
  }
  if (!section.symmetric) {
    throw Error("close-fit: asymmetric sections are not yet supported (the solver uses port/starboard symmetry)");
  }
  if (options.panels < 2) throw Error("close-fit: at least 2 panels on the half section are needed");
  nodes_ = panel_nodes(section.port_half(), options.panels, options.corner_angle_deg);
  n_body_ = static_cast<Index>(nodes_.size()) - 1;
  const Point2 waterline = nodes_.back();
  if (std::abs(waterline.y()) > 1e-9 * std::max(1.0, section.draft)) {
    throw GeometryError("close-fit: the port half does not end on the waterline z = 0");
  }
  const double half_breadth = waterline.x();
  if (options.suppress_irregular_frequencies && half_breadth > 0.0) {
    n_lid_ = options.lid_panels >= 0 ? options.lid_panels : std::max(3, options.panels / 8);
  }
  ends_ = nodes_;
  for (Index k = 0; k < n_lid_; ++k) ends_.emplace_back(half_breadth * static_cast<double>(k) / static_cast<double>(n_lid_), 0.0);
  const int n_nodes = static_cast<int>(nodes_.size());
  for (int j = 0; j + 1 < n_nodes; ++j) panel_end_.push_back({j, j + 1});
  for (int k = 0; k < static_cast<int>(n_lid_); ++k) {
    const int a = n_nodes + k;
    const int b = k + 1 < static_cast<int>(n_lid_) ? a + 1 : n_nodes - 1;  // the lid ends at the waterline node
    panel_end_.push_back({a, b});
  }
  for (const auto& pe : panel_end_) {
    const Point2 a = ends_[static_cast<std::size_t>(pe[0])], b = ends_[static_cast<std::size_t>(pe[1])];
    const double L = (b - a).norm();
    const Point2 t = (b - a) / L;
    mid_.push_back(0.5 * (a + b));
    tangent_.push_back(t);
    normal_.emplace_back(t.y(), -t.x());  // right of keel -> waterline: into the fluid
    length_.push_back(L);
  }
  const Index N = n_body_, P = n_body_ + n_lid_;
  for (Index k = 0; k < n_lid_; ++k) {
    const double u = mid_[static_cast<std::size_t>(N + k)].x() / half_breadth;
    lid_weight_.push_back(1.0 - u * u);
  }
  log_minus_w_.reserve(static_cast<std::size_t>(2 * P) * ends_.size());
  for (Index f = 0; f < P; ++f) {
    for (int m = 0; m < 2; ++m) {
      const Point2 p = m == 0 ? mid_[static_cast<std::size_t>(f)] : mirror(mid_[static_cast<std::size_t>(f)]);
      for (const Point2& q : ends_) {
        const cd w(p.y() + q.y(), p.x() - q.x() + 0.0);
        log_minus_w_.push_back(std::log(-w));
      }
    }
  }
  mode_normal_.resize(N, 3);
  for (Index i = 0; i < N; ++i) {
    const Point2& n = normal_[static_cast<std::size_t>(i)];
    const Point2& m = mid_[static_cast<std::size_t>(i)];
    mode_normal_(i, 0) = n.x();
    mode_normal_(i, 1) = n.y();
    mode_normal_(i, 2) = m.x() * n.y() - m.y() * n.x();
  }
  // Rankine part: frequency independent. The mirror panel of j at p equals panel j
  // at the mirrored field point, with d/dy reversed. Lid sources (on z = 0) have
  // ln r - ln r' = 0 identically, so their columns are zero here.
  for (int s = 0; s < 2; ++s) {
    rankine_normal_[static_cast<std::size_t>(s)] = Eigen::MatrixXd::Zero(N, P);
    rankine_potential_[static_cast<std::size_t>(s)] = Eigen::MatrixXd::Zero(N, P);
  }
  // Four field points per row: p, its image above the surface (for -ln r'), its
  // mirror to starboard and the mirror's image; ln of the distance to each node is
  // computed once and shared by the two panels that end there.
  std::array<std::vector<double>, 4> node_log;
  for (auto& v : node_log) v.resize(nodes_.size());
  for (Index i = 0; i < N; ++i) {
    const Point2& n = normal_[static_cast<std::size_t>(i)];
    const Point2& p = mid_[static_cast<std::size_t>(i)];
    const std::array<Point2, 4> x{p, Point2(p.x(), -p.y()), mirror(p), Point2(-p.x(), -p.y())};
    for (std::size_t v = 0; v < 4; ++v) {
      for (std::size_t k = 0; k < nodes_.size(); ++k) {
        const double r = (x[v] - nodes_[k]).norm();
        node_log[v][k] = r > 0.0 ? std::log(r) : 0.0;
      }
    }
    for (Index j = 0; j < N; ++j) {
      const std::size_t ka = static_cast<std::size_t>(j), kb = ka + 1;
      const Point2& a = nodes_[ka];
      const Point2& b = nodes_[kb];
      LogPanel g[4];
      for (std::size_t v = 0; v < 4; ++v) {
        g[v] = log_panel_integral(x[v], a, b, node_log[v][ka], node_log[v][kb], v == 0 && i == j);
      }
      // ln r - ln r' at p (image: d/dz flips) and at the mirror point (d/dy flips).
      const RankinePanel direct{g[0].value - g[1].value, g[0].d_dy - g[1].d_dy, g[0].d_dz + g[1].d_dz};
      const RankinePanel image{g[2].value - g[3].value, g[2].d_dy - g[3].d_dy, g[2].d_dz + g[3].d_dz};
      const double dn_direct = n.x() * direct.d_dy + n.y() * direct.d_dz;
      const double dn_image = -n.x() * image.d_dy + n.y() * image.d_dz;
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
    // with the contour continued by its mirror images through the keel (y = 0) and
    // the free surface (z = 0), and without corners (turning > corner angle), where
    // the contour has no curvature to speak of.
    const double corner = options.corner_angle_deg * pi / 180.0;
    auto turning = [&](const Point2& u, const Point2& v) {
      const double tau = std::atan2(u.x() * v.y() - u.y() * v.x(), u.dot(v));
      return std::abs(tau) > corner ? 0.0 : tau;
    };
    std::vector<double> tau(static_cast<std::size_t>(N) + 1);
    const Point2& t0 = tangent_.front();
    tau.front() = turning(Point2(t0.x(), -t0.y()), t0);
    for (Index k = 1; k < N; ++k) tau[static_cast<std::size_t>(k)] = turning(tangent_[static_cast<std::size_t>(k - 1)], tangent_[static_cast<std::size_t>(k)]);
    const Point2& tn = tangent_[static_cast<std::size_t>(N - 1)];
    tau.back() = turning(tn, Point2(-tn.x(), tn.y()));
    for (Index i = 0; i < N; ++i) {
      const double correction = 0.25 * (tau[static_cast<std::size_t>(i)] + tau[static_cast<std::size_t>(i + 1)]);
      rankine_normal_[0](i, i) += correction;
      rankine_normal_[1](i, i) += correction;
    }
  }
}

CloseFit::CloseFit(CloseFitOptions options) : options_(options) {}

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

SectionCoefficients CloseFit::infinite_frequency(const CloseFitSection& sec, const Environment& env) const {
  // K -> inf: G = ln r - ln r' (phi = 0 on the free surface), real; no lid needed
  // (the interior problem with phi = 0 on the waterplane has no eigenvalues).
  const Index N = sec.n_body_;
  const Eigen::MatrixXd A_s = sec.rankine_normal_[0].leftCols(N);
  const Eigen::MatrixXd A_a = sec.rankine_normal_[1].leftCols(N);
  const Eigen::VectorXd sigma3 = Eigen::PartialPivLU<Eigen::MatrixXd>(A_s).solve(sec.mode_normal_.col(1));
  Eigen::MatrixXd rhs(N, 2);
  rhs << sec.mode_normal_.col(0), sec.mode_normal_.col(2);
  const Eigen::MatrixXd sigma24 = Eigen::PartialPivLU<Eigen::MatrixXd>(A_a).solve(rhs);
  const Eigen::VectorXd phi3 = sec.rankine_potential_[0].leftCols(N) * sigma3;
  const Eigen::MatrixXd phi24 = sec.rankine_potential_[1].leftCols(N) * sigma24;
  const Eigen::Map<const Eigen::VectorXd> L(sec.length_.data(), N);
  // a_ij = -rho int_full phi_j n_i ds = -2 rho sum_half (phi_j n_i L).
  auto coef = [&](const Eigen::VectorXd& phi, Index i) { return -2.0 * env.rho * (phi.array() * sec.mode_normal_.col(i).array() * L.array()).sum(); };
  SectionCoefficients c;
  c.omega = std::numeric_limits<double>::infinity();
  c.a33 = coef(phi3, 1);
  c.a22 = coef(phi24.col(0), 0);
  c.a44 = coef(phi24.col(1), 2);
  c.a24 = coef(phi24.col(1), 0);
  return c;
}

std::unique_ptr<CloseFitSolution> CloseFit::solve(std::shared_ptr<const CloseFitSection> panels, double omega,
                                                  const Environment& env) const {
  if (!(omega > 0.0) || !std::isfinite(omega)) {
    throw Error("close-fit: the frequency must be positive and finite (got " + std::to_string(omega) + " rad/s)");
  }
  if (!env.deep_water()) throw Error("close-fit: finite water depth is not yet supported (deep-water Green function)");
  const CloseFitSection& sec = *panels;
  const double K = omega * omega / env.g;
  const double log_K = std::log(K);
  const double inv_K = 1.0 / K;
  const Index N = sec.n_body_, P = sec.n_body_ + sec.n_lid_;

  // Influence matrices. Rows: the N body midpoints (normal velocity), then the lid
  // midpoints (the damped lid condition, close_fit.hpp). Columns: body then lid panels. Each panel has a
  // mirror twin of equal (symmetric problem) or opposite (antisymmetric) strength.
  // Started from the frequency-independent Rankine part; the wave part is added.
  Eigen::MatrixXcd A_s(P, P), A_a(P, P);
  A_s.topRows(N) = sec.rankine_normal_[0].cast<cd>();
  A_a.topRows(N) = sec.rankine_normal_[1].cast<cd>();
  A_s.bottomRows(P - N).setZero();
  A_a.bottomRows(P - N).setZero();
  Eigen::MatrixXcd pot_s = sec.rankine_potential_[0].cast<cd>(), pot_a = sec.rankine_potential_[1].cast<cd>();
  const std::size_t n_ends = sec.ends_.size();
  std::array<std::vector<WaveEndpoint>, 2> ends{std::vector<WaveEndpoint>(n_ends), std::vector<WaveEndpoint>(n_ends)};
  // e^v = e^{K (z + i y)} e^{K (zeta - i eta)}: one complex exponential per point
  // instead of one per pair (both factors have modulus <= 1).
  std::vector<cd> end_factor(sec.ends_.size());
  std::vector<cd> v(n_ends), exp_v(n_ends), log_minus_v(n_ends), h(n_ends);
  for (std::size_t e = 0; e < n_ends; ++e) {
    end_factor[e] = std::exp(K * cd(sec.ends_[e].y(), -sec.ends_[e].x()));
  }
  for (Index f = 0; f < P; ++f) {
    const Point2& p = sec.mid_[static_cast<std::size_t>(f)];
    const Point2& n = sec.normal_[static_cast<std::size_t>(f)];
    const bool body = f < N;
    const double w = body ? 0.0 : sec.lid_weight_[static_cast<std::size_t>(f - N)];
    // Both images of the field point first (the mirror panel of j at p is panel j
    // at the mirrored point), then one pass over the panels for both.
    for (int m = 0; m < 2; ++m) {
      const Point2 pm = m == 0 ? p : mirror(p);
      const cd field_factor = std::exp(K * cd(pm.y(), pm.x()));
      const cd* log_minus_w = sec.log_minus_w_.data() + static_cast<std::size_t>(2 * f + m) * n_ends;
      for (std::size_t e = 0; e < n_ends; ++e) {
        const Point2& q = sec.ends_[e];
        v[e] = K * cd(pm.y() + q.y(), pm.x() - q.x()) + 0.0;  // -0 -> +0, see green_function.cpp
        const cd a = end_factor[e];  // field_factor * a, without the __muldc3 branch
        exp_v[e] = {field_factor.real() * a.real() - field_factor.imag() * a.imag(),
                    field_factor.real() * a.imag() + field_factor.imag() * a.real()};
        log_minus_v[e] = log_K + log_minus_w[e];
      }
      continued_scaled_exponential_integral_e1(v, exp_v, log_minus_v, h);
      WaveEndpoint* out = ends[static_cast<std::size_t>(m)].data();
      for (std::size_t e = 0; e < n_ends; ++e) {
        // Phi = H + ln(-v) (green_function.hpp); v = 0 (a field point on a panel
        // end of the waterplane) never occurs for midpoints, but is taken care of.
        out[e] = v[e] == cd(0.0, 0.0) ? wave_endpoint(v[e], exp_v[e]) : WaveEndpoint{h[e] + log_minus_v[e], h[e], exp_v[e]};
      }
    }
    for (Index j = 0; j < P; ++j) {
      const auto& pe = sec.panel_end_[static_cast<std::size_t>(j)];
      const auto ia = static_cast<std::size_t>(pe[0]), ib = static_cast<std::size_t>(pe[1]);
      if (body) {
        // wave_panel_integral written out for what a body row needs: with
        // 1/c = t_z + i t_y (green_function.cpp) and nu = n_z + i n_y (the field
        // normal, mirrored), d/dn = -2 Re(dH mu) + 2 pi i Re(dE mu), mu = nu / c,
        // and the value -2 Re(dPhi / c) / K + 2 pi i Re(dE / c) / K; real
        // arithmetic, as std::complex products carry the __muldc3 branch.
        const Point2& t = sec.tangent_[static_cast<std::size_t>(j)];
        const double cr = t.y(), ci = t.x();
        cd dn[2], value[2];
        for (std::size_t m = 0; m < 2; ++m) {
          const WaveEndpoint& ea = ends[m][ia];
          const WaveEndpoint& eb = ends[m][ib];
          const double nu_r = n.y(), nu_i = m == 0 ? n.x() : -n.x();
          const double mur = cr * nu_r - ci * nu_i, mui = cr * nu_i + ci * nu_r;
          const cd dh = eb.h - ea.h, de = eb.exp_v - ea.exp_v, dp = eb.phi - ea.phi;
          dn[m] = {-2.0 * (dh.real() * mur - dh.imag() * mui), 2.0 * pi * (de.real() * mur - de.imag() * mui)};
          value[m] = {-2.0 * inv_K * (dp.real() * cr - dp.imag() * ci), 2.0 * pi * inv_K * (de.real() * cr - de.imag() * ci)};
        }
        A_s(f, j) += dn[0] + dn[1];
        A_a(f, j) += dn[0] - dn[1];
        pot_s(f, j) += value[0] + value[1];
        pot_a(f, j) += value[0] - value[1];
      } else {
        // (d/dz - K (1 + i w)) phi = 0. Body sources satisfy the free-surface
        // condition there exactly (and have no Rankine part on z = 0), so only
        // -i K w G is left of them; lid sources add their own jump.
        cd lid[2];
        for (std::size_t m = 0; m < 2; ++m) {
          const GreenValue g = wave_panel_integral(ends[m][ia], ends[m][ib], sec.tangent_[static_cast<std::size_t>(j)], K);
          lid[m] = j < N ? cd(0.0, -K * w) * g.value : g.d_dz - cd(K, K * w) * g.value;
        }
        A_s(f, j) += lid[0] + lid[1];
        A_a(f, j) += lid[0] - lid[1];
      }
    }
  }

  Eigen::VectorXcd rhs_s = Eigen::VectorXcd::Zero(P);
  rhs_s.head(N) = sec.mode_normal_.col(1).cast<cd>();
  Eigen::MatrixXcd rhs_a = Eigen::MatrixXcd::Zero(P, 2);
  rhs_a.col(0).head(N) = sec.mode_normal_.col(0).cast<cd>();
  rhs_a.col(1).head(N) = sec.mode_normal_.col(2).cast<cd>();
  solve_in_place(A_s, rhs_s);
  solve_in_place(A_a, rhs_a);
  const Eigen::VectorXcd& sigma3 = rhs_s;
  const Eigen::MatrixXcd& sigma24 = rhs_a;

  auto sol = std::unique_ptr<CloseFitSolution>(new CloseFitSolution());
  sol->section_ = std::move(panels);
  sol->rho_ = env.rho;
  sol->g_ = env.g;
  sol->potential_.resize(N, 3);
  sol->potential_.col(0) = pot_a * sigma24.col(0);
  sol->potential_.col(1) = pot_s * sigma3;
  sol->potential_.col(2) = pot_a * sigma24.col(1);

  // a_ij - i b_ij / omega = -rho int_full phi_j n_i ds (pressure -rho i omega Phi of
  // Phi = i omega xi_j phi_j, force -int p n): the full contour is twice the half.
  const Eigen::Map<const Eigen::VectorXd> L(sec.length_.data(), N);
  auto Q = [&](Index mode, Index normal) {
    return 2.0 * (sol->potential_.col(mode).array() * (sec.mode_normal_.col(normal).array() * L.array()).cast<cd>()).sum();
  };
  SectionCoefficients& c = sol->coefficients_;
  c.omega = omega;
  const cd q22 = Q(0, 0), q33 = Q(1, 1), q44 = Q(2, 2), q24 = Q(2, 0), q42 = Q(0, 2);
  c.a22 = -env.rho * q22.real(), c.b22 = env.rho * omega * q22.imag();
  c.a33 = -env.rho * q33.real(), c.b33 = env.rho * omega * q33.imag();
  c.a44 = -env.rho * q44.real(), c.b44 = env.rho * omega * q44.imag();
  c.a24 = -env.rho * q24.real(), c.b24 = env.rho * omega * q24.imag();
  sol->a42_ = -env.rho * q42.real();
  sol->b42_ = env.rho * omega * q42.imag();

  // Far field: G -> 2 pi i e^{K(z + zeta)} e^{-iK(y - eta)} for y -> +inf, so
  // A = 2 pi i int sigma e^{K(zeta + i eta)} ds over all sources, mirrors included.
  std::array<cd, 3> amp{};
  for (Index j = 0; j < P; ++j) {
    const auto& pe = sec.panel_end_[static_cast<std::size_t>(j)];
    const Point2& a = sec.ends_[static_cast<std::size_t>(pe[0])];
    const Point2& b = sec.ends_[static_cast<std::size_t>(pe[1])];
    const double Lj = sec.length_[static_cast<std::size_t>(j)];
    const cd plus = segment_exponential_integral(K * cd(a.y(), a.x()), K * cd(b.y(), b.x()), Lj);
    const cd minus = segment_exponential_integral(K * cd(a.y(), -a.x()), K * cd(b.y(), -b.x()), Lj);
    amp[0] += sigma24(j, 0) * (plus - minus);
    amp[1] += sigma3(j) * (plus + minus);
    amp[2] += sigma24(j, 1) * (plus - minus);
  }
  for (cd& a : amp) a *= cd(0.0, 2.0 * pi);
  sol->far_field_ = amp;
  return sol;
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
  // rho omega^2 above becomes rho omega_e omega_0 (STF 1970 sec. 3).
  const CloseFitSection& sec = *section_;
  const double omega_e = coefficients_.omega;
  const double omega_0 = wave_frequency;
  const double k = omega_0 * omega_0 / g_;
  const double ky = k * std::sin(heading_rad);
  const double rho_g = rho_ * g_;
  const double sin_beta = std::sin(heading_rad);
  const double diffraction_factor = rho_ * omega_e * omega_0;  // rho omega^2 = rho g k without speed
  SectionWaveForce force;
  const Index N = sec.body_panels();
  for (Index i = 0; i < N; ++i) {
    const auto& pe = sec.panel_end_[static_cast<std::size_t>(i)];
    const Point2& n = sec.normal_[static_cast<std::size_t>(i)];
    const Point2& mid = sec.mid_[static_cast<std::size_t>(i)];
    for (int m = 0; m < 2; ++m) {
      const double s = m == 0 ? 1.0 : -1.0;  // y -> s y on the starboard mirror
      const Point2& a = sec.ends_[static_cast<std::size_t>(pe[0])];
      const Point2& b = sec.ends_[static_cast<std::size_t>(pe[1])];
      const cd E = segment_exponential_integral(cd(k * a.y(), -ky * s * a.x()), cd(k * b.y(), -ky * s * b.x()),
                                                sec.length_[static_cast<std::size_t>(i)]);
      const double ny = s * n.x(), nz = n.y();
      const double n4 = s * mid.x() * nz - mid.y() * ny;
      force.froude_krylov[0] += -rho_g * ny * E;
      force.froude_krylov[1] += -rho_g * nz * E;
      force.froude_krylov[2] += -rho_g * n4 * E;
      const cd w = diffraction_factor * cd(nz, -sin_beta * ny) * E;
      force.diffraction[0] += s * potential_(i, 0) * w;
      force.diffraction[1] += potential_(i, 1) * w;
      force.diffraction[2] += s * potential_(i, 2) * w;
    }
  }
  return force;
}

}  // namespace seastrip
