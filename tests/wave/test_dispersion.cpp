#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "seastrip/wave/dispersion.hpp"

namespace seastrip {
namespace {

TEST(Dispersion, DeepWaterIsOmegaSquaredOverG) {
  // omega = 0.5 rad/s: k = 0.25 / 9.81 (seed eq. 3.57).
  EXPECT_DOUBLE_EQ(deep_water_wavenumber(0.5, 9.81), 0.25 / 9.81);
  Environment deep;
  EXPECT_DOUBLE_EQ(wavenumber(0.5, deep), 0.25 / 9.81);
}

TEST(Dispersion, FiniteDepthSatisfiesTheDispersionRelation) {
  Environment env;
  env.depth = 20.0;
  for (double omega : {0.1, 0.3, 0.6, 1.0, 2.0}) {
    const double k = wavenumber(omega, env);
    EXPECT_NEAR(omega * omega, env.g * k * std::tanh(k * env.depth), 1e-12 * omega * omega)
        << "omega = " << omega;
  }
}

TEST(Dispersion, ShallowWaterLimit) {
  // k h << 1: omega = k sqrt(g h) to O((kh)^2) relative.
  Environment env;
  env.depth = 5.0;
  const double omega = 0.02;
  const double k = wavenumber(omega, env);
  const double kh = k * env.depth;
  EXPECT_NEAR(k, omega / std::sqrt(env.g * env.depth), kh * kh * k);
}

TEST(Dispersion, DeepWaterLimitOfFiniteDepth) {
  Environment env;
  env.depth = 1000.0;
  EXPECT_DOUBLE_EQ(wavenumber(1.0, env), 1.0 / 9.81);
}

TEST(EncounterFrequency, HeadFollowingAndBeamSeas) {
  Environment env;
  const double omega = 0.8, U = 5.0;
  const double k = omega * omega / env.g;
  EXPECT_NEAR(encounter_frequency(omega, U, std::numbers::pi, env), omega + k * U, 1e-14);
  EXPECT_NEAR(encounter_frequency(omega, U, 0.0, env), omega - k * U, 1e-14);
  EXPECT_NEAR(encounter_frequency(omega, U, std::numbers::pi / 2, env), omega, 1e-14);
}

}  // namespace
}  // namespace seastrip
