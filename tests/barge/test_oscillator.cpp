// The single-degree-of-freedom oscillator of seed §3.3 (eq. 3.04-3.22).
#include <gtest/gtest.h>

#include <boost/math/tools/minima.hpp>
#include <cmath>
#include <complex>
#include <numbers>

#include "seastrip/barge/oscillator.hpp"
#include "seastrip/core/error.hpp"

namespace seastrip {
namespace {

using std::numbers::pi;

TEST(Oscillator, NaturalFrequencyPeriodAndCriticalDamping) {
  // m = 4, c = 100: w_n = sqrt(100/4) = 5 rad/s, T_n = 2 pi / 5 = 1.2566371 s,
  // b_c = 2 sqrt(4 * 100) = 40, b = 8 -> zeta = 8/40 = 0.2,
  // w_d = 5 sqrt(1 - 0.04) = 5 * 0.9797959 = 4.8989795.
  const Oscillator o(4.0, 8.0, 100.0);
  EXPECT_DOUBLE_EQ(o.natural_frequency(), 5.0);
  EXPECT_NEAR(o.natural_period(), 1.2566371, 1e-7);
  EXPECT_DOUBLE_EQ(o.critical_damping(), 40.0);
  EXPECT_DOUBLE_EQ(o.damping_ratio(), 0.2);
  EXPECT_NEAR(o.damped_frequency(), 4.8989795, 1e-7);
  // from a ratio: b = 2 * 0.2 * sqrt(400) = 8
  EXPECT_DOUBLE_EQ(Oscillator::from_damping_ratio(4.0, 0.2, 100.0).damping(), 8.0);
}

TEST(Oscillator, RejectsUnstableAndNonsense) {
  EXPECT_THROW(Oscillator(4.0, 0.0, 0.0), Error);     // no stiffness: no oscillation
  EXPECT_THROW(Oscillator(4.0, 0.0, -1.0), Error);    // negative GM
  EXPECT_THROW(Oscillator(0.0, 0.0, 1.0), Error);
  EXPECT_THROW(Oscillator(1.0, -1.0, 1.0), Error);
  EXPECT_THROW(Oscillator::from_damping_ratio(1.0, -0.1, 1.0), Error);
  EXPECT_THROW(Oscillator(1.0, 0.1, 1.0).respond(-1.0, 1.0), Error);
}

TEST(Oscillator, AmplitudeAndPhaseSeedEq312And313) {
  // m = 4, b = 8, c = 100, F0 = 10 at w = 3:
  //   c - m w^2 = 100 - 36 = 64,  b w = 24
  //   Z = 10 / sqrt(64^2 + 24^2) = 10 / sqrt(4672) = 10 / 68.3520 = 0.146301   (eq. 3.12)
  //   eps = atan(24/64) = 0.358771 rad                                          (eq. 3.13)
  //   r = 3/5 = 0.6, zeta = 0.2: DAF = 1/sqrt(0.64^2 + 0.24^2) = 1/0.683520 = 1.463014
  //   (= Z c / F0 = 0.146301 * 100 / 10, eq. 3.16)
  const Oscillator o(4.0, 8.0, 100.0);
  const HarmonicResponse h = o.respond(3.0, 10.0);
  EXPECT_NEAR(std::abs(h.amplitude), 0.146301, 1e-6);
  EXPECT_NEAR(h.phase_lag, 0.358771, 1e-6);
  // Complex convention: x lags a real force by eps, so arg X = -eps.
  EXPECT_NEAR(std::arg(h.amplitude), -0.358771, 1e-6);
  EXPECT_DOUBLE_EQ(h.frequency_ratio, 0.6);
  EXPECT_NEAR(h.daf, 1.463014, 1e-6);
  EXPECT_NEAR(dynamic_amplification_factor(0.6, 0.2), 1.463014, 1e-6);
}

TEST(Oscillator, PhaseLagIsContinuousThroughResonance) {
  // Seed eq. 3.22 with a plain tan^-1 would flip sign at r = 1; the lag must
  // go 0 -> pi/2 (at r = 1 exactly) -> pi.
  EXPECT_NEAR(phase_lag(1.0, 0.05), pi / 2.0, 1e-15);
  EXPECT_GT(phase_lag(1.2, 0.05), pi / 2.0);
  EXPECT_NEAR(phase_lag(100.0, 0.05), pi, 2e-3);  // atan2(10, -9999) = pi - 0.0010
  EXPECT_DOUBLE_EQ(phase_lag(0.0, 0.05), 0.0);
}

TEST(Oscillator, DafPeaksNearResonanceForSmallDamping) {
  // d/dr [(1-r^2)^2 + (2 zeta r)^2] = 0 at r^2 = 1 - 2 zeta^2, where
  // DAF = 1 / (2 zeta sqrt(1 - zeta^2)). zeta = 0.05: r* = sqrt(0.995) = 0.997497,
  // DAF* = 1 / (0.1 * 0.998749) = 10.012523. Found here by Brent's method.
  for (double zeta : {0.02, 0.05, 0.1, 0.3}) {
    const auto neg = [zeta](double r) { return -dynamic_amplification_factor(r, zeta); };
    const auto [r_peak, neg_peak] = boost::math::tools::brent_find_minima(neg, 0.5, 1.5, 50);
    EXPECT_NEAR(r_peak, std::sqrt(1.0 - 2.0 * zeta * zeta), 1e-7) << "zeta " << zeta;
    EXPECT_NEAR(-neg_peak, 1.0 / (2.0 * zeta * std::sqrt(1.0 - zeta * zeta)), 1e-9)
        << "zeta " << zeta;
  }
  EXPECT_NEAR(dynamic_amplification_factor(std::sqrt(0.995), 0.05), 10.012523, 1e-6);
  // Static and mass-dominated ends (seed Fig. 3.02): DAF(0) = 1, DAF ~ 1/r^2.
  EXPECT_DOUBLE_EQ(dynamic_amplification_factor(0.0, 0.05), 1.0);
  EXPECT_NEAR(dynamic_amplification_factor(10.0, 0.05), 1.0 / 99.0, 1e-5);
}

// m x'' + b x' + c x - F(t), by central differences of the time history.
double ode_residual(const Oscillator& o, double t, double x0, double v0, double w,
                    std::complex<double> f, double h) {
  const auto x = [&](double s) { return o.time_history(s, x0, v0, w, f).total(); };
  const double xm = x(t - h), x_0 = x(t), xp = x(t + h);
  const double acc = (xp - 2.0 * x_0 + xm) / (h * h);
  const double vel = (xp - xm) / (2.0 * h);
  const double force = (f * std::polar(1.0, w * t)).real();
  return o.inertia() * acc + o.damping() * vel + o.stiffness() * x_0 - force;
}

class TransientCase : public ::testing::TestWithParam<double> {};

TEST_P(TransientCase, MeetsInitialConditionsAndTheOde) {
  // m = 4, c = 100 (w_n = 5), zeta from the parameter; forced at w = 3 by F = 10 - 4i,
  // started from x0 = 0.3, v0 = -1.2.
  const double zeta = GetParam();
  const Oscillator o = Oscillator::from_damping_ratio(4.0, zeta, 100.0);
  const std::complex<double> f(10.0, -4.0);
  const double w = 3.0, x0 = 0.3, v0 = -1.2;
  EXPECT_NEAR(o.time_history(0.0, x0, v0, w, f).total(), x0, 1e-14);
  const double h0 = 1e-6;  // one-sided slope at 0, O(h) accurate
  const double slope = (o.time_history(h0, x0, v0, w, f).total() - x0) / h0;
  EXPECT_NEAR(slope, v0, 1e-4);
  // Central differences: truncation (h^2/12) m x'''' ~ 1e-6 * 4 * |x| w^4 ~ 1e-3
  // at h = 1e-3 for these magnitudes, against c x ~ 10 and F ~ 10.
  for (double t : {0.05, 0.4, 1.3, 2.7, 6.0}) {
    EXPECT_NEAR(ode_residual(o, t, x0, v0, w, f, 1e-3), 0.0, 5e-3) << "t " << t;
  }
  // The transient dies out: at t = 100 (zeta w_n t >= 25 for zeta = 0.05) only
  // the particular solution remains.
  EXPECT_NEAR(o.time_history(100.0, x0, v0, w, f).homogeneous, 0.0, 1e-9);
}

INSTANTIATE_TEST_SUITE_P(UnderCriticalOver, TransientCase,
                         ::testing::Values(0.05, 0.3, 1.0, 1.0 + 1e-9, 1.7));

TEST(Oscillator, TransientIsContinuousThroughCriticalDamping) {
  const double t = 0.8;
  const auto at = [t](double zeta) {
    return Oscillator::from_damping_ratio(4.0, zeta, 100.0)
        .time_history(t, 0.3, -1.2, 3.0, {10.0, -4.0})
        .homogeneous;
  };
  EXPECT_NEAR(at(1.0 - 1e-7), at(1.0), 1e-8);
  EXPECT_NEAR(at(1.0 + 1e-7), at(1.0), 1e-8);
  // Critical by hand: x_h = e^{-5t} (A + (V + 5A) t). With F = 0, x0 = 1, v0 = 0:
  // x_h(0.2) = e^{-1} (1 + 5 * 0.2) = 2 e^{-1} = 0.7357589.
  EXPECT_NEAR(Oscillator(4.0, 40.0, 100.0).time_history(0.2, 1.0, 0.0, 0.0, 0.0).total(),
              0.7357589, 1e-7);
}

TEST(Oscillator, FreeUndampedByHand) {
  // m = 1, c = 4 (w_n = 2), no damping, x0 = 0.5, v0 = 3:
  // x(t) = 0.5 cos 2t + 1.5 sin 2t; at t = 1: 0.5 * (-0.4161468) + 1.5 * 0.9092974 = 1.1558727.
  const Oscillator o(1.0, 0.0, 4.0);
  EXPECT_NEAR(o.time_history(1.0, 0.5, 3.0, 0.0, 0.0).total(), 1.1558727, 1e-7);
}

TEST(Oscillator, SeedAmplitudePhaseFormEq320And321) {
  // Seed: F = F0 sin(w t), i.e. F = -i F0 in the complex convention.
  // m = 4, b = 8, c = 100, F0 = 10, w = 3: Z = 0.146301, eps = 0.358771 (above);
  // z0 = 0.2, z0' = 0.5, w_n = 5, zeta = 0.2, w_d = 4.8989795:
  //   z0 + Z sin(eps)          = 0.2 + 0.146301 * 0.351123 = 0.251370
  //   z0' + zeta w_n (...) - w Z cos(eps) = 0.5 + 1 * 0.251370 - 3 * 0.146301 * 0.936329
  //                            = 0.5 + 0.251370 - 0.410959 = 0.340411
  //   Z0 = sqrt(0.251370^2 + (0.340411 / 4.8989795)^2) = sqrt(0.0631869 + 0.0048283)
  //      = 0.260797                                                        (eq. 3.20)
  //   phi0 = atan(4.8989795 * 0.251370 / 0.340411) = atan(3.617556) = 1.301101 (eq. 3.21)
  const Oscillator o(4.0, 8.0, 100.0);
  const std::complex<double> f(0.0, -10.0);
  const UnderdampedTransient tr = o.underdamped_transient(0.2, 0.5, 3.0, f);
  EXPECT_NEAR(tr.amplitude, 0.260797, 2e-6);
  EXPECT_NEAR(tr.phase, 1.301101, 2e-6);
  // ... and eq. 3.18 with them is the general transient.
  for (double t : {0.0, 0.3, 1.1}) {
    const double seed = tr.amplitude * std::exp(-0.2 * 5.0 * t) *
                        std::sin(o.damped_frequency() * t + tr.phase);
    EXPECT_NEAR(seed, o.time_history(t, 0.2, 0.5, 3.0, f).homogeneous, 1e-12);
  }
  // Particular part of the seed: Z sin(w t - eps).
  EXPECT_NEAR(o.time_history(0.7, 0.2, 0.5, 3.0, f).particular,
              0.146301 * std::sin(3.0 * 0.7 - 0.358771), 1e-6);
  EXPECT_THROW(Oscillator(4.0, 40.0, 100.0).underdamped_transient(0.2, 0.5, 3.0, f), Error);
}

}  // namespace
}  // namespace seastrip
