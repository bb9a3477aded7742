#pragma once
// The fluid and gravity a case runs in (docs/conventions.md#defaults: SI units,
// defaults rho = 1025 kg/m^3, g = 9.81 m/s^2, deep water).

#include <limits>

namespace seastrip {

struct Environment {
  double rho = 1025.0;                                      // water density [kg/m^3]
  double g = 9.81;                                          // gravity [m/s^2]
  double depth = std::numeric_limits<double>::infinity();   // water depth [m]; inf = deep

  bool deep_water() const noexcept { return depth == std::numeric_limits<double>::infinity(); }
};

}  // namespace seastrip
