// Strip theory with forward speed (STF 1970) on a Wigley hull: what must hold
// whatever the section method.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <initializer_list>
#include <string>
#include <memory>
#include <utility>
#include <vector>
#include <numbers>

#include "journee_wigley.hpp"
#include "seastrip/core/dof.hpp"
#include "seastrip/geometry/slicer.hpp"
#include "seastrip/motion/motions.hpp"
#include "seastrip/strip/strip_theory.hpp"

namespace seastrip {
namespace {

constexpr double pi = std::numbers::pi;

// Journee's Wigley I (journee_wigley.hpp) on 20 strips.
struct Wigley {
  Environment env;
  FloatingHull hull;
  Hydrostatics hydro;
  std::vector<Strip> strips;
  Wigley() {
    const test::FloatingWigley w = test::float_wigley(test::journee_wigley_1, test::journee_wigley_1.parameters());
    env = w.environment;
    hull = w.hull;
    hydro = w.hydrostatics;
    strips = MeshSlicer(hull.mesh).strips({20, StripSpacing::uniform});
  }
};

// The STF identities below hold for the formulas as such, so they are checked
// with every encounter frequency solved exactly (no interpolation between
// grid nodes; EncounterGridInterpolation measures what that adds).
StripTheoryOptions exact_encounter() {
  StripTheoryOptions o;
  o.encounter_frequency_step = 0.0;
  return o;
}

// The waves of the grid-accuracy tests: Wigley I at Fn 0.3 (U = 1.628 m/s),
// omega 2-12 rad/s from 7 headings (0-180 deg), where the grid's step grows
// away from K d ~ 0.1-0.25 (strip_theory.cpp, encounter_grid).
struct SevenHeadings {
  static constexpr double speed = 1.628;
  std::vector<double> omegas, headings;
  std::vector<std::pair<double, double>> waves;  // (omega, beta), omega-major
  std::vector<double> encounter;                 // omega_e of each wave
  explicit SevenHeadings(const Environment& env) {
    for (double omega = 2.0; omega <= 12.0; omega += 0.2) omegas.push_back(omega);
    for (int b = 0; b <= 6; ++b) headings.push_back(b * pi / 6.0);
    for (double omega : omegas)
      for (double beta : headings) {
        waves.emplace_back(omega, beta);
        encounter.push_back(omega - omega * omega / env.g * speed * std::cos(beta));
      }
  }
  // The RAOs of these waves at the speed, each omega_e as `st` serves it.
  std::vector<Vector6cd> raos(const StripTheory& st, const Wigley& w) const {
    const Matrix6d mass = rigid_body_mass_matrix(w.hydro.mass, {0.12, 0.75, 0.75});
    std::vector<Vector6cd> x;
    for (std::size_t q = 0; q < waves.size(); ++q)
      x.push_back(solve_motions(encounter[q], mass, st.radiation(encounter[q], speed), Matrix6d::Zero(),
                                w.hydro.stiffness, st.excitation(waves[q].first, waves[q].second, speed).total()));
    return x;
  }
};

// The largest complex difference of x from the reference relative to the
// mode's largest reference amplitude, over the six modes (those without
// excitation skipped).
double worst_relative_difference(const std::vector<Vector6cd>& x, const std::vector<Vector6cd>& reference) {
  double worst = 0.0;
  for (int j = 0; j < 6; ++j) {
    double largest = 0.0, error = 0.0;
    for (std::size_t q = 0; q < reference.size(); ++q) {
      largest = std::max(largest, std::abs(reference[q](j)));
      error = std::max(error, std::abs(x[q](j) - reference[q](j)));
    }
    if (largest > 0.0) worst = std::max(worst, error / largest);
  }
  return worst;
}

// The grid's interpolation against exact solves at Fn = 0.3 for waves of the
// given headings [deg] and frequencies: the largest error of the wave force and
// of A and B, each relative to the largest term of its quantity.
struct GridErrors {
  double force = 0.0, radiation = 0.0;
};
GridErrors grid_errors(const char* method, std::initializer_list<double> headings_deg,
                       std::initializer_list<double> omegas) {
  const Wigley w;
  const auto model = make_section_model(method);
  const StripTheory exact(w.strips, *model, w.env, w.hydro.centre_of_gravity, w.hydro.displacement_mass,
                          exact_encounter());
  const StripTheory grid(w.strips, *model, w.env, w.hydro.centre_of_gravity, w.hydro.displacement_mass);
  const double U = 1.628;
  GridErrors worst;
  for (double deg : headings_deg)
    for (double omega : omegas) {
      const double beta = deg * pi / 180.0;
      const Vector6cd fe = exact.excitation(omega, beta, U).total(), fg = grid.excitation(omega, beta, U).total();
      worst.force = std::max(worst.force, (fe - fg).cwiseAbs().maxCoeff() / fe.cwiseAbs().maxCoeff());
      const double we = omega - omega * omega / w.env.g * U * std::cos(beta);
      const RadiationMatrices re = exact.radiation(we, U), rg = grid.radiation(we, U);
      worst.radiation = std::max(worst.radiation, (re.added_mass - rg.added_mass).cwiseAbs().maxCoeff() /
                                                      re.added_mass.cwiseAbs().maxCoeff());
      worst.radiation = std::max(worst.radiation,
                                 (re.damping - rg.damping).cwiseAbs().maxCoeff() / re.damping.cwiseAbs().maxCoeff());
    }
  return worst;
}

class ForwardSpeed : public ::testing::TestWithParam<const char*> {};

TEST_P(ForwardSpeed, BeamSeasSeeNoEncounterShift) {
  // In beam seas omega_e = omega: sway, heave and roll forces are those at zero
  // speed (the Wigley hull has no transom), pitch and yaw gain only STF's
  // -U/(i omega) int h3 and +U/(i omega) int h2 (eqs. 40-41).
  const Wigley w;
  const auto model = make_section_model(GetParam());
  const StripTheory st(w.strips, *model, w.env, w.hydro.centre_of_gravity, w.hydro.displacement_mass,
                       exact_encounter());
  ASSERT_FALSE(st.has_transom());
  const double omega = 5.0, U = 1.085;
  const WaveExcitation f0 = st.excitation(omega, pi / 2, 0.0), fu = st.excitation(omega, pi / 2, U);
  const double scale = f0.total().cwiseAbs().maxCoeff();
  for (int j : {1, 2, 3}) EXPECT_NEAR(std::abs(fu.total()(j) - f0.total()(j)), 0.0, 1e-9 * scale) << "dof " << j;
  EXPECT_GT(std::abs(fu.total()(4) - f0.total()(4)), 0.0);
}

TEST_P(ForwardSpeed, RadiationReducesToZeroSpeed) {
  const Wigley w;
  const auto model = make_section_model(GetParam());
  const StripTheory st(w.strips, *model, w.env, w.hydro.centre_of_gravity, w.hydro.displacement_mass,
                       exact_encounter());
  const RadiationMatrices r0 = st.radiation(6.0, 0.0), r = st.radiation(6.0, 1e-9);
  EXPECT_NEAR((r.added_mass - r0.added_mass).cwiseAbs().maxCoeff(), 0.0, 1e-6 * r0.added_mass.cwiseAbs().maxCoeff());
  EXPECT_NEAR((r.damping - r0.damping).cwiseAbs().maxCoeff(), 0.0, 1e-6 * r0.damping.cwiseAbs().maxCoeff());
}

TEST_P(ForwardSpeed, HeadAndFollowingSeasGiveFiniteMotions) {
  // Following seas at a speed where the waves overtake the ship (omega_e < 0)
  // and where it rides with them (omega_e ~ 0, solved at the minimum frequency).
  const Wigley w;
  const auto model = make_section_model(GetParam());
  const StripTheory st(w.strips, *model, w.env, w.hydro.centre_of_gravity, w.hydro.displacement_mass);
  const Matrix6d mass = rigid_body_mass_matrix(w.hydro.mass, {0.12, 0.75, 0.75});
  const double U = 1.628;
  for (double heading : {pi, 0.0})
    for (double omega : {2.0, 6.0, 12.0}) {
      const double k = omega * omega / w.env.g;
      const double we = omega - k * U * std::cos(heading);
      const Vector6cd x = solve_motions(we, mass, st.radiation(we, U), Matrix6d::Zero(), w.hydro.stiffness,
                                        st.excitation(omega, heading, U).total());
      EXPECT_TRUE(x.allFinite()) << "heading " << heading << " omega " << omega;
      EXPECT_LT(std::abs(x(2)), 10.0);
    }
}

TEST_P(ForwardSpeed, EncounterGridInterpolation) {
  // The default run solves the sections on a grid of encounter frequencies
  // and interpolates A, B, F (StripTheoryOptions). Against exact solves at
  // every omega_e, Fn = 0.3, headings 30-150 deg, omega 3-12: the largest
  // error relative to the largest term of each quantity. On the uniform 1%
  // grid this was measured at 2e-5 (close-fit, fixed panels) to 6e-5 (Lewis,
  // whose adaptive multipole truncation adds ~1e-6 wiggles), and 2e-4 at 2%.
  // On today's grid (2% where the coefficients turn, growing linearly with
  // the frequency above there up to 15x (35% apart), interpolated in 1/omega^2 above
  // K d = 1, b and the diffraction force as b / omega_e and F_D / omega_e,
  // STF's speed terms at omega_e itself: strip_theory.cpp, encounter_grid):
  // forces 3e-15 (half-circle, whose diffraction force is omega_e times a
  // function that these stencils take exactly), 1.6e-5 (Lewis), 1.07e-4
  // (close-fit, with panels adapted to the frequency); A and B 5.1e-5,
  // 2.1e-5, 1.1e-4 (the square-root law in ln omega up to 10% before:
  // forces 1.4e-7, 1.8e-5, 8.7e-5; A and B 2.4e-6, 1.2e-5, 7.3e-5). Lewis's
  // error depends on where the nodes fall (1.6e-5 to 1.9e-4 at 26.7 rad/s
  // for laws that move the nodes by a fraction of a step). 2e-4 is still far
  // below strip theory's own error.
  const GridErrors e = grid_errors(GetParam(), {150.0, 120.0, 30.0}, {3.3, 5.15, 7.7, 10.6});
  EXPECT_LT(e.force, 2e-4);
  EXPECT_LT(e.radiation, 2e-4);
}

TEST_P(ForwardSpeed, EncounterGridInterpolationInShortWaves) {
  // The same comparison where the waves are short: Fn = 0.3, headings
  // 120-180 deg, omega 10-14 rad/s, so omega_e 18-46 rad/s (K d 5 to 33 with
  // d = 0.15 m, the half-breadth; the test above reaches K d = 11). Measured on
  // today's grid: half-circle A and B 6.5e-5, forces 2.6e-14 (as above, taken
  // exactly); Lewis 1.0e-4 and 8.5e-4; close-fit 3.5e-3 and 9.1e-4. Lewis's
  // multipole truncation and close-fit's panels, at their 64-panel cap from
  // omega = 8.6 rad/s on (under-resolved, a warning says so), make their
  // coefficients rough there, and the 4-point stencils do not follow the
  // roughness: the 2e-4 of the test above holds only where a method resolves
  // the waves. Bounds: about 3 times the measured, so that a coarser grid in
  // short waves shows (steps uniform in 1/omega^2 above K d = 10, 65% apart at
  // most, took the half-circle's 6.5e-5 to 2.25e-4; docs/performance.md).
  const std::string method = GetParam();
  const GridErrors e = grid_errors(method.c_str(), {180.0, 150.0, 120.0}, {10.0, 11.0, 12.1, 13.3, 14.0});
  EXPECT_LT(e.force, method == "halfcircle" ? 1e-12 : 2.5e-3);
  EXPECT_LT(e.radiation, method == "halfcircle" ? 2e-4 : method == "lewis" ? 3e-4 : 1e-2);
}

TEST_P(ForwardSpeed, GridRaosAgainstExactSolves) {
  // What the grid's interpolation adds to a run's answer: RAOs of a planned
  // run (SevenHeadings) against a run with every omega_e solved exactly.
  // Error: the largest complex difference relative to the mode's largest
  // amplitude, over the modes the waves excite (surge, heave and pitch have
  // no beam-sea zero; sway, roll and yaw, zero in head and following seas,
  // included). The grid must also take fewer solves than the exact run.
  const Wigley w;
  const auto model = make_section_model(GetParam());
  const SevenHeadings run(w.env);
  const double U = SevenHeadings::speed;
  const StripTheory exact(w.strips, *model, w.env, w.hydro.centre_of_gravity, w.hydro.displacement_mass,
                          exact_encounter());
  const StripTheory grid(w.strips, *model, w.env, w.hydro.centre_of_gravity, w.hydro.displacement_mass);
  exact.plan_frequencies(run.encounter, U);
  const std::vector<Vector6cd> xe = run.raos(exact, w);
  grid.plan_frequencies(run.encounter, U);
  const std::vector<Vector6cd> xg = run.raos(grid, w);
  EXPECT_FALSE(grid.solves_exactly_at(U));
  EXPECT_LT(grid.solved_frequency_count(), exact.solved_frequency_count());
  const double worst = worst_relative_difference(xg, xe);
  // Measured (109 grid solves against 349 exact; 157 with the square-root
  // law in ln omega before): half-circle 1.1e-6, Lewis 4.2e-6 (1.5e-6, 3.6e-6
  // before), the grid's own interpolation error; close-fit 1.07e-4 (1.0e-4),
  // set by its frequency-adapted panel count jumping between nodes (the same
  // from 0.5% to 4% steps). Bounds: 2.4 to 9 times those.
  EXPECT_LT(worst, std::string(GetParam()) == "closefit" ? 3e-4 : 1e-5);
}

TEST_P(ForwardSpeed, PlannedFrequenciesGiveTheSameResults) {
  // plan_frequencies solves what a run will ask for in one batch on all cores.
  // Zero speed: the same numbers as solving on demand. Forward speed, few
  // encounter frequencies (one heading): exact solves, fewer than the grid
  // stencils' nodes, equal to a run with every omega_e solved exactly; many
  // (13 headings, 150-180 deg): the grid, equal to the unplanned grid.
  const Wigley w;
  const auto model = make_section_model(GetParam());
  auto make = [&](StripTheoryOptions o = {}) {
    return std::make_unique<StripTheory>(w.strips, *model, w.env, w.hydro.centre_of_gravity,
                                         w.hydro.displacement_mass, o);
  };
  const double U = 1.628;
  const std::vector<double> omegas{2.0, 4.0, 6.0, 8.0, 10.0};
  auto encounter = [&](double omega, double beta) { return omega - omega * omega / w.env.g * U * std::cos(beta); };
  auto same = [](const RadiationMatrices& a, const RadiationMatrices& b, const WaveExcitation& fa,
                 const WaveExcitation& fb) {
    return a.added_mass == b.added_mass && a.damping == b.damping && fa.total() == fb.total();
  };
  {
    const auto planned = make(), on_demand = make();
    planned->plan_frequencies(omegas, 0.0);
    EXPECT_EQ(planned->solved_frequency_count(), omegas.size());
    for (double omega : omegas)
      EXPECT_TRUE(same(planned->radiation(omega, 0.0), on_demand->radiation(omega, 0.0),
                       planned->excitation(omega, pi, 0.0), on_demand->excitation(omega, pi, 0.0)));
  }
  {
    const auto planned = make(), exact = make(exact_encounter());
    std::vector<double> asked;
    for (double omega : omegas) asked.push_back(encounter(omega, pi));
    planned->plan_frequencies(asked, U);
    EXPECT_TRUE(planned->solves_exactly_at(U));
    EXPECT_EQ(planned->solved_frequency_count(), omegas.size());
    for (double omega : omegas) {
      const double we = encounter(omega, pi);
      EXPECT_TRUE(same(planned->radiation(we, U), exact->radiation(we, U), planned->excitation(omega, pi, U),
                       exact->excitation(omega, pi, U)))
          << omega;
    }
    EXPECT_EQ(planned->solved_frequency_count(), omegas.size());  // nothing solved on demand
  }
  {
    const auto planned = make(), grid = make();
    std::vector<double> asked;
    for (double omega = 2.0; omega <= 12.0; omega += 0.1)
      for (int b = 0; b <= 12; ++b) asked.push_back(encounter(omega, pi - b * pi / 72.0));
    planned->plan_frequencies(asked, U);
    EXPECT_FALSE(planned->solves_exactly_at(U));
    const std::size_t solved = planned->solved_frequency_count();
    EXPECT_LT(solved, asked.size() / 2);
    for (double omega : {3.3, 7.7})
      for (double beta : {pi, 5.0 * pi / 6.0}) {
        const double we = encounter(omega, beta);
        EXPECT_TRUE(same(planned->radiation(we, U), grid->radiation(we, U), planned->excitation(omega, beta, U),
                         grid->excitation(omega, beta, U)));
      }
    EXPECT_EQ(planned->solved_frequency_count(), solved);
  }
}

TEST_P(ForwardSpeed, SpeedsPlannedTogetherShareTheGrid) {
  // Head seas at Fn 0.2 and 0.3, omega 2-14 rad/s (the shipped Wigley I case).
  // Planned one speed at a time, each speed's 61 encounter frequencies are
  // fewer than its own stencils' nodes, and each is solved exactly. Planned
  // together, the two speeds' stencils share most nodes, and the grid needs
  // fewer solves in all than exact solves of both: both speeds go on the grid,
  // and their RAOs stay within the grid's error of exact solves.
  const Wigley w;
  const auto model = make_section_model(GetParam());
  const Matrix6d mass = rigid_body_mass_matrix(w.hydro.mass, {0.12, 0.75, 0.75});
  std::vector<double> omegas;
  for (int i = 0; i <= 60; ++i) omegas.push_back(2.0 + 0.2 * i);
  const std::vector<double> speeds{1.085, 1.628};
  auto encounter = [&](double omega, double U) { return omega + omega * omega / w.env.g * U; };
  std::map<double, std::vector<double>> asked;
  for (double U : speeds) {
    asked[U] = omegas;
    for (double omega : omegas) asked[U].push_back(encounter(omega, U));
  }
  // The wave frequencies solved first, as a run solves them at zero speed,
  // but on demand rather than planned, so that they do not join the grid's
  // nodes (GridTakesThePlannedZeroSpeedFrequencies), which would let either
  // plan serve the speeds on the grid.
  auto make = [&](StripTheoryOptions o = {}) {
    auto st = std::make_unique<StripTheory>(w.strips, *model, w.env, w.hydro.centre_of_gravity,
                                            w.hydro.displacement_mass, o);
    for (double omega : omegas) st->radiation(omega, 0.0);
    return st;
  };
  const auto apart = make(), together = make(), exact = make(exact_encounter());
  for (double U : speeds) {
    apart->plan_frequencies(asked.at(U), U);
    EXPECT_TRUE(apart->solves_exactly_at(U)) << U;
  }
  together->plan_frequencies(asked);
  for (double U : speeds) EXPECT_FALSE(together->solves_exactly_at(U)) << U;
  const std::size_t solved = together->solved_frequency_count();
  // Measured: 85 new solves against 122 (the grid's nodes are sparse at the
  // high encounter frequencies, where a close-fit solve costs most).
  EXPECT_LT(solved, apart->solved_frequency_count());
  double worst = 0.0;
  for (double U : speeds)
    for (int j : {dof::surge, dof::heave, dof::pitch}) {
      double largest = 0.0, error = 0.0;
      for (double omega : omegas) {
        const double we = encounter(omega, U);
        auto motions = [&](const StripTheory& st) {
          return solve_motions(we, mass, st.radiation(we, U), Matrix6d::Zero(), w.hydro.stiffness,
                               st.excitation(omega, pi, U).total());
        };
        const Vector6cd xe = motions(*exact), xg = motions(*together);
        largest = std::max(largest, std::abs(xe(j)));
        error = std::max(error, std::abs(xg(j) - xe(j)));
      }
      worst = std::max(worst, error / largest);
    }
  EXPECT_EQ(together->solved_frequency_count(), solved);  // nothing solved on demand
  // Measured: half-circle 4.6e-7, Lewis 1.6e-6, close-fit 9.0e-5 of each
  // mode's largest; the bounds of GridRaosAgainstExactSolves.
  EXPECT_LT(worst, std::string(GetParam()) == "closefit" ? 3e-4 : 1e-5);
}

TEST_P(ForwardSpeed, GridTakesThePlannedZeroSpeedFrequencies) {
  // The wave frequencies planned at zero speed (solved anyway) become grid
  // nodes where they fall within its steps: a forward speed on the grid then
  // needs fewer new solves, its stencils use some of those frequencies, and
  // its RAOs (SevenHeadings) stay within the grid's error of exact solves.
  // Once a forward speed has used the grid, a later zero-speed plan leaves it
  // as it is.
  const Wigley w;
  const auto model = make_section_model(GetParam());
  const SevenHeadings run(w.env);
  const double U = SevenHeadings::speed;
  std::vector<double> asked = run.omegas;  // the radiation tables at omega, then the omega_e
  asked.insert(asked.end(), run.encounter.begin(), run.encounter.end());
  auto make = [&](bool plan_zero_speed, StripTheoryOptions o = {}) {
    auto st = std::make_unique<StripTheory>(w.strips, *model, w.env, w.hydro.centre_of_gravity,
                                            w.hydro.displacement_mass, o);
    if (plan_zero_speed) st->plan_frequencies(run.omegas, 0.0);
    else for (double omega : run.omegas) st->radiation(omega, 0.0);  // solved, not planned: not grid nodes
    st->plan_frequencies(asked, U);
    return st;
  };
  const auto plain = make(false), planned = make(true), exact = make(true, exact_encounter());
  ASSERT_FALSE(plain->solves_exactly_at(U));
  ASSERT_FALSE(planned->solves_exactly_at(U));
  // Measured: 135 against 160 frequencies solved (51 of them the zero-speed
  // ones); the queries' stencils use those 51 at 408 of their nodes.
  EXPECT_LT(planned->solved_frequency_count(), plain->solved_frequency_count());
  const std::set<double> zero_speed(run.omegas.begin(), run.omegas.end());
  std::size_t on_zero_speed_nodes = 0;
  for (double we : run.encounter) {
    const StripTheory::SectionSolutionsAt at = planned->section_solutions(we, U);
    for (int a = 0; a < at.count; ++a) on_zero_speed_nodes += zero_speed.contains(at.frequency[static_cast<std::size_t>(a)]);
  }
  const double worst = worst_relative_difference(run.raos(*planned, w), run.raos(*exact, w));
  EXPECT_GT(on_zero_speed_nodes, 0u);
  // Measured: half-circle 6.4e-7, Lewis 4.2e-6, close-fit 2.0e-4 of each
  // mode's largest (1.2e-6, 4.2e-6, 1.1e-4 on the law's nodes alone: close-fit's
  // error follows its frequency-adapted panel count's jumps, wherever the nodes
  // fall; it was 1.7e-4 to 2.0e-4 whether a solved frequency may join the grid
  // half a step or only a whole step from the node before); the bounds of
  // GridRaosAgainstExactSolves.
  EXPECT_LT(worst, std::string(GetParam()) == "closefit" ? 3e-4 : 1e-5);
  // The grid stays as the first forward-speed use found it.
  const double we = 7.7 - 7.7 * 7.7 / w.env.g * U * std::cos(2.0 * pi / 3.0);
  const RadiationMatrices before = planned->radiation(we, U);
  planned->plan_frequencies({3.05, 3.1, 7.65, 7.75}, 0.0);
  const RadiationMatrices after = planned->radiation(we, U);
  EXPECT_EQ(before.added_mass, after.added_mass);
  EXPECT_EQ(before.damping, after.damping);
}

TEST_P(ForwardSpeed, PlannedStencilsReachOneNodeAboveTheHighestFrequency) {
  // A planned speed's stencils use no node above the first one at or above
  // its highest encounter frequency (those of the top interval lean down):
  // with the grid's wide steps at high omega_e a centred stencil would solve
  // the sections two nodes, up to 1.8 times, above the highest frequency
  // asked, beyond what a method may solve (the half-circle's K B/2 = 200;
  // the S-175 at 20 kn up to omega = 2.51 rad/s hit it). Without the limit
  // (the same frequencies unplanned) the centred stencils reach two nodes.
  const Wigley w;
  const auto model = make_section_model(GetParam());
  const double U = 1.628;
  std::vector<double> asked;
  std::vector<std::pair<double, double>> waves;  // (omega, beta)
  for (double omega = 2.0; omega <= 10.0; omega += 0.2)
    for (double beta : {pi, 5.0 * pi / 6.0, 2.0 * pi / 3.0, pi / 2.0, pi / 3.0, pi / 6.0, 0.0}) {
      waves.emplace_back(omega, beta);
      asked.push_back(omega - omega * omega / w.env.g * U * std::cos(beta));
    }
  const double highest = *std::max_element(asked.begin(), asked.end());
  auto nodes_above = [&](const StripTheory& st) {
    std::set<double> above;
    for (double we : asked) {
      const StripTheory::SectionSolutionsAt at = st.section_solutions(we, U);
      for (int a = 0; a < at.count; ++a)
        if (at.frequency[static_cast<std::size_t>(a)] > highest) above.insert(at.frequency[static_cast<std::size_t>(a)]);
    }
    return above.size();
  };
  const StripTheory planned(w.strips, *model, w.env, w.hydro.centre_of_gravity, w.hydro.displacement_mass);
  planned.plan_frequencies(asked, U);
  ASSERT_FALSE(planned.solves_exactly_at(U));
  EXPECT_LE(nodes_above(planned), 1u);
  const StripTheory unplanned(w.strips, *model, w.env, w.hydro.centre_of_gravity, w.hydro.displacement_mass);
  EXPECT_EQ(nodes_above(unplanned), 2u);
  // The leaning stencils (those that use the node above the highest
  // frequency) stay within the grid's error of exact solves: measured 6e-15
  // (half-circle) and 1.4e-5 (close-fit) over the 11 queries here. Lewis is
  // not checked: its exact solves jump with the multipole truncation (one of
  // these queries, 24.4 rad/s, is off its neighbours' 1e-6 to 3e-5 by 5e-4).
  StripTheoryOptions o;
  o.encounter_frequency_step = 0.0;
  const StripTheory exact(w.strips, *model, w.env, w.hydro.centre_of_gravity, w.hydro.displacement_mass, o);
  double worst = 0.0;
  int leaning = 0;
  for (std::size_t q = 0; q < waves.size(); ++q) {
    const StripTheory::SectionSolutionsAt at = planned.section_solutions(asked[q], U);
    if (at.count < 4 || !(at.frequency[3] > highest)) continue;
    ++leaning;
    const auto [omega, beta] = waves[q];
    const Vector6cd fe = exact.excitation(omega, beta, U).total(), fp = planned.excitation(omega, beta, U).total();
    worst = std::max(worst, (fe - fp).cwiseAbs().maxCoeff() / fe.cwiseAbs().maxCoeff());
  }
  EXPECT_GT(leaning, 0);
  if (std::string(GetParam()) != "lewis") {
    EXPECT_LT(worst, 2e-4);
  }
}

INSTANTIATE_TEST_SUITE_P(Methods, ForwardSpeed, ::testing::Values("halfcircle", "lewis", "closefit"));

// A wholly submerged body (a cylinder of radius 1 m, its axis 3 m down) has no
// waterline breadth, which sizes the encounter-frequency grid. The grid must
// then scale by the draft; a zero size would make the grid's scale infinite
// and its construction never end. At speed its coefficients must equal those
// of exact solves to the grid's accuracy.
TEST(ForwardSpeedGrid, WhollySubmergedBodyScalesTheGridByItsDraft) {
  WettedContour loop;
  loop.closed = true;
  for (int k = 0; k < 64; ++k) {
    const double t = 2.0 * std::numbers::pi * k / 64;
    loop.points.emplace_back(std::cos(t), -3.0 + std::sin(t));
  }
  std::vector<Strip> strips;
  for (int i = 0; i < 10; ++i) strips.push_back({-45.0 + 10.0 * i, 10.0, make_section({loop})});
  ASSERT_EQ(strips.front().section.waterline_breadth, 0.0);
  const Environment env;
  const auto model = make_section_model("closefit");
  const Eigen::Vector3d cog(0.0, 0.0, -3.0);
  const double mass = env.rho * std::numbers::pi * 100.0;
  StripTheoryOptions exact_options;
  exact_options.encounter_frequency_step = 0.0;
  const StripTheory grid(strips, *model, env, cog, mass);
  const StripTheory exact(strips, *model, env, cog, mass, exact_options);
  for (double we : {0.7, 1.3, 2.9}) {
    const RadiationMatrices g = grid.radiation(we, 5.0), e = exact.radiation(we, 5.0);
    EXPECT_NEAR(g.added_mass(dof::heave, dof::heave) / e.added_mass(dof::heave, dof::heave), 1.0, 1e-3) << we;
    EXPECT_NEAR(g.damping(dof::heave, dof::heave) / e.damping(dof::heave, dof::heave), 1.0, 1e-3) << we;
  }
}

}  // namespace
}  // namespace seastrip
