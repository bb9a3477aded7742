#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "seastrip/core/error.hpp"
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

TEST(Dispersion, GroupVelocityIsTheDerivativeOfOmega) {
  // C_g = d omega / dk by a central difference along omega^2 = g k tanh kh; the
  // limits g/(2 omega) (deep) and sqrt(g h) (shallow).
  Environment env;
  env.depth = 7.5;
  for (double omega : {0.05, 0.3, 0.8, 2.0}) {
    const double e = 1e-6 * omega;
    Environment a = env;
    const double dk = wavenumber(omega + e, a) - wavenumber(omega - e, a);
    EXPECT_NEAR(group_velocity(omega, env), 2.0 * e / dk, 1e-7 * group_velocity(omega, env)) << omega;
  }
  EXPECT_DOUBLE_EQ(group_velocity(0.7, Environment{}), 9.81 / 1.4);
  EXPECT_NEAR(group_velocity(0.01, env), std::sqrt(9.81 * 7.5), 1e-4 * std::sqrt(9.81 * 7.5));
  EXPECT_NEAR(group_velocity(6.0, env), 9.81 / 12.0, 1e-12);  // k h = 27.5
}

TEST(Dispersion, EvanescentRootsSatisfyTheirRelation) {
  // k_m tan(k_m h) = -K, one root in each ((m - 1/2) pi/h, m pi/h).
  Environment env;
  env.depth = 6.0;
  const double pi = std::numbers::pi;
  for (double omega : {0.05, 0.7, 3.0}) {
    const double K = omega * omega / env.g;
    const auto k = evanescent_wavenumbers(omega, env, 40);
    ASSERT_EQ(k.size(), 40u);
    for (std::size_t m = 0; m < k.size(); ++m) {
      const double n = static_cast<double>(m + 1);
      EXPECT_GT(k[m] * env.depth, (n - 0.5) * pi);
      EXPECT_LT(k[m] * env.depth, n * pi);
      EXPECT_NEAR(k[m] * std::sin(k[m] * env.depth) + K * std::cos(k[m] * env.depth), 0.0, 1e-12 * (k[m] + K));
    }
  }
  EXPECT_THROW((void)evanescent_wavenumbers(1.0, Environment{}, 3), Error);
}

}  // namespace
}  // namespace seastrip
