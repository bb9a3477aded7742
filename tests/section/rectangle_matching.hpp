#pragma once
// Heave of a rectangle in water of finite depth by eigenfunction matching, an
// independent reference for close-fit in finite depth (the method of Bai 1977,
// Yeung 1981's hybrid method without its inner integral equation, and Porter
// 2008, "Calculation of the hydrodynamic coefficients for cylinders of
// rectangular cross-section oscillating in the free surface", Bristol report),
// written for the conventions of close_fit.hpp: e^{i omega t}, z up, unit heave
// velocity, a33 - i b33/omega = rho int_bottom phi dy.
//
// Half breadth b, draft T, depth h, gap c = h - T, u = z + h.
//  - Under the body (|y| < b, 0 < u < c): phi = ((u^2 - y^2) / (2c)) (a particular
//    solution with phi_z = 1 on the bottom of the body, 0 on the sea floor)
//    + sum_m a_m cos(mu_m u) cosh(mu_m y) / cosh(mu_m b), mu_m = m pi / c.
//  - Outside (y > b): phi = sum_n A_n f_n(u) e^{-kappa_n (y - b)}, f_0 = cosh(k0 u)
//    / cosh(k0 h), kappa_0 = i k0 (outgoing), f_n = cos(k_n u), kappa_n = k_n.
//  - At y = b: phi_y = 0 on the side (c < u < h), phi_y and phi continuous under
//    the keel (0 < u < c). Projecting the first two onto f_n over (0, h) and the
//    third onto cos(mu_m u) over (0, c) gives N + M + 2 linear equations; N = M h/c
//    (the modes of both regions resolve the same length scale).
// Convergence in M is algebraic (the corner singularity of the flow limits it):
// from M = 100 to 200 the coefficients change by <= 3.3e-5 relative over B/T = 4,
// h/T = 1.05 to 4 (the csv's conv columns), from 50 to 200 by <= 6.2e-4.

#include <Eigen/Dense>
#include <cmath>
#include <complex>
#include <vector>

#include "seastrip/core/environment.hpp"
#include "seastrip/wave/dispersion.hpp"

namespace matching_test {

// a33 - i b33 / omega per unit length [kg/m].
inline std::complex<double> rectangle_heave(double half_breadth, double draft, double omega,
                                            const seastrip::Environment& env, int M) {
  using cd = std::complex<double>;
  const double b = half_breadth, h = env.depth, c = h - draft;
  const double pi = 3.14159265358979323846;
  const double k0 = seastrip::wavenumber(omega, env);
  const int N = std::max(M, static_cast<int>(std::lround(M * h / c)));
  const std::vector<double> kn = seastrip::evanescent_wavenumbers(omega, env, N);
  const int nA = N + 1, na = M + 1;
  Eigen::MatrixXcd A = Eigen::MatrixXcd::Zero(nA + na, nA + na);
  Eigen::VectorXcd r = Eigen::VectorXcd::Zero(nA + na);
  auto mu = [&](int m) { return m * pi / c; };
  auto sign = [](int m) { return m % 2 == 0 ? 1.0 : -1.0; };
  // int_0^c f_n(u) cos(mu_m u) du (sin(mu_m c) = 0).
  auto overlap = [&](int n, int m) {
    const double u = mu(m);
    if (n == 0) return k0 * std::sinh(k0 * c) * sign(m) / ((k0 * k0 + u * u) * std::cosh(k0 * h));
    const double k = kn[static_cast<std::size_t>(n - 1)];
    return k * std::sin(k * c) * sign(m) / (k * k - u * u);
  };
  for (int n = 0; n <= N; ++n) {
    double norm = 0.0;  // int_0^h f_n^2 du
    cd kappa;
    if (n == 0) {
      norm = (0.5 * h + std::sinh(2.0 * k0 * h) / (4.0 * k0)) / std::pow(std::cosh(k0 * h), 2);
      kappa = cd(0.0, k0);
    } else {
      const double k = kn[static_cast<std::size_t>(n - 1)];
      norm = 0.5 * h + std::sin(2.0 * k * h) / (4.0 * k);
      kappa = k;
    }
    // phi_y of the outside (-kappa_n A_n f_n) = phi_y of the inside under the keel, 0 on the side.
    A(n, n) = -kappa * norm;
    for (int m = 1; m <= M; ++m) A(n, nA + m) = -mu(m) * std::tanh(mu(m) * b) * overlap(n, m);
    r(n) = -(b / c) * overlap(n, 0);
  }
  for (int m = 0; m <= M; ++m) {
    // phi continuous under the keel.
    for (int n = 0; n <= N; ++n) A(nA + m, n) = overlap(n, m);
    A(nA + m, nA + m) = -(m == 0 ? c : 0.5 * c);
    r(nA + m) = m == 0 ? c * c / 6.0 - 0.5 * b * b : sign(m) / (mu(m) * mu(m));  // int (u^2 - b^2)/(2c) cos
  }
  const Eigen::VectorXcd x = A.partialPivLu().solve(r);
  // int_0^b phi(y, u = c) dy, twice for both halves.
  cd s = (c * c * b - b * b * b / 3.0) / (2.0 * c) + x(nA) * b;
  for (int m = 1; m <= M; ++m) s += x(nA + m) * sign(m) * std::tanh(mu(m) * b) / mu(m);
  return 2.0 * env.rho * s;
}

}  // namespace matching_test
