// Validity of the closed form per wave (seed eq. 3.52-3.53; deep water; small
// motions as stated in barge.hpp MotionLimits). Round barge as in the other tests.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "round_barge.hpp"
#include "seastrip/barge/barge.hpp"

namespace seastrip {
namespace {

using std::numbers::pi;

using test::round_barge;
using test::round_environment;

BargeResponse respond(const BargeParticulars& p, const Environment& env, RegularWave w,
                      double heave_zeta = 0.1) {
  return Barge(p, {}, env).respond(w, DampingSpec::ratio(heave_zeta), DampingSpec::ratio(0.05));
}

RegularWave wave(double omega, double amplitude, double heading) {
  RegularWave w;
  w.omega = omega;
  w.amplitude = amplitude;
  w.heading = heading;
  return w;
}

TEST(BargeValidity, ModerateBeamWaveIsInsideEveryLimit) {
  // w = 0.5: k = 0.025, lambda = 2 pi / 0.025 = 251.3 m > 5 B = 100 m.
  const BargeResponse r = respond(round_barge(), Environment{1000, 10}, wave(0.5, 0.5, pi / 2));
  EXPECT_NEAR(r.validity.wavelength, 2 * pi / 0.025, 1e-9);
  EXPECT_DOUBLE_EQ(r.validity.characteristic_dimension, 20.0);
  EXPECT_TRUE(r.validity.ok()) << (r.validity.warnings.empty() ? "" : r.validity.warnings.front());
  EXPECT_TRUE(r.validity.warnings.empty());
  // No depth given: heave limit 0.25 D = 1.25 m; roll limit min(10, atan(2*5/20) = 26.6) = 10 deg.
  EXPECT_DOUBLE_EQ(r.validity.heave_limit, 1.25);
  EXPECT_NEAR(r.validity.roll_limit, 10.0 * pi / 180.0, 1e-15);
}

TEST(BargeValidity, ShortWaveFailsTheMorisonCriterion) {
  // w = 1: k = 0.1, lambda = 62.8 m < 100 m.
  const BargeResponse r = respond(round_barge(), Environment{1000, 10}, wave(1.0, 0.1, 0.0));
  EXPECT_FALSE(r.validity.long_wave);
  EXPECT_FALSE(r.validity.ok());
  ASSERT_EQ(r.validity.warnings.size(), 1u);
  EXPECT_NE(r.validity.warnings.front().find("5 x B"), std::string::npos);
}

TEST(BargeValidity, FiniteDepthAndBreakingWave) {
  Environment shallow{1000, 10, 30.0};  // 30 m < lambda/2 = 125.7 m at w = 0.5
  EXPECT_FALSE(respond(round_barge(), shallow, wave(0.5, 0.5, 0.0)).validity.deep_water);
  Environment deep_enough{1000, 10, 200.0};
  EXPECT_TRUE(respond(round_barge(), deep_enough, wave(0.5, 0.5, 0.0)).validity.deep_water);
  // zeta_a = 5 at lambda = 62.8: H/lambda = 10/62.8 = 0.159 > 1/7.
  EXPECT_FALSE(respond(round_barge(), Environment{1000, 10}, wave(1.0, 5.0, 0.0)).validity.wave_not_breaking);
}

TEST(BargeValidity, ResonantHeaveAndRollAreNotSmall) {
  // Heave resonance (default dnv_seed added mass) with 2% damping, beam seas.
  const Barge b(round_barge(), {}, Environment{1000, 10});
  const double wn = b.heave_oscillator(DampingSpec::ratio(0.02), 0.0).natural_frequency();
  const BargeResponse h =
      b.respond(wave(wn, 1.0, pi / 2), DampingSpec::ratio(0.02), DampingSpec::ratio(0.05));
  EXPECT_GT(h.heave.amplitude, 1.25);
  EXPECT_FALSE(h.validity.small_heave);
  // The depth brings the freeboard in: depth 6 -> f = 1 m: heave limit 0.25 m,
  // roll limit atan(2 * 1 / 20) = 5.71 deg.
  BargeParticulars p = round_barge();
  p.depth = 6.0;
  const BargeResponse r = respond(p, Environment{1000, 10}, wave(0.5, 1.0, pi / 2));
  EXPECT_DOUBLE_EQ(r.validity.heave_limit, 0.25);
  EXPECT_NEAR(r.validity.roll_limit, std::atan(0.1), 1e-15);
}

TEST(BargeValidity, OvertakingWavesAreFlaggedAndSolvedAtTheMagnitude) {
  // Following seas, U = 30 m/s, w = 0.5: w_e = 0.5 - 0.025 * 30 = -0.25.
  RegularWave w = wave(0.5, 1.0, 0.0);
  w.speed = 30.0;
  const Barge b(round_barge(), {}, Environment{1000, 10});
  const BargeResponse r = b.respond(w, DampingSpec::ratio(0.1), DampingSpec::ratio(0.05));
  EXPECT_FALSE(r.validity.encounter_positive);
  EXPECT_DOUBLE_EQ(r.heave.encounter_frequency, 0.25);
  const HarmonicResponse expected = b.heave_oscillator(DampingSpec::ratio(0.1), 0.25)
                                        .respond(0.25, b.heave_exciting_force(0.5, 0.0));
  EXPECT_NEAR(r.heave.amplitude, std::abs(expected.amplitude), 1e-12);
}

}  // namespace
}  // namespace seastrip
