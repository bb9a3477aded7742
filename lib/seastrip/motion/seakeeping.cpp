#include "seastrip/motion/seakeeping.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <exception>
#include <fmt/format.h>
#include <fmt/ranges.h>
#include <functional>
#include <map>
#include <optional>

#include "seastrip/core/dof.hpp"
#include "seastrip/core/error.hpp"
#include "seastrip/core/interpolation.hpp"
#include "seastrip/core/parallel.hpp"
#include "seastrip/wave/dispersion.hpp"

namespace seastrip {
namespace {

void fill_points(const SeakeepingInput& in, const Vector6cd& x, double wr, std::size_t b, std::size_t w,
                 std::vector<PointResponse>& points) {
  const double k = wavenumber(in.omega[w], in.environment);
  for (std::size_t p = 0; p < in.points.size(); ++p)
    points[p] = point_response(x, wr, k, in.headings[b], in.points[p], in.hydrostatics.centre_of_gravity,
                               in.environment.g);
}

Vector6cd solve_with_roll(const SeakeepingResult& r, const RadiationMatrices& rad, double we, const Vector6cd& force,
                          double viscous_roll) {
  Matrix6d extra = r.extra_damping;
  extra(dof::roll, dof::roll) += viscous_roll;
  return solve_motions(we, r.mass, rad, extra, r.stiffness, force);
}

// An error of a section or of the equations of motion, with the condition
// that caused it: the wave frequency (and its place in the run's list), the
// heading and the speed.
[[noreturn]] void rethrow_at(const Error& e, const SeakeepingInput& in, std::size_t w, std::optional<std::size_t> b,
                             double speed) {
  const std::string heading =
      b ? fmt::format(", heading {:g} deg", in.headings[*b] * 180.0 / 3.141592653589793238) : std::string();
  throw Error(fmt::format("at wave frequency omega = {:g} rad/s (frequency {} of {}){}, speed {:g} m/s: {}", in.omega[w],
                          w + 1, in.omega.size(), heading, speed, e.what()));
}

}  // namespace

PointResponse point_response(const Vector6cd& x, double we, double k, double heading, const Eigen::Vector3d& point,
                             const Eigen::Vector3d& cog, double g) {
  PointResponse r;
  r.motion = point_motion(x, point, cog);
  r.velocity = std::complex<double>(0.0, we) * r.motion;
  r.acceleration = -we * we * r.motion;
  r.felt_acceleration = felt_acceleration(x, we, point, cog, g);
  r.relative_motion = r.motion(dof::heave) - incident_wave_elevation(k, heading, point.x(), point.y());
  return r;
}

double roll_damping_ratio(const SeakeepingResult& r, const RadiationMatrices& rad, double viscous_roll) {
  const double c = r.stiffness(dof::roll, dof::roll), m = r.mass(dof::roll, dof::roll) + rad.added_mass(dof::roll, dof::roll);
  if (!(c > 0.0) || !(m > 0.0)) return 0.0;
  return (rad.damping(dof::roll, dof::roll) + r.extra_damping(dof::roll, dof::roll) + viscous_roll) / (2.0 * std::sqrt(m * c));
}

void resolve_motion(const SeakeepingInput& in, SeakeepingResult& r, std::size_t s, std::size_t b, std::size_t w,
                    double viscous_roll) {
  const RadiationMatrices& rad = r.encounter_radiation(s, b, w);
  const Vector6cd x =
      solve_with_roll(r, rad, r.encounter_frequency(s, b, w), r.excitation(s, b, w).total(), viscous_roll);
  r.motion(s, b, w) = x;
  fill_points(in, x, rad.solved_frequency, b, w, r.points(s, b, w));
}

SeakeepingResult run_seakeeping(const SeakeepingInput& in, const SectionModel& model,
                                const SeakeepingProgress& progress) {
  if (in.omega.empty() || in.headings.empty() || in.speeds.empty())
    throw Error("a seakeeping run needs at least one frequency, heading and speed");
  const Hydrostatics& h = in.hydrostatics;
  const StripTheory strips(in.strips, model, in.environment, h.centre_of_gravity, h.displacement_mass, in.strip_theory);
  return run_seakeeping(in, strips, progress);
}

namespace {

TransomReport transom_report(const SeakeepingInput& in, const StripTheory& strips) {
  TransomReport t;
  t.mode = in.strip_theory.transom;
  t.critical_froude_number = in.strip_theory.transom_froude_number;
  t.geometry = strips.transom();
  for (double U : in.speeds) t.speeds.push_back(strips.transom_decision(U));
  return t;
}

// What `transom: auto` decided at the run's speeds, where it decided anything
// (a wetted transom and a speed above zero): the user should know that the
// terms that change pitch at speed most are in or out by a rule.
std::optional<std::string> transom_warning(const TransomReport& t) {
  if (t.mode != TransomTerms::automatic || !t.geometry.wetted) return std::nullopt;
  std::vector<std::string> on, off;
  for (const TransomDecision& d : t.speeds) {
    if (d.speed == 0.0) continue;
    (d.applied ? on : off).push_back(fmt::format("U = {:.4g} m/s (Fn_T {:.3g})", d.speed, d.froude_number));
  }
  if (on.empty() && off.empty()) return std::nullopt;
  std::string w = fmt::format("transom at x = {:.4g} m (immersed area {:.3g} m^2, draft {:.3g} m): transom: auto", t.geometry.x,
                              t.geometry.area, t.geometry.draft);
  std::vector<std::string> parts;
  if (!on.empty())
    parts.push_back(fmt::format("applies STF's end terms at {}, where Fn_T >= {:.3g} and the flow leaves the transom dry",
                                fmt::join(on, ", "), t.critical_froude_number));
  if (!off.empty())
    parts.push_back(fmt::format("leaves them out at {}, where Fn_T < {:.3g}: a wet transom, the flow behind it recirculates",
                                fmt::join(off, ", "), t.critical_froude_number));
  w += fmt::format(" {}", fmt::join(parts, "; it "));
  w += " (analysis.numerics.transom: on or off overrides)";
  return w;
}

}  // namespace

SeakeepingResult run_seakeeping(const SeakeepingInput& in, const StripTheory& strips,
                                const SeakeepingProgress& progress) {
  if (in.omega.empty() || in.headings.empty() || in.speeds.empty())
    throw Error("a seakeeping run needs at least one frequency, heading and speed");
  const Hydrostatics& h = in.hydrostatics;
  const Eigen::Vector3d cog = h.centre_of_gravity;

  SeakeepingResult out;
  out.numerics = {{"method", std::string(strips.model().name())}, {"strips", static_cast<int>(in.strips.size())}};
  for (auto& s : strips.model().settings()) out.numerics.push_back(std::move(s));
  for (auto& s : strips.settings()) out.numerics.push_back(std::move(s));
  out.mass = rigid_body_mass_matrix(h.mass, in.gyration);
  out.stiffness = h.stiffness;
  if (in.gyration.roll <= 0.0 || in.gyration.pitch <= 0.0 || in.gyration.yaw <= 0.0)
    out.warnings.push_back("a radius of gyration is missing or zero: that rotation has no inertia of its own");

  // Natural modes at zero speed. The fixed-point iteration first runs on the
  // zero-speed coefficients of the wave frequencies, interpolated (sections
  // already solved, nothing new, while it stays between the lowest and the
  // highest wave frequency; outside them each evaluation is exact), then is
  // polished with exact coefficients from there, which takes two new section
  // solves per mode on the shipped hulls (three at most there) instead of ten
  // or twenty.
  const std::size_t ns = in.speeds.size(), nb = in.headings.size(), nw = in.omega.size();
  // Units of work: the zero-speed grid, then every (speed, frequency).
  const std::size_t total_work = nw * (ns + 1);
  std::size_t work_done = 0;
  auto advance = [&] {
    if (progress) progress(++work_done, total_work);
  };
  std::vector<RadiationMatrices> grid(nw);
  try {
    strips.plan_frequencies(in.omega, 0.0);  // all the zero-speed sections at once, on all cores
  } catch (const Error& e) {
    throw Error(fmt::format("at the case's wave frequencies, speed 0 m/s: {}", e.what()));
  }
  for (std::size_t w = 0; w < nw; ++w) {
    try {
      grid[w] = strips.radiation(in.omega[w], 0.0);
    } catch (const Error& e) {
      rethrow_at(e, in, w, std::nullopt, 0.0);
    }
    advance();
  }
  auto exact = [&](double w) { return strips.radiation(w, 0.0); };
  // Between the wave frequencies: 4-point Lagrange in ln omega (the encounter
  // grid's interpolation, strip_theory.cpp), the nodes around w, shifted in at
  // the ends; with fewer than four frequencies, linear. (Frequencies given out
  // of order, which a case file refuses but the library takes, are not
  // interpolated between: every evaluation is then exact.)
  const bool increasing = std::adjacent_find(in.omega.begin(), in.omega.end(), std::greater_equal<>()) == in.omega.end();
  auto interpolated = [&](double w) {
    const std::size_t n = in.omega.size();
    if (n < 2 || !increasing || w <= in.omega.front() || w >= in.omega.back()) return exact(w);
    const std::size_t j = static_cast<std::size_t>(std::upper_bound(in.omega.begin(), in.omega.end(), w) - in.omega.begin());
    RadiationMatrices r;
    r.encounter_frequency = r.solved_frequency = w;
    auto linear = [&] {
      const double t = (w - in.omega[j - 1]) / (in.omega[j] - in.omega[j - 1]);
      r.added_mass = (1.0 - t) * grid[j - 1].added_mass + t * grid[j].added_mass;
      r.damping = (1.0 - t) * grid[j - 1].damping + t * grid[j].damping;
      return r;
    };
    if (n < 4) return linear();
    const std::size_t j0 = std::min(std::max<std::size_t>(j, 2) - 2, n - 4);
    std::array<double, 4> x;
    for (std::size_t a = 0; a < 4; ++a) x[a] = std::log(in.omega[j0 + a]);
    const std::array<double, 4> weight = lagrange_weights(x, std::log(w));
    // A step in the coefficients between two nodes (close-fit's panel count,
    // Lewis's truncation) reaches the interpolant multiplied by up to the sum
    // of the weights' magnitudes, the Lebesgue function at w: 1 to 1.25 on the
    // middle interval of four uniform nodes, at most 1.63 on an end one. Two
    // wave frequencies close together beside wider gaps (0.6 and 0.6001
    // between 0.4 and 0.8) make it ~2000; above 3, linear between the two
    // frequencies around w instead, whose weights lie in [0, 1]. (The encounter
    // grid keeps its stencils near-uniform by passing over crowded nodes,
    // strip_theory.cpp; here the nodes are the case's.)
    if (std::abs(weight[0]) + std::abs(weight[1]) + std::abs(weight[2]) + std::abs(weight[3]) > 3.0) return linear();
    r.added_mass.setZero();
    r.damping.setZero();
    for (std::size_t a = 0; a < 4; ++a) {
      r.added_mass += weight[a] * grid[j0 + a].added_mass;
      r.damping += weight[a] * grid[j0 + a].damping;
    }
    return r;
  };
  // The iteration on the interpolated coefficients lands within the
  // interpolation's error of the root (1e-7 to 2e-5 relative on the shipped
  // hulls: close-fit's panel count, adapted to the frequency, jumps between
  // wave frequencies), and the difference quotient of its last two
  // evaluations gives the slope there to about 1e-3, so that the exact
  // iteration mostly needs two new solves of every section per mode, its start
  // and one Newton step from it; on the shipped hulls at most the three it took
  // from the linear interpolation's start, 1e-4 off
  // (tests/motion/test_natural_modes.cpp). A start further off (a root outside
  // the wave frequencies, or where the interpolation fell back to linear)
  // costs more exact steps.
  auto mode = [&](int dof) {
    const NaturalMode first = natural_mode(dof, out.mass, out.stiffness, interpolated);
    return natural_mode(dof, out.mass, out.stiffness, exact, 0.0, first.frequency, first.slope);
  };
  out.heave = mode(dof::heave);
  out.pitch = mode(dof::pitch);
  out.roll = mode(dof::roll);
  if (in.roll_damping.critical_fraction > 0.0 && out.roll.frequency > 0.0) {
    out.extra_damping(dof::roll, dof::roll) = in.roll_damping.critical_fraction * critical_roll_damping(out.roll, out.mass, out.stiffness);
    out.roll.damping_ratio += in.roll_damping.critical_fraction;  // B_extra / (2 sqrt((I44 + A44) C44)) at the same frequency
  }

  out.radiation.assign(ns, std::vector<RadiationMatrices>(nw));
  const GridShape shape{ns, nb, nw};
  out.excitation = ResultGrid<WaveExcitation>(shape);
  out.encounter_frequency = ResultGrid<double>(shape);
  out.encounter_radiation = ResultGrid<RadiationMatrices>(shape);
  const bool viscous = in.roll_damping.viscous != ViscousRollDamping::none;
  std::unique_ptr<ViscousRollDampingModel> roll_model;
  double worst_omega = 0.0, worst_roll = 0.0, worst_speed = 0.0;
  if (viscous) {
    roll_model = std::make_unique<ViscousRollDampingModel>(in.strips, cog.z(), in.roll_damping, in.environment);
    out.viscous_warnings = roll_model->warnings();
    out.roll_linearisation = ResultGrid<RollLinearisation>(shape);
    if (!(in.roll_damping.wave_amplitude > 0.0)) throw Error("roll damping: the wave amplitude must be positive");
  }
  out.motion = ResultGrid<Vector6cd>(shape);
  out.points = ResultGrid<std::vector<PointResponse>>(shape, std::vector<PointResponse>(in.points.size()));
  bool slow_encounter = false;
  {
    // Every frequency of oscillation the forward speeds will ask for, planned
    // and solved at once (StripTheory::plan_frequencies): the speeds share the
    // encounter-frequency grid's nodes.
    std::map<double, std::vector<double>> asked;
    for (double U : in.speeds) {
      if (U == 0.0) continue;
      std::vector<double>& at = asked[U];
      at.assign(in.omega.begin(), in.omega.end());
      for (std::size_t w = 0; w < nw; ++w)
        for (std::size_t b = 0; b < nb; ++b)
          at.push_back(in.omega[w] - wavenumber(in.omega[w], in.environment) * U * std::cos(in.headings[b]));
    }
    if (!asked.empty()) try {
        strips.plan_frequencies(asked);
      } catch (const Error& e) {
        throw Error(fmt::format("at the encounter frequencies of the forward speeds: {}", e.what()));
      }
  }
  for (std::size_t s = 0; s < ns; ++s) {
    const double U = in.speeds[s];
    for (std::size_t w = 0; w < nw; ++w) try {
        out.radiation[s][w] = U == 0.0 ? grid[w] : strips.radiation(in.omega[w], U);
      } catch (const Error& e) {
        rethrow_at(e, in, w, std::nullopt, U);
      }
    // The wave excitation of every frequency-heading pair of this speed, on all
    // cores (core/parallel.hpp): each is a sum over the strips of solutions
    // already solved, independent of the others. An error stays with its pair
    // and is raised where the loop below reaches that pair, as one loop did.
    std::vector<std::exception_ptr> excitation_error(nw * nb);
    parallel_for(nw * nb, [&](std::size_t t) {
      const std::size_t w = t / nb, b = t % nb;
      try {
        out.excitation(s, b, w) = strips.excitation(in.omega[w], in.headings[b], U);
      } catch (...) {
        excitation_error[t] = std::current_exception();
      }
    });
    for (std::size_t w = 0; w < nw; ++w) {
      for (std::size_t b = 0; b < nb; ++b) try {
        const double omega = in.omega[w];
        const double k = wavenumber(omega, in.environment);  // finite depth too
        const double we = omega - k * U * std::cos(in.headings[b]);
        out.encounter_frequency(s, b, w) = we;
        slow_encounter |= U > 0.0 && strips.solve_frequency(we) != std::abs(we);
        if (excitation_error[w * nb + b]) std::rethrow_exception(excitation_error[w * nb + b]);
        const RadiationMatrices rad = U == 0.0 ? out.radiation[s][w] : strips.radiation(we, U);
        out.encounter_radiation(s, b, w) = rad;
        const Vector6cd force = out.excitation(s, b, w).total();
        Vector6cd x = solve_with_roll(out, rad, we, force, 0.0);
        const double wr = rad.solved_frequency;
        if (viscous) {
          RollLinearisation& lin = out.roll_linearisation(s, b, w);
          lin = linearise_regular(*roll_model, in.linearisation, in.roll_damping.wave_amplitude, wr, U,
                                  std::abs(x(dof::roll)), [&](double b44) {
                                    x = solve_with_roll(out, rad, we, force, b44);
                                    return std::abs(x(dof::roll));
                                  });
          lin.damping_ratio = roll_damping_ratio(out, rad, lin.viscous_damping);
          // Each kind of excursion is flagged once, at its worst over the run.
          worst_omega = std::max(worst_omega, wr);
          worst_roll = std::max(worst_roll, lin.roll_amplitude);
          worst_speed = std::max(worst_speed, U);
        }
        out.motion(s, b, w) = x;
        fill_points(in, x, wr, b, w, out.points(s, b, w));
      } catch (const Error& e) {
        rethrow_at(e, in, w, b, U);
      }
      advance();
    }
  }
  if (slow_encounter)
    out.warnings.push_back(
        "some encounter frequencies are near zero (following seas): the sections were solved at the minimum "
        "frequency of StripTheoryOptions, where linear strip theory is unreliable");
  for (const auto& w : strips.warnings()) out.warnings.push_back(w);
  out.transom = transom_report(in, strips);
  if (auto w = transom_warning(out.transom)) out.warnings.push_back(std::move(*w));
  for (const auto& w : out.viscous_warnings) out.warnings.push_back(w);
  if (viscous)
    for (const auto& w : roll_model->condition_warnings(worst_omega, worst_roll, worst_speed)) {
      out.viscous_warnings.push_back(w);
      out.warnings.push_back(w);
    }
  if (viscous) {
    int failed = 0;
    for (const auto& bs : out.roll_linearisation)
      for (const auto& ws : bs)
        for (const auto& l : ws) failed += l.converged ? 0 : 1;
    if (failed > 0)
      out.warnings.push_back(fmt::format("roll damping: the linearisation did not converge at {} conditions", failed));
  }
  return out;
}

}  // namespace seastrip
