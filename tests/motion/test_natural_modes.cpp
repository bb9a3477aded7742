// The natural modes of a seakeeping run: found on the wave frequencies'
// coefficients, then polished with exact section solves (motion/seakeeping.cpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <vector>

#include "seastrip/core/dof.hpp"
#include "seastrip/geometry/hydrostatics.hpp"
#include "seastrip/geometry/parametric.hpp"
#include "seastrip/geometry/slicer.hpp"
#include "seastrip/motion/seakeeping.hpp"
#include "seastrip/section/section_options.hpp"

namespace seastrip {
namespace {

// The 100 x 20 x 5 m box at 37 wave frequencies, 0.2-2 rad/s, beam seas, zero
// speed, run with `method`: its natural modes, and the iteration's own answer
// from its plain start (sqrt(C / M), exact coefficients throughout).
struct BoxModes {
  SeakeepingResult result;
  std::size_t wave_frequencies = 0, solved = 0;
  std::array<NaturalMode, 3> plain;  // heave, roll, pitch
  // `crowded`: wave frequencies added each just above one of the 37, so that
  // two nodes crowd (a case file may list any increasing frequencies).
  explicit BoxModes(const char* method, const std::vector<double>& crowded = {}) {
    LoadingCondition lc;
    lc.draft = 5.0;
    lc.kg = 6.0;
    lc.gyration = {7.0, 25.0, 25.0};
    const FloatingHull hull = place_in_body_frame(box_barge(100.0, 20.0, 10.0), lc);
    SeakeepingInput in;
    in.strips = MeshSlicer(hull.mesh).strips({40, StripSpacing::uniform});
    in.hydrostatics = evaluate_hydrostatics(integrate_wetted_mesh(hull.mesh), lc, hull.z_keel, in.environment);
    in.gyration = lc.gyration;
    for (int i = 0; i <= 36; ++i) in.omega.push_back(0.2 + 0.05 * i);
    in.omega.insert(in.omega.end(), crowded.begin(), crowded.end());
    std::sort(in.omega.begin(), in.omega.end());
    in.headings = {0.5 * std::numbers::pi};
    in.speeds = {0.0};
    const auto model = make_section_model(method);
    const Hydrostatics& h = in.hydrostatics;
    const StripTheory strips(in.strips, *model, in.environment, h.centre_of_gravity, h.displacement_mass);
    result = run_seakeeping(in, strips);
    wave_frequencies = in.omega.size();
    solved = strips.solved_frequency_count();
    const Matrix6d mass = rigid_body_mass_matrix(h.mass, in.gyration);
    std::size_t k = 0;
    for (int dof : {dof::heave, dof::roll, dof::pitch})
      plain[k++] = natural_mode(dof, mass, h.stiffness, [&](double w) { return strips.radiation(w, 0.0); });
  }
  std::array<const NaturalMode*, 3> modes() const { return {&result.heave, &result.roll, &result.pitch}; }
};

TEST(NaturalModes, PolishedWithTwoExactSolvesEach) {
  // The iteration on the coefficients interpolated between the wave
  // frequencies (4-point Lagrange in ln omega) starts the exact one within the
  // interpolation's error, with the root's slope, so that a Newton step from
  // there meets the 1e-8 test. With Lewis sections (coefficients smooth
  // in omega) each mode takes two exact evaluations, two new solves of the
  // box's one distinct section (three from the linear interpolation's start,
  // 1e-4 off); the answer is the plain iteration's within the 1e-8 both stop at.
  const BoxModes box("lewis");
  EXPECT_EQ(box.solved, box.wave_frequencies + 6);  // nothing else solved
  for (std::size_t k = 0; k < 3; ++k) {
    const NaturalMode& mode = *box.modes()[k];
    SCOPED_TRACE(mode.dof);
    EXPECT_TRUE(mode.converged);
    EXPECT_EQ(mode.iterations, 2);
    ASSERT_TRUE(box.plain[k].converged);
    EXPECT_NEAR(mode.frequency, box.plain[k].frequency, 2e-8 * box.plain[k].frequency);
  }
}

TEST(NaturalModes, CloseFitPanelJumpsCostAtMostAThirdSolve) {
  // Close-fit at the defaults adapts its panels to the frequency, and A jumps
  // by ~1e-4 where the panel count changes between two wave frequencies: the
  // interpolated start is then up to 2e-5 off (the box's pitch; 1e-6 to 1e-5 on
  // the shipped S-175 and Wigley I), and the slope 1e-3, so that a third
  // evaluation can be needed, as it always was. Measured: heave 2, roll 2,
  // pitch 3.
  const BoxModes box("closefit");
  int evaluations = 0;
  for (std::size_t k = 0; k < 3; ++k) {
    const NaturalMode& mode = *box.modes()[k];
    SCOPED_TRACE(mode.dof);
    EXPECT_TRUE(mode.converged);
    EXPECT_LE(mode.iterations, 3);
    evaluations += mode.iterations;
    ASSERT_TRUE(box.plain[k].converged);
    EXPECT_NEAR(mode.frequency, box.plain[k].frequency, 2e-8 * box.plain[k].frequency);
  }
  EXPECT_LT(evaluations, 9);
}

TEST(NaturalModes, CrowdedWaveFrequenciesFallBackToLinear) {
  // Two wave frequencies 1e-6 apart beside steps of 0.05: the 4-point weights
  // around them are ~1e4 and of both signs, and would multiply any step in the
  // coefficients between the crowded pair (here Lewis's truncation, or
  // rounding) by as much, which puts the first iteration's root and slope off
  // by far more than the interpolation's error. The run then interpolates
  // linearly there (the weights' magnitudes sum above 3), which starts the
  // exact iteration ~1e-4 off, as before the 4-point start: at most three
  // exact evaluations per mode, the same roots.
  const BoxModes reference("lewis");
  std::vector<double> crowded;
  for (const NaturalMode* mode : reference.modes()) {
    // Beside the wave frequencies on both sides of the root.
    const double below = 0.2 + 0.05 * std::floor((mode->frequency - 0.2) / 0.05);
    crowded.push_back(below * (1.0 + 1e-6));
    crowded.push_back((below + 0.05) * (1.0 + 1e-6));
  }
  const BoxModes box("lewis", crowded);
  for (std::size_t k = 0; k < 3; ++k) {
    const NaturalMode& mode = *box.modes()[k];
    SCOPED_TRACE(mode.dof);
    EXPECT_TRUE(mode.converged);
    EXPECT_LE(mode.iterations, 3);
    EXPECT_NEAR(mode.frequency, reference.plain[k].frequency, 2e-8 * reference.plain[k].frequency);
  }
}

}  // namespace
}  // namespace seastrip
