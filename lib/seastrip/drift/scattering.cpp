#include "seastrip/drift/scattering.hpp"

#include <cmath>
#include <string>

#include "seastrip/core/error.hpp"

namespace seastrip {
namespace {
using cd = std::complex<double>;

// -A / conj(A): the scattering coefficient of one parity (scattering.hpp).
cd parity_scattering(cd amplitude, const char* mode) {
  const double size = std::abs(amplitude);
  if (!(size > 0.0) || !std::isfinite(size))
    throw Error(std::string("beam-sea scattering: the ") + mode +
                " radiation amplitude vanishes, so Newman's relation cannot give the scattering of that parity");
  return -amplitude / std::conj(amplitude);
}
}  // namespace

SectionScattering beam_sea_scattering(const CloseFitSolution& solution, double rho) {
  const auto& port = solution.far_field_amplitude();
  const auto& starboard = solution.far_field_amplitude_starboard();
  if (!solution.panels().mirrored()) {
    // Solved in full: symmetric only if the far field is (A' = -A for sway, A' = A for heave).
    const double scale = std::abs(port[0]) + std::abs(port[1]);
    if (std::abs(starboard[0] + port[0]) > 1e-6 * scale || std::abs(starboard[1] - port[1]) > 1e-6 * scale)
      throw Error("beam-sea scattering: the section is not mirror-symmetric (Newman's relation needs symmetry)");
  }
  const cd s_sym = parity_scattering(port[1], "heave");
  const cd s_anti = parity_scattering(port[0], "sway");
  SectionScattering out{0.5 * (s_sym + s_anti), 0.5 * (s_sym - s_anti)};
  // Energy check of the amplitudes (close_fit.hpp: b_jj = rho omega |A_j|^2 for a symmetric section).
  const SectionCoefficients& c = solution.coefficients();
  auto agrees = [&](cd amplitude, double b) {
    const double far = rho * c.omega * std::norm(amplitude);
    return b > 0.0 && far > 0.75 * b && far < 1.25 * b;
  };
  out.resolved = agrees(port[1], c.b33) && agrees(port[0], c.b22);
  return out;
}

SectionFarField section_far_field(const CloseFitSolution& solution, const SectionScattering& scattering, cd incident,
                                  const std::array<cd, 3>& xi, bool towards_port, double g) {
  const double omega = solution.coefficients().omega;
  const double K = omega * omega / g;
  const auto& port = solution.far_field_amplitude();
  const auto& starboard = solution.far_field_amplitude_starboard();
  const auto& lee = towards_port ? port : starboard;
  const auto& weather = towards_port ? starboard : port;
  // By the mirror symmetry R and T are the same for a wave from either side.
  SectionFarField out{scattering.reflection * incident, scattering.transmission * incident};
  for (std::size_t j = 0; j < 3; ++j) {
    out.transmitted += K * lee[j] * xi[j];
    out.reflected += K * weather[j] * xi[j];
  }
  return out;
}

double far_field_drift(const SectionFarField& waves, cd incident, double rho, double g) {
  return 0.25 * rho * g * (std::norm(incident) + std::norm(waves.reflected) - std::norm(waves.transmitted));
}

}  // namespace seastrip
