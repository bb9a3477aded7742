#pragma once
// Shapes and settings shared by the close-fit tests.

#include <cmath>
#include <numbers>
#include <vector>

#include "seastrip/section/close_fit.hpp"

namespace closefit_test {

using namespace seastrip;
inline constexpr double pi = std::numbers::pi;

inline Section semicircle(double R, int points = 600) {
  std::vector<Point2> half;
  for (int k = 0; k <= points; ++k) {
    const double t = 0.5 * pi * k / points;
    half.emplace_back(R * std::sin(t), -R * std::cos(t));
  }
  half.back() = Point2(R, 0.0);
  return section_from_port_half(half);
}

inline Section rectangle(double B, double T) {
  return section_from_port_half({Point2(0.0, -T), Point2(0.5 * B, -T), Point2(0.5 * B, 0.0)});
}

inline CloseFit close_fit(int panels, bool lid = true) {
  CloseFitOptions o;
  o.panels = panels;
  o.suppress_irregular_frequencies = lid;
  return CloseFit(o);
}

inline const Environment env{};

}  // namespace closefit_test
