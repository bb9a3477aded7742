// SectionSolution::weighted_wave_force_at_speed: the wave force of one wave
// interpolated between solutions of one section (strip theory's encounter
// grid). Close-fit and Lewis take the incident wave's integrals once over a
// shared geometry and the diffraction from the weighted potentials; the base
// class evaluates every solution. The force is linear in the potentials, so the
// two agree to rounding: the check fails if a weight, a factor omega_e / omega_0
// or a potential is taken from the wrong solution.
#include <gtest/gtest.h>

#include <array>
#include <complex>
#include <memory>
#include <vector>

#include "seastrip/section/lewis.hpp"
#include "section_shapes.hpp"

namespace {
using namespace closefit_test;
using cd = std::complex<double>;

// Largest difference between a and b over all components, relative to the
// largest component of b.
double relative_difference(const SectionWaveForce& a, const SectionWaveForce& b) {
  double size = 0.0, diff = 0.0;
  for (std::size_t j = 0; j < 3; ++j) {
    size = std::max({size, std::abs(b.froude_krylov[j]), std::abs(b.diffraction[j])});
    diff = std::max({diff, std::abs(a.froude_krylov[j] - b.froude_krylov[j]),
                     std::abs(a.diffraction[j] - b.diffraction[j])});
  }
  return diff / size;
}

// Four solutions at encounter frequencies about a query, with Lagrange-like
// weights (the Froude-Krylov ones summing to 1, the diffraction ones not).
std::vector<WeightedSolution> stencil_of(const std::vector<std::unique_ptr<SectionSolution>>& solutions) {
  const std::array<double, 4> fk{-0.0625, 0.5625, 0.5625, -0.0625}, d{-0.07, 0.58, 0.55, -0.06};
  std::vector<WeightedSolution> s;
  for (std::size_t n = 0; n < solutions.size(); ++n) s.push_back({solutions[n].get(), fk[n], d[n]});
  return s;
}

void expect_shared_equals_each(const std::vector<std::unique_ptr<SectionSolution>>& solutions, double heading,
                               double omega_0) {
  const std::vector<WeightedSolution> stencil = stencil_of(solutions);
  const SectionSolution& first = *solutions.front();
  const SectionWaveForce shared = first.weighted_wave_force_at_speed(stencil, heading, omega_0);
  const SectionWaveForce each = first.SectionSolution::weighted_wave_force_at_speed(stencil, heading, omega_0);
  EXPECT_LT(relative_difference(shared, each), 1e-13) << "heading " << heading << " omega_0 " << omega_0;
}

TEST(WeightedWaveForce, CloseFitOnOnePanellingEqualsEachSolution) {
  const CloseFit model = close_fit_fixed(32);
  const auto panels = model.prepare(semicircle(5.0));
  for (const Environment& water : {env, Environment{1025.0, 9.81, 12.0}}) {
    std::vector<std::unique_ptr<SectionSolution>> solutions;
    for (double w : {0.9, 1.0, 1.1, 1.2}) solutions.push_back(model.solve(panels, w, water));
    for (double heading : {0.25 * pi, 0.5 * pi, 0.9 * pi}) expect_shared_equals_each(solutions, heading, 0.8);
  }
}

// Solutions on different panellings (the frequency-adapted panel levels) are
// evaluated one by one: the same numbers as the base class's, bit for bit.
TEST(WeightedWaveForce, CloseFitOnSeveralPanellingsIsEachSolution) {
  const CloseFit model;  // the defaults: panels raised with the frequency
  const auto panels = model.prepare(semicircle(5.0));
  std::vector<std::unique_ptr<SectionSolution>> solutions;
  for (double w : {1.5, 2.0, 2.5, 3.0}) solutions.push_back(model.solve(panels, w, env));
  const std::vector<WeightedSolution> stencil = stencil_of(solutions);
  const SectionWaveForce shared = solutions.front()->weighted_wave_force_at_speed(stencil, 0.6 * pi, 1.2);
  const SectionWaveForce each = solutions.front()->SectionSolution::weighted_wave_force_at_speed(stencil, 0.6 * pi, 1.2);
  for (std::size_t j = 0; j < 3; ++j) {
    EXPECT_EQ(shared.froude_krylov[j], each.froude_krylov[j]) << j;
    EXPECT_EQ(shared.diffraction[j], each.diffraction[j]) << j;
  }
}

// (Frequencies where Ursell-Tasai keeps its coarse quadrature at every solve,
// so that the four solutions share their nodes; at 0.7 to 0.85 rad/s some take
// the fine one and the sum is taken solution by solution.)
TEST(WeightedWaveForce, LewisOnOneFormEqualsEachSolution) {
  const LewisSectionModel model;
  const LewisForm form = fit_lewis_form(20.0, 8.0, 0.9);
  for (const std::array<double, 4>& omegas : {std::array{0.4, 0.42, 0.44, 0.46}, std::array{0.7, 0.75, 0.8, 0.85}}) {
    std::vector<std::unique_ptr<SectionSolution>> solutions;
    for (double w : omegas) solutions.push_back(model.solve(form, w, env));
    for (double heading : {0.25 * pi, 0.5 * pi, 0.9 * pi}) expect_shared_equals_each(solutions, heading, 0.6);
  }
}

}  // namespace
