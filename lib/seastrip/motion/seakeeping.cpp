#include "seastrip/motion/seakeeping.hpp"

#include <cmath>
#include <fmt/format.h>

#include "seastrip/core/error.hpp"

namespace seastrip {

SeakeepingResult run_seakeeping(const SeakeepingInput& in, const SectionModel& model) {
  if (in.omega.empty() || in.headings.empty() || in.speeds.empty())
    throw Error("a seakeeping run needs at least one frequency, heading and speed");
  const Hydrostatics& h = in.hydrostatics;
  const Eigen::Vector3d cog = h.centre_of_gravity;
  const StripTheory strips(in.strips, model, in.environment, cog, h.displacement_mass);

  SeakeepingResult out;
  out.mass = rigid_body_mass_matrix(h.mass, in.gyration);
  out.stiffness = h.stiffness;
  if (in.gyration.roll <= 0.0 || in.gyration.pitch <= 0.0 || in.gyration.yaw <= 0.0)
    out.warnings.push_back("a radius of gyration is missing or zero: that rotation has no inertia of its own");

  auto at_zero_speed = [&](double w) { return strips.radiation(w, 0.0); };
  out.heave = natural_mode(2, out.mass, out.stiffness, at_zero_speed);
  out.pitch = natural_mode(4, out.mass, out.stiffness, at_zero_speed);
  out.roll = natural_mode(3, out.mass, out.stiffness, at_zero_speed);
  if (in.roll_damping_fraction > 0.0 && out.roll.frequency > 0.0) {
    out.extra_damping(3, 3) = in.roll_damping_fraction * critical_roll_damping(out.roll, out.mass, out.stiffness);
    out.roll = natural_mode(3, out.mass, out.stiffness, at_zero_speed, out.extra_damping(3, 3));
  }

  const std::size_t ns = in.speeds.size(), nb = in.headings.size(), nw = in.omega.size();
  out.radiation.assign(ns, std::vector<RadiationMatrices>(nw));
  out.excitation.assign(ns, std::vector<std::vector<WaveExcitation>>(nb, std::vector<WaveExcitation>(nw)));
  out.encounter_frequency.assign(ns, std::vector<std::vector<double>>(nb, std::vector<double>(nw)));
  out.motion.assign(ns, std::vector<std::vector<Vector6cd>>(nb, std::vector<Vector6cd>(nw)));
  out.points.assign(ns, std::vector<std::vector<std::vector<PointResponse>>>(
                            nb, std::vector<std::vector<PointResponse>>(nw, std::vector<PointResponse>(in.points.size()))));
  bool slow_encounter = false;
  for (std::size_t s = 0; s < ns; ++s) {
    const double U = in.speeds[s];
    for (std::size_t w = 0; w < nw; ++w) out.radiation[s][w] = strips.radiation(in.omega[w], U);
    for (std::size_t b = 0; b < nb; ++b)
      for (std::size_t w = 0; w < nw; ++w) {
        const double omega = in.omega[w];
        const double k = omega * omega / in.environment.g;
        const double we = omega - k * U * std::cos(in.headings[b]);
        out.encounter_frequency[s][b][w] = we;
        slow_encounter |= U > 0.0 && strips.solve_frequency(we) != std::abs(we);
        out.excitation[s][b][w] = strips.excitation(omega, in.headings[b], U);
        const RadiationMatrices rad = U == 0.0 ? out.radiation[s][w] : strips.radiation(we, U);
        const Vector6cd x =
            solve_motions(we, out.mass, rad, out.extra_damping, out.stiffness, out.excitation[s][b][w].total());
        out.motion[s][b][w] = x;
        const double wr = rad.solved_frequency;
        for (std::size_t p = 0; p < in.points.size(); ++p) {
          PointResponse& r = out.points[s][b][w][p];
          r.motion = point_motion(x, in.points[p], cog);
          r.velocity = std::complex<double>(0.0, wr) * r.motion;
          r.acceleration = -wr * wr * r.motion;
          r.felt_acceleration = felt_acceleration(x, wr, in.points[p], cog, in.environment.g);
        }
      }
  }
  if (slow_encounter)
    out.warnings.push_back(
        "some encounter frequencies are near zero (following seas): the sections were solved at the minimum "
        "frequency of StripTheoryOptions, where linear strip theory is unreliable");
  for (const auto& w : strips.warnings()) out.warnings.push_back(w);
  return out;
}

}  // namespace seastrip
