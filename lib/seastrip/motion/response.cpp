#include "seastrip/motion/response.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <numbers>
#include <numeric>

#include "seastrip/core/error.hpp"

namespace seastrip {
namespace {

ResponseValue value_of(const SpectralMoments& m, double duration) {
  ResponseValue v;
  v.statistics = response_statistics(m);
  v.most_probable_maximum =
      m.m0 > 0.0 && v.statistics.zero_crossing_period > 0.0
          ? most_probable_maximum(m.m0, v.statistics.zero_crossing_period, duration)
          : 0.0;
  return v;
}

}  // namespace

ShortTermResponse short_term_response(const SeakeepingInput& in, const SeakeepingResult& r, const SeaState& sea) {
  const std::size_t nw = in.omega.size(), nb = in.headings.size(), ns = in.speeds.size();
  if (nw < 2) throw Error("short-term statistics need at least two frequencies");
  const Eigen::ArrayXd omega = Eigen::Map<const Eigen::ArrayXd>(in.omega.data(), static_cast<Eigen::Index>(nw));
  const Eigen::ArrayXd S = evaluate(sea.spectrum, omega);
  ShortTermResponse out;
  out.wave_significant_height_on_grid = 4.0 * std::sqrt(spectral_moments(omega, S).m0);
  const double hs = significant_wave_height(sea.spectrum);
  if (out.wave_significant_height_on_grid < 0.97 * hs)
    out.warnings.push_back(fmt::format("the frequencies of the run hold only {:.1f}% of the spectrum's energy "
                                       "(Hs {:.3g} m of {:.3g} m): widen analysis.omega",
                                       100.0 * std::pow(out.wave_significant_height_on_grid / hs, 2),
                                       out.wave_significant_height_on_grid, hs));

  // The run's headings in increasing order, for the spreading bins.
  std::vector<std::size_t> order(nb);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return in.headings[a] < in.headings[b]; });
  Eigen::ArrayXd sorted(static_cast<Eigen::Index>(nb));
  for (std::size_t i = 0; i < nb; ++i) sorted(static_cast<Eigen::Index>(i)) = in.headings[order[i]];
  for (std::size_t i = 1; i < nb; ++i)
    if (!(sorted(static_cast<Eigen::Index>(i)) > sorted(static_cast<Eigen::Index>(i - 1))))
      throw Error("short-crested seas need distinct headings");

  out.motions.assign(ns, std::vector<std::array<ResponseValue, 6>>(nb));
  out.points.assign(ns, std::vector<std::vector<PointStatistics>>(nb, std::vector<PointStatistics>(in.points.size())));
  for (std::size_t s = 0; s < ns; ++s)
    for (std::size_t b = 0; b < nb; ++b) {
      // Directions j and their weights: one direction, or the spreading over the run's headings.
      std::vector<std::pair<std::size_t, double>> directions;
      if (!sea.spreading) {
        directions.emplace_back(b, 1.0);
      } else {
        const DirectionalWeights dw = direction_weights(CosineSpreading(*sea.spreading, in.headings[b]), sorted);
        if (dw.captured < 0.95 && s == 0)
          out.warnings.push_back(fmt::format(
              "mean direction {:.4g} deg: the run's {} headings cover only {:.0f}% of the spreading; the weights are "
              "renormalised, so give headings all round (e.g. every 15 deg) for short-crested seas",
              in.headings[b] * 180.0 / std::numbers::pi, nb, 100.0 * dw.captured));
        for (std::size_t i = 0; i < nb; ++i)
          if (dw.weights(static_cast<Eigen::Index>(i)) > 0.0)
            directions.emplace_back(order[i], dw.weights(static_cast<Eigen::Index>(i)));
      }
      auto moments = [&](auto&& rao_at) {
        SpectralMoments m;
        Eigen::ArrayXd response(static_cast<Eigen::Index>(nw));
        for (const auto& [j, weight] : directions) {
          for (std::size_t w = 0; w < nw; ++w) response(static_cast<Eigen::Index>(w)) = std::norm(rao_at(j, w)) * S(static_cast<Eigen::Index>(w));
          m += weight * encounter_moments(omega, response, in.speeds[s], in.headings[j], in.environment.g);
        }
        return m;
      };
      for (int d = 0; d < 6; ++d)
        out.motions[s][b][static_cast<std::size_t>(d)] =
            value_of(moments([&](std::size_t j, std::size_t w) { return r.motion[s][j][w](d); }), sea.duration);
      for (std::size_t p = 0; p < in.points.size(); ++p)
        for (int k = 0; k < 3; ++k) {
          PointStatistics& ps = out.points[s][b][p];
          auto at = [&](auto member) {
            return value_of(moments([&](std::size_t j, std::size_t w) { return (r.points[s][j][w][p].*member)(k); }),
                            sea.duration);
          };
          ps.motion[static_cast<std::size_t>(k)] = at(&PointResponse::motion);
          ps.velocity[static_cast<std::size_t>(k)] = at(&PointResponse::velocity);
          ps.acceleration[static_cast<std::size_t>(k)] = at(&PointResponse::acceleration);
          ps.felt_acceleration[static_cast<std::size_t>(k)] = at(&PointResponse::felt_acceleration);
        }
    }
  return out;
}

}  // namespace seastrip
