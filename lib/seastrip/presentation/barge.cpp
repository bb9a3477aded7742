#include "seastrip/presentation/barge.hpp"

#include <cmath>
#include <numbers>

namespace seastrip::presentation {

using workflow::BargeComparison;
using workflow::BargeMethodResult;

using workflow::BargeComparison;
using workflow::BargeMethodResult;

nlohmann::json barge_comparison_json(const BargeComparison& c) {
  auto peak = [&](const std::vector<double>& amp) {
    std::size_t best = 0;
    for (std::size_t i = 1; i < amp.size(); ++i)
      if (amp[i] > amp[best]) best = i;
    return nlohmann::json{{"amplitude", amp[best]}, {"period", 2.0 * std::numbers::pi / c.omega[best]}};
  };
  auto number = [](double v) { return std::isnan(v) ? nlohmann::json(nullptr) : nlohmann::json(v); };
  nlohmann::json methods = nlohmann::json::object();
  for (const BargeMethodResult& m : c.methods) {
    nlohmann::json j{{"heave_natural_period", number(m.heave_natural_period)},
                     {"roll_natural_period", number(m.roll_natural_period)},
                     {"heave_added_mass", m.heave_added_mass},
                     {"roll_added_inertia", m.roll_added_inertia},
                     {"heave_peak_head", peak(m.heave_head)},
                     {"heave_peak_beam", peak(m.heave_beam)},
                     {"roll_peak_beam", peak(m.roll_beam)}};
    if (m.name != "closed_form") j["warnings"] = m.warnings;
    methods[m.name] = std::move(j);
  }
  return {{"strips", c.strips}, {"omega_range", {c.omega.front(), c.omega.back()}}, {"methods", methods}};
}

}  // namespace seastrip::presentation
