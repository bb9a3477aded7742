#pragma once
// Short-term statistics of the ship's responses in an irregular sea: the RAOs
// of a seakeeping run combined with a wave spectrum (long- or short-crested),
// moments in encounter frequency, significant amplitudes, zero-crossing
// periods and most probable maxima (wave/statistics.hpp has the formulas).

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "seastrip/motion/seakeeping.hpp"
#include "seastrip/wave/spectrum.hpp"
#include "seastrip/wave/statistics.hpp"

namespace seastrip {

struct SeaState {
  WaveSpectrum spectrum = PiersonMoskowitz{1.0, 8.0};
  std::optional<double> spreading;  // cos^2s exponent s; none: long-crested
  double duration = 3.0 * 3600.0;   // [s], for the most probable maximum
};

struct ResponseValue {
  ResponseStatistics statistics;
  double most_probable_maximum = 0.0;
};

// Statistics of one quantity for the three axes of a point.
using AxisValues = std::array<ResponseValue, 3>;

struct PointStatistics {
  AxisValues motion, velocity, acceleration, felt_acceleration;
};

struct ShortTermResponse {
  // [speed][heading] (headings as the mean wave directions of the run)
  std::vector<std::vector<std::array<ResponseValue, 6>>> motions;
  std::vector<std::vector<std::vector<PointStatistics>>> points;  // [speed][heading][point]
  double wave_significant_height_on_grid = 0.0;  // 4 sqrt(m0) of the spectrum over the run's frequencies
  std::vector<std::string> warnings;
};

// Short-crested seas spread over the run's own headings, so they should cover
// the circle (or the half the spreading reaches) finely, e.g. every 15 deg.
ShortTermResponse short_term_response(const SeakeepingInput& input, const SeakeepingResult& result,
                                      const SeaState& sea);

}  // namespace seastrip
