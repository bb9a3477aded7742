// WAMIT numeric output files; definitions in wamit.hpp.
#include "seastrip/io/wamit.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <fmt/format.h>
#include <iterator>
#include <numbers>

#include "seastrip/core/dof.hpp"
#include "seastrip/core/error.hpp"
#include "seastrip/io/atomic_file.hpp"

namespace seastrip::io {
namespace {

constexpr double deg = 180.0 / std::numbers::pi;

int rotations(int i, int j) { return (is_rotation(i) ? 1 : 0) + (is_rotation(j) ? 1 : 0); }

// 10 significant digits: far below any physical meaning, and enough that a
// reader reproduces the run to ~1e-10 relative.
std::string number(double v) { return fmt::format(" {: .9E}", v); }

std::size_t zero_speed_index(const SeakeepingInput& input) {
  for (std::size_t s = 0; s < input.speeds.size(); ++s)
    if (input.speeds[s] == 0.0) return s;
  throw InputError("case", "analysis.speeds",
                   "WAMIT files describe a body at zero speed, and the case has no speed 0; add 0 to the speeds");
}

void complex_row(std::string& out, double period, double beta_deg, int mode, std::complex<double> x) {
  out += number(period) + number(beta_deg) + fmt::format(" {:5d}", mode + 1) + number(std::abs(x)) +
         number(std::arg(x) * deg) + number(x.real()) + number(x.imag()) + "\n";
}

}  // namespace

void check_wamit_export(const SeakeepingInput& input, double length) {
  if (!(length > 0.0) || !std::isfinite(length))
    throw InputError("command line", "--wamit-length", fmt::format("must be a positive length, got {}", length));
  zero_speed_index(input);
  if (input.omega.empty()) throw InputError("case", "analysis.omega", "no frequencies to write");
}

WamitFiles wamit_files(const SeakeepingInput& input, const SeakeepingResult& result, double length) {
  check_wamit_export(input, length);
  const std::size_t s = zero_speed_index(input);
  const double rho = input.environment.rho, g = input.environment.g, L = length;
  const auto& radiation = result.radiation.at(s);
  WamitFiles f;

  // .1. HydroDyn needs the zero- (PER = -1) and infinite-frequency (PER = 0)
  // limits of A, which strip theory over a case's frequencies does not give:
  // they carry A at the lowest and at the highest computed frequency, the
  // nearest honest values. Like WAMIT's, those rows have no damping column.
  const auto lowest = static_cast<std::size_t>(
      std::distance(input.omega.begin(), std::min_element(input.omega.begin(), input.omega.end())));
  const auto highest = static_cast<std::size_t>(
      std::distance(input.omega.begin(), std::max_element(input.omega.begin(), input.omega.end())));
  auto added_mass_bar = [&](const Matrix6d& a, int i, int j) { return a(i, j) / (rho * std::pow(L, 3 + rotations(i, j))); };
  for (auto [period, w] : {std::pair{-1.0, lowest}, std::pair{0.0, highest}})
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j)
        f.added_mass_damping += number(period) + fmt::format(" {:5d} {:5d}", i + 1, j + 1) +
                                number(added_mass_bar(radiation[w].added_mass, i, j)) + "\n";
  for (std::size_t w = 0; w < input.omega.size(); ++w) {
    const double omega = input.omega[w], period = 2 * std::numbers::pi / omega;
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j)
        f.added_mass_damping +=
            number(period) + fmt::format(" {:5d} {:5d}", i + 1, j + 1) +
            number(added_mass_bar(radiation[w].added_mass, i, j)) +
            number(radiation[w].damping(i, j) / (rho * std::pow(L, 3 + rotations(i, j)) * omega)) + "\n";
  }

  // .3 and .4, per period then heading, as WAMIT orders them.
  for (std::size_t w = 0; w < input.omega.size(); ++w) {
    const double period = 2 * std::numbers::pi / input.omega[w];
    for (std::size_t b = 0; b < input.headings.size(); ++b) {
      const Vector6cd x = result.excitation.at(s).at(b).at(w).total();
      const Vector6cd& xi = result.motion.at(s).at(b).at(w);
      for (int i = 0; i < 6; ++i) {
        complex_row(f.excitation, period, input.headings[b] * deg, i,
                    x(i) / (rho * g * std::pow(L, is_rotation(i) ? 3 : 2)));
        complex_row(f.motions, period, input.headings[b] * deg, i, xi(i) * (is_rotation(i) ? L : 1.0));
      }
    }
  }

  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j)
      f.stiffness += fmt::format("{:5d} {:5d}", i + 1, j + 1) +
                     number(result.stiffness(i, j) / (rho * g * std::pow(L, 2 + rotations(i, j)))) + "\n";
  return f;
}

std::vector<std::filesystem::path> write_wamit(const std::filesystem::path& base, const SeakeepingInput& input,
                                               const SeakeepingResult& result, double length) {
  const WamitFiles f = wamit_files(input, result, length);
  const std::vector<std::pair<std::string, const std::string*>> files{
      {".1", &f.added_mass_damping}, {".3", &f.excitation}, {".4", &f.motions}, {".hst", &f.stiffness}};
  std::vector<std::filesystem::path> paths;
  for (const auto& [extension, text] : files) {
    std::filesystem::path p = base;
    p += extension;
    write_file_atomically(p, *text);
    paths.push_back(std::move(p));
  }
  return paths;
}

}  // namespace seastrip::io
