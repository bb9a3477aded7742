// Spectral moments, response statistics and encounter-frequency spectra
// (lib/seastrip/wave/statistics.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "seastrip/core/error.hpp"
#include "seastrip/wave/spectrum.hpp"
#include "seastrip/wave/statistics.hpp"

namespace seastrip {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kG = 9.81;

// from .. to, n points, finer at the low end (quadratic spacing): non-uniform on purpose.
Eigen::ArrayXd grid(double from, double to, Eigen::Index n) {
  const Eigen::ArrayXd t = Eigen::ArrayXd::LinSpaced(n, 0.0, 1.0);
  return from + (to - from) * (0.4 * t + 0.6 * t.square());
}

TEST(Moments, TrapezoidOnANonUniformGrid) {
  // S = omega on [0, 2]: linear, so m0 = 2 exactly; m1 = 8/3 with an O(h^2) error that
  // quarters when the grid is refined by two (the rule's order: 3.5..4.5 allows for the
  // non-uniform spacing's higher-order terms).
  const Eigen::ArrayXd coarse = grid(0.0, 2.0, 41);
  const Eigen::ArrayXd fine = grid(0.0, 2.0, 81);
  EXPECT_NEAR(spectral_moment(coarse, coarse, 0), 2.0, 1e-14);
  const double e_coarse = spectral_moment(coarse, coarse, 1) - 8.0 / 3.0;
  const double e_fine = spectral_moment(fine, fine, 1) - 8.0 / 3.0;
  EXPECT_GT(e_coarse, 0.0);  // convex integrand: the trapezoid overestimates
  EXPECT_NEAR(e_coarse / e_fine, 4.0, 0.5);
  const SpectralMoments m = spectral_moments(fine, fine);
  EXPECT_DOUBLE_EQ(m.m1, spectral_moment(fine, fine, 1));
  EXPECT_DOUBLE_EQ(m.m4, spectral_moment(fine, fine, 4));
  EXPECT_THROW(spectral_moment(coarse, fine, 0), Error);
}

TEST(Moments, StatisticsFromMomentsByHand) {
  SpectralMoments m;
  m.m0 = 0.25;  // rms 0.5
  m.m1 = 0.25 * 2.0 * kPi / 8.0;
  m.m2 = 0.25 * std::pow(2.0 * kPi / 7.0, 2);
  const ResponseStatistics r = response_statistics(m);
  EXPECT_DOUBLE_EQ(r.rms, 0.5);
  EXPECT_DOUBLE_EQ(r.significant_amplitude, 1.0);
  EXPECT_DOUBLE_EQ(r.significant_double_amplitude, 2.0);
  EXPECT_NEAR(r.mean_period, 8.0, 1e-14);
  EXPECT_NEAR(r.zero_crossing_period, 7.0, 1e-14);
  // Moments combine linearly (short-crested seas).
  const SpectralMoments two = 0.5 * m + 1.5 * m;
  EXPECT_DOUBLE_EQ(two.m0, 0.5);
  EXPECT_DOUBLE_EQ(two.m2, 2.0 * m.m2);
}

TEST(Moments, FlatRaoReproducesTheWaveStatistics) {
  // |RAO| = 1: the response is the wave elevation, so 4 sqrt(m0) = Hs. On the 0.05..5
  // rad/s seakeeping grid within the 0.5% of docs/design.md#accuracy-targets (the omega^-5 tail above 5 rad/s holds
  // 1.25 (omega_p/5)^4 = 4e-4 of m0 for Tp = 9 s; the peak's trapezoid error is smaller).
  const Eigen::ArrayXd omega = grid(0.05, 5.0, 400);
  for (double gamma : {1.0, 3.3, 6.0}) {
    const WaveSpectrum s = Jonswap(3.5, 9.0, gamma);
    const Eigen::ArrayXd rao = Eigen::ArrayXd::Ones(omega.size());
    const ResponseStatistics r =
        response_statistics(spectral_moments(omega, rao.square() * evaluate(s, omega)));
    EXPECT_NEAR(r.significant_double_amplitude / 3.5, 1.0, 5e-3) << gamma;
    EXPECT_NEAR(r.significant_amplitude / 1.75, 1.0, 5e-3) << gamma;
  }
  // Periods of Pierson-Moskowitz: m2's integrand decays only as omega^-3, so the grid
  // must reach 20 rad/s (tail 1.26 (omega_p/20)^2 = 0.15% of m2, 0.08% of Tz); T1 and Tz
  // against the exact ratios of the shape within 0.3%.
  const Eigen::ArrayXd wide = grid(0.05, 20.0, 1200);
  const Bretschneider b = Bretschneider::from_tp(3.5, 9.0);
  const ResponseStatistics r = response_statistics(spectral_moments(wide, evaluate(b, wide)));
  EXPECT_NEAR(r.zero_crossing_period / b.tz(), 1.0, 3e-3);
  EXPECT_NEAR(r.mean_period / b.t1(), 1.0, 3e-3);
}

// A heave-like response: a damped resonance at omega_0 felt at the encounter frequency.
Eigen::ArrayXd heave_like_response(const Eigen::ArrayXd& omega, double speed, double heading) {
  const Eigen::ArrayXd we = (omega - omega.square() * speed * std::cos(heading) / kG).abs();
  const double w0 = 0.9;
  const double zeta = 0.15;
  const Eigen::ArrayXd r = we / w0;
  const Eigen::ArrayXd rao2 = 1.0 / ((1.0 - r.square()).square() + (2.0 * zeta * r).square());
  return rao2 * evaluate(Jonswap(3.0, 8.0), omega);
}

TEST(Encounter, ZeroSpeedMomentsAreTheWaveMoments) {
  const Eigen::ArrayXd omega = grid(0.05, 5.0, 400);
  const Eigen::ArrayXd f = heave_like_response(omega, 0.0, 0.0);
  const SpectralMoments wave = spectral_moments(omega, f);
  for (double heading : {0.0, 1.0, kPi}) {
    const SpectralMoments enc = encounter_moments(omega, f, 0.0, heading, kG);
    EXPECT_DOUBLE_EQ(enc.m0, wave.m0);
    EXPECT_DOUBLE_EQ(enc.m1, wave.m1);
    EXPECT_DOUBLE_EQ(enc.m2, wave.m2);
    EXPECT_DOUBLE_EQ(enc.m4, wave.m4);
  }
  // Beam seas: no Doppler shift at any speed (cos(pi/2) ~ 6e-17, hence NEAR).
  const SpectralMoments beam = encounter_moments(omega, f, 10.0, kPi / 2.0, kG);
  EXPECT_NEAR(beam.m2, wave.m2, 1e-12 * wave.m2);
  // Head seas shorten the periods; m0 does not change with the frequency axis.
  const SpectralMoments head = encounter_moments(omega, f, 8.0, kPi, kG);
  EXPECT_DOUBLE_EQ(head.m0, wave.m0);
  EXPECT_GT(head.m2, 1.5 * wave.m2);
}

TEST(Encounter, BinnedSpectrumKeepsTheEnergyAndTheMomentsInFollowingSeas) {
  // U = 6 m/s in following seas: a = U/g = 0.612 s, the fold at omega = 0.817 rad/s,
  // omega_e = 0 at 1.635 rad/s, both inside a Tp = 8 s sea (omega_p = 0.785): all three
  // branches carry energy. Binned in |omega_e| the energy is the wave-domain m0 to
  // rounding (every omega lands in exactly one bin), and m2 from the bins (bin centres)
  // agrees with the wave-domain m2 to the bins' O(de^2) and the grid's O(h^2): 0.5%.
  const double speed = 6.0;
  const Eigen::ArrayXd omega = grid(0.05, 5.0, 2000);
  const Eigen::ArrayXd f = evaluate(Jonswap(3.0, 8.0), omega);
  const double a = speed / kG;
  const double top = std::abs(5.0 - a * 25.0) * (1.0 + 1e-9);
  const Eigen::ArrayXd edges = Eigen::ArrayXd::LinSpaced(4001, 0.0, top);
  const Eigen::ArrayXd density = encounter_spectrum(omega, f, speed, 0.0, kG, edges);
  const Eigen::Index n = density.size();
  const Eigen::ArrayXd width = edges.tail(n) - edges.head(n);
  const Eigen::ArrayXd centre = 0.5 * (edges.tail(n) + edges.head(n));
  const SpectralMoments enc = encounter_moments(omega, f, speed, 0.0, kG);
  EXPECT_NEAR((density * width).sum(), enc.m0, 1e-10 * enc.m0);
  EXPECT_NEAR((density * width * centre.square()).sum() / enc.m2, 1.0, 5e-3);
  EXPECT_NEAR((density * width * centre).sum() / enc.m1, 1.0, 5e-3);
  // The fold piles energy up at omega_e,max = 1/(4a) = 0.409 rad/s: the density just
  // below it exceeds the density well away from it (measured 9.66 at 0.40 against 0.40
  // at 0.30 and 0.016 at 0.42 m^2 s/rad; the limits leave room for other grids).
  const auto bin_of = [&](double e) { return static_cast<Eigen::Index>(e / top * 4000.0); };
  EXPECT_GT(density[bin_of(0.40)], 2.0 * density[bin_of(0.30)]);
  // Past the fold only the negative branch (omega ~ 2 rad/s, far above the peak) is left.
  EXPECT_LT(density[bin_of(0.42)], 0.2 * density[bin_of(0.40)]);
}

TEST(Encounter, EachBranchSendsEnergyWhereTheDopplerShiftSays) {
  // A narrow hat of response at one wave frequency lands in the bin of |omega_e(omega)|
  // on each of the three following-sea branches.
  const double speed = 6.0;
  const double a = speed / kG;
  const Eigen::ArrayXd omega = Eigen::ArrayXd::LinSpaced(3001, 0.0, 3.0);
  const Eigen::ArrayXd edges = Eigen::ArrayXd::LinSpaced(201, 0.0, 2.0);
  for (double w0 : {0.5, 1.2, 2.5}) {  // rising, falling, negative branch
    const Eigen::ArrayXd hat = (1.0 - (omega - w0).abs() / 0.003).max(0.0);
    const Eigen::ArrayXd density = encounter_spectrum(omega, hat, speed, 0.0, kG, edges);
    Eigen::Index peak = 0;
    density.maxCoeff(&peak);
    const double expected = std::abs(w0 - a * w0 * w0);
    EXPECT_LE(edges[peak], expected) << w0;
    EXPECT_GE(edges[peak + 1], expected) << w0;
    EXPECT_NEAR((density * 0.01).sum(), 0.003, 1e-12) << w0;  // the hat's area
  }
}

TEST(Encounter, HeadSeasBinnedSpectrumIsTheJacobianForm) {
  // Head seas, U = 8 m/s: omega_e = omega + a omega^2, S_r(omega_e) = f(omega) / (1 + 2 a omega).
  // Bins of 0.002 rad/s against the point formula at the bin centre: the bin average
  // differs by O(de^2 S'') ~ 1e-6 relative; the response's linear interpolation between
  // grid points (h = 0.0025) by O(h^2 f''/f) ~ 1e-4 near the peak; 1e-3 of the peak value.
  const double speed = 8.0;
  const double a = speed / kG;
  const Eigen::ArrayXd omega = Eigen::ArrayXd::LinSpaced(2001, 0.05, 5.0);
  const Jonswap s(3.0, 10.0);
  const Eigen::ArrayXd f = evaluate(s, omega);
  const Eigen::ArrayXd edges = Eigen::ArrayXd::LinSpaced(1001, 0.1, 2.1);
  const Eigen::ArrayXd density = encounter_spectrum(omega, f, speed, kPi, kG, edges);
  const double peak = density.maxCoeff();
  for (Eigen::Index k = 0; k < density.size(); k += 10) {
    const double e = 0.5 * (edges[k] + edges[k + 1]);
    const double w = 2.0 * e / (1.0 + std::sqrt(1.0 + 4.0 * a * e));
    EXPECT_NEAR(density[k], s(w) / (1.0 + 2.0 * a * w), 1e-3 * peak) << e;
  }
}

TEST(ShortCrested, TendsToLongCrestedAsSpreadingNarrows) {
  // A heave-like response at 4 m/s, mean wave direction 150 deg, 24 headings: the
  // short-crested moments (weights times long-crested moments) approach the
  // long-crested ones monotonically as s grows; at s = 1e5 all weight is on 150 deg
  // (the spreading's mass beyond the bin edge is erfc(20) ~ 0) so they agree to rounding.
  const double speed = 4.0;
  const Eigen::ArrayXd omega = grid(0.05, 5.0, 400);
  const Eigen::ArrayXd headings = Eigen::ArrayXd::LinSpaced(24, 0.0, 23.0 * kPi / 12.0);
  const double mean = headings[10];
  const SpectralMoments lc =
      encounter_moments(omega, heave_like_response(omega, speed, mean), speed, mean, kG);
  double previous = std::numeric_limits<double>::infinity();
  double at_s1 = 0.0;
  for (double s : {1.0, 10.0, 100.0, 1000.0, 1e5}) {
    const DirectionalWeights w = direction_weights(CosineSpreading(s, mean), headings);
    SpectralMoments sc;
    for (Eigen::Index j = 0; j < headings.size(); ++j) {
      sc += w.weights[j] *
            encounter_moments(omega, heave_like_response(omega, speed, headings[j]), speed, headings[j], kG);
    }
    const double diff = std::abs(sc.m2 / lc.m2 - 1.0) + std::abs(sc.m0 / lc.m0 - 1.0);
    if (s == 1.0) at_s1 = diff;
    EXPECT_LT(diff, previous) << s;
    previous = diff;
  }
  EXPECT_GT(at_s1, 0.01);  // the spreading does matter at s = 1
  EXPECT_LT(previous, 1e-12);
  // A response that does not depend on heading is the same for any spreading.
  const Eigen::ArrayXd flat = evaluate(Jonswap(3.0, 8.0), omega);
  const DirectionalWeights w = direction_weights(CosineSpreading(2.0, mean), headings);
  SpectralMoments sc;
  for (Eigen::Index j = 0; j < headings.size(); ++j) sc += w.weights[j] * spectral_moments(omega, flat);
  EXPECT_NEAR(sc.m0, spectral_moments(omega, flat).m0, 1e-14);
}

TEST(Extremes, MostProbableMaximumByHand) {
  // m0 = 1 m^2, Tz = 8 s, 3 hours: N = 10800 / 8 = 1350 cycles, ln N = 7.2078599,
  // MPM = sqrt(2 ln N) = 3.7968039 m; expected maximum adds the factor
  // 1 + 0.5772157 / (2 ln N) = 1.0400407: 3.9488306 m. Worked with a calculator to 8 digits.
  EXPECT_NEAR(most_probable_maximum(1.0, 8.0, 10800.0), 3.7968039, 1e-7);
  EXPECT_NEAR(expected_maximum(1.0, 8.0, 10800.0), 3.9488306, 1e-7);
  // m0 = 0.25 m^2, Tz = 6.5 s, one hour: sqrt(0.5 ln(553.85)) = 1.7772010 m.
  EXPECT_NEAR(most_probable_maximum(0.25, 6.5, 3600.0), 1.7772010, 1e-7);
  // Fewer than one cycle: no maximum to speak of.
  EXPECT_EQ(most_probable_maximum(1.0, 8.0, 4.0), 0.0);
  EXPECT_THROW(most_probable_maximum(1.0, 0.0, 10.0), Error);
}

// Ochi's slamming probability is the product of the probabilities of the bottom
// emerging (depth exceeded) and of the relative velocity exceeding the
// threshold: with d = sqrt(2 m0) and v_th = sqrt(2 m2) each factor is e^-1.
// Ochi's threshold for a 160 m ship is 0.093 sqrt(g L) = 3.68 m/s (12 ft/s for
// his 520 ft ship, Froude-scaled).
TEST(Extremes, OchiSlamming) {
  SpectralMoments m;
  m.m0 = 0.5;
  m.m2 = 0.5 * std::pow(2.0 * std::numbers::pi / 8.0, 2);
  const ResponseStatistics s = response_statistics(m);
  const Exceedance e = slamming(std::sqrt(2.0 * m.m0), std::sqrt(2.0 * m.m2), s);
  EXPECT_NEAR(e.probability, std::exp(-2.0), 1e-15);
  EXPECT_NEAR(e.per_hour, 450.0 * std::exp(-2.0), 1e-9);  // Tz = 8 s
  EXPECT_EQ(slamming(-1.0, 1.0, s).probability, 0.0);     // a point above the water does not slam
  EXPECT_EQ(slamming(1.0, 1.0, response_statistics(SpectralMoments{})).probability, 0.0);
  EXPECT_NEAR(ochi_threshold_velocity(158.5, 9.81), 0.093 * std::sqrt(9.81 * 158.5), 1e-12);
  EXPECT_NEAR(ochi_threshold_velocity(520 * 0.3048, 9.81) / 0.3048, 12.0, 0.1);  // Ochi's 12 ft/s
}

// Rayleigh exceedance per oscillation and per hour: a level of sqrt(2 m0) is
// exceeded by e^-1 of the amplitudes; with Tz = 2 pi sqrt(m0/m2) = 6 s that is
// 600 e^-1 times an hour. No motion, no exceedance.
TEST(Extremes, AmplitudeExceedancePerOscillationAndPerHour) {
  SpectralMoments m;
  m.m0 = 0.3;
  m.m2 = m.m0 * std::pow(2.0 * std::numbers::pi / 6.0, 2);
  const Exceedance e = amplitude_exceedance(std::sqrt(2.0 * m.m0), response_statistics(m));
  EXPECT_NEAR(e.probability, std::exp(-1.0), 1e-15);
  EXPECT_NEAR(e.per_hour, 600.0 * std::exp(-1.0), 1e-9);
  const Exceedance none = amplitude_exceedance(1.0, response_statistics(SpectralMoments{}));
  EXPECT_EQ(none.probability, 0.0);
  EXPECT_EQ(none.per_hour, 0.0);
}

}  // namespace
}  // namespace seastrip
