#pragma once
// Four-point Lagrange interpolation weights: what the encounter-frequency grid
// (strip/strip_theory.cpp) and the natural modes' first iteration on the wave
// frequencies (motion/seakeeping.cpp) interpolate the sectional coefficients
// with, in ln omega (or 1/omega^2). Written out rather than taken from
// Boost.Math, whose interpolators (barycentric rational, cubic B-splines, ...)
// fit a whole table and evaluate values, not the weights a caller applies to
// matrices of coefficients.

#include <array>
#include <cstddef>

namespace seastrip {

// l_a(x) = prod_{b != a} (x - v_b) / (v_a - v_b) for four distinct nodes v: the
// weights that interpolate a cubic through (v_a, y_a) exactly, sum_a l_a y_a.
inline std::array<double, 4> lagrange_weights(const std::array<double, 4>& v, double x) {
  std::array<double, 4> weight;
  for (std::size_t a = 0; a < 4; ++a) {
    double l = 1.0;
    for (std::size_t b = 0; b < 4; ++b)
      if (b != a) l *= (x - v[b]) / (v[a] - v[b]);
    weight[a] = l;
  }
  return weight;
}

}  // namespace seastrip
