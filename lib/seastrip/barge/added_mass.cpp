#include "seastrip/barge/added_mass.hpp"

// Boost 1.74's interpolators use an unqualified isnan; fpclassify must come first.
#include <boost/math/special_functions/fpclassify.hpp>
#include <boost/math/interpolators/barycentric_rational.hpp>
#include <cmath>
#include <fmt/format.h>
#include <vector>

#include "seastrip/core/error.hpp"

namespace seastrip {

AddedMassCoefficient dnv_rectangle_added_mass_coefficient(double a_over_b) {
  if (!(std::isfinite(a_over_b) && a_over_b > 0.0))
    throw Error(fmt::format("rectangle added mass: a/b must be positive, got {}", a_over_b));
  const auto& table = kDnvRectangleAddedMass;
  const DnvRectangleEntry lowest = table.front();
  const DnvRectangleEntry highest = table.back();
  AddedMassCoefficient out;
  out.a_over_b = a_over_b;

  if (a_over_b > highest.a_over_b) {
    // Linear in b/a between the plate (b/a = 0, C_A = 1) and the last entry.
    const double t = (1.0 / a_over_b) / (1.0 / highest.a_over_b);
    out.value = 1.0 + t * (highest.ca - 1.0);
    out.extrapolated = true;
    out.warning = fmt::format(
        "a/b = {:.3g} is beyond DNV-RP-H103 Table A-1 (a/b <= 10): C_A = {:.3f} interpolated "
        "towards the flat-plate limit C_A = 1",
        a_over_b, out.value);
    return out;
  }
  if (a_over_b < lowest.a_over_b) {
    out.value = lowest.ca;
    out.extrapolated = true;
    out.warning = fmt::format(
        "a/b = {:.3g} is below DNV-RP-H103 Table A-1 (a/b >= 0.1): C_A held at {:.2f}, an "
        "underestimate",
        a_over_b, out.value);
    return out;
  }
  std::vector<double> x;
  std::vector<double> y;
  x.reserve(table.size());
  y.reserve(table.size());
  for (const auto& e : table) {
    x.push_back(std::log(e.a_over_b));
    y.push_back(e.ca);
  }
  const boost::math::barycentric_rational<double> interpolant(x.data(), y.data(), x.size(), 3);
  out.value = interpolant(std::log(a_over_b));
  return out;
}

std::string_view to_string(HeaveAddedMassModel model) noexcept {
  switch (model) {
    case HeaveAddedMassModel::half_circle: return "half_circle";
    case HeaveAddedMassModel::dnv_seed: return "dnv_seed";
    case HeaveAddedMassModel::dnv_image: return "dnv_image";
  }
  return "unknown";
}

AddedMassCoefficient heave_added_mass_coefficient(HeaveAddedMassModel model, double breadth,
                                                  double draft) {
  if (!(breadth > 0.0 && draft > 0.0))
    throw Error(fmt::format("heave added mass: breadth and draft must be positive, got {} and {}",
                            breadth, draft));
  switch (model) {
    case HeaveAddedMassModel::half_circle: return AddedMassCoefficient{};
    case HeaveAddedMassModel::dnv_seed: return dnv_rectangle_added_mass_coefficient(breadth / draft);
    case HeaveAddedMassModel::dnv_image:
      return dnv_rectangle_added_mass_coefficient(breadth / (2.0 * draft));
  }
  throw Error("heave added mass: unknown model");
}

}  // namespace seastrip
