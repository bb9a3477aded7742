// Barge heave, seed §3.5 (eq. 3.32-3.63). Hand numbers use a round barge and
// round constants: L = 100, B = 20, D = 5, rho = 1000, g = 10.
#include <gtest/gtest.h>

#include <boost/math/quadrature/gauss_kronrod.hpp>
#include <cmath>
#include <complex>
#include <numbers>

#include "round_barge.hpp"
#include "seastrip/barge/barge.hpp"
#include "seastrip/core/error.hpp"

namespace seastrip {
namespace {

using std::numbers::pi;

using test::round_barge;
using test::round_environment;

Barge half_circle_barge() {
  BargeOptions o;
  o.heave_added_mass = HeaveAddedMassModel::half_circle;
  return Barge(round_barge(), o, round_environment());
}

TEST(BargeHeave, MassAddedMassStiffness) {
  // M = rho B L D = 1000 * 20 * 100 * 5 = 1.0e7 kg                     (eq. 3.61)
  // a_z = rho pi B^2 L / 8 = 1000 * pi * 400 * 100 / 8 = 5e6 pi = 1.5707963e7 kg (eq. 3.34)
  // c_z = rho g B L = 1000 * 10 * 20 * 100 = 2.0e7 N/m                (eq. 3.42)
  const Barge b = half_circle_barge();
  EXPECT_DOUBLE_EQ(b.mass(), 1.0e7);
  EXPECT_NEAR(b.heave_added_mass(), 5.0e6 * pi, 1e-6);
  EXPECT_NEAR(b.heave_added_mass_2d(), 5.0e4 * pi, 1e-9);
  EXPECT_DOUBLE_EQ(b.heave_stiffness(), 2.0e7);
  // DNV readings scale a_z by C_A: image a/b = 20/10 = 2 -> C_A = 1.36.
  BargeOptions image;
  image.heave_added_mass = HeaveAddedMassModel::dnv_image;
  EXPECT_NEAR(Barge(round_barge(), image, round_environment()).heave_added_mass(),
              1.36 * 5.0e6 * pi, 1e-4);
}

TEST(BargeHeave, NaturalPeriodSeedEq362) {
  // T = 2 pi sqrt(D (1 + a_z/M) / g) = 2 pi sqrt(5 (1 + pi/2) / 10)
  //   = 2 pi sqrt(1.2853982) = 2 pi * 1.1337540 = 7.1235866 s,
  // the same as 2 pi sqrt((M + a_z)/c_z) (eq. 3.60) = 2 pi sqrt(2.5707963e7 / 2e7).
  const Barge b = half_circle_barge();
  EXPECT_NEAR(b.heave_natural_period(), 7.1235866, 1e-7);
  EXPECT_NEAR(b.heave_oscillator(DampingSpec::ratio(0.1), 0.0).natural_period(), 7.1235866, 1e-7);
}

TEST(BargeHeave, ExcitingForceSeedEq356ByHand) {
  // k = 0.01 1/m, so w^2 = g k = 0.1 (deep water, eq. 3.57). kD = 0.05, kL/2 = 0.5.
  //   rho g B e^{-kD}           = 1000*10*20 * 0.9512294 = 190245.88 N/m^2 * m
  //   a2D w^2 e^{-kD/2}         = 157079.63 * 0.1 * 0.9753099 = 15320.13
  //   (2/k) sin(kL/2)           = 200 * 0.4794255 = 95.885108
  //   F0 = (190245.88 - 15320.13) * 95.885108 = 174925.75 * 95.885108 = 1.6772775e7 N/m
  const Barge b = half_circle_barge();
  const double omega = std::sqrt(0.1);
  EXPECT_NEAR(b.heave_exciting_force(omega, 0.0).real(), 1.6772775e7, 5.0);
  EXPECT_DOUBLE_EQ(b.heave_exciting_force(omega, 0.0).imag(), 0.0);
  // Head seas are the same wave reversed: the symmetric box gets the same force.
  EXPECT_NEAR(b.heave_exciting_force(omega, pi).real(), 1.6772775e7, 5.0);
}

TEST(BargeHeave, LongWaveLimitIsStiffnessTimesAmplitudeEq359) {
  // k -> 0: F0 -> rho g B L zeta_a = c_z zeta_a at every heading. At w = 1e-3,
  // k = 1e-7, the corrections are O(kD) = 5e-7 relative.
  const Barge b = half_circle_barge();
  for (double beta : {0.0, 0.4, pi / 2.0, 2.5, pi}) {
    EXPECT_NEAR(b.heave_exciting_force(1e-3, beta).real() / b.heave_stiffness(), 1.0, 2e-6)
        << "beta " << beta;
  }
}

TEST(BargeHeave, HeadingGeneralisationReducesToSeedAndIsSymmetric) {
  const Barge b = half_circle_barge();
  const double omega = 0.7;
  const double k = omega * omega / 10.0;
  const double seed = (1000.0 * 10.0 * 20.0 * std::exp(-5.0 * k) -
                       5.0e4 * pi * omega * omega * std::exp(-2.5 * k)) *
                      (2.0 / k) * std::sin(k * 50.0);  // eq. 3.56 as printed
  EXPECT_NEAR(b.heave_exciting_force(omega, 0.0).real(), seed, 1e-9 * std::abs(seed));
  EXPECT_NEAR(b.heave_exciting_force(omega, pi).real(), seed, 1e-9 * std::abs(seed));
  // beta and -beta, beta and pi - beta: mirror images of the same wave.
  EXPECT_NEAR(b.heave_exciting_force(omega, 0.3).real(), b.heave_exciting_force(omega, -0.3).real(), 1e-6);
  EXPECT_NEAR(b.heave_exciting_force(omega, 0.3).real(), b.heave_exciting_force(omega, pi - 0.3).real(), 1e-6);
  // Beam seas: the breadth takes the length's role, sinc(k B/2) instead of sinc(k L/2).
  const double beam = (1000.0 * 10.0 * 20.0 * std::exp(-5.0 * k) -
                       5.0e4 * pi * omega * omega * std::exp(-2.5 * k)) *
                      100.0 * std::sin(k * 10.0) / (k * 10.0);
  EXPECT_NEAR(b.heave_exciting_force(omega, pi / 2.0).real(), beam, 1e-9 * std::abs(beam));
}

TEST(BargeHeave, FroudeKrylovPartAgreesWithQuadratureAtAnyHeading) {
  // Independent check of the sinc factors: integrate the incident pressure
  // rho g e^{-kD} cos(k (x cos b + y sin b)) over the bottom numerically (the
  // sine part vanishes by symmetry). The diffraction term is switched off by
  // comparing at w where it is known: F_FK = F + a2D w^2 e^{-kD/2} (spread).
  const Barge b = half_circle_barge();
  const double omega = 0.9, beta = 0.6;
  const double k = omega * omega / 10.0;
  using boost::math::quadrature::gauss_kronrod;
  const auto inner = [&](double x) {
    return gauss_kronrod<double, 31>::integrate(
        [&](double y) { return std::cos(k * (x * std::cos(beta) + y * std::sin(beta))); }, -10.0,
        10.0, 5, 1e-13);
  };
  const double area_integral = gauss_kronrod<double, 61>::integrate(inner, -50.0, 50.0, 8, 1e-13);
  const double fk = 1000.0 * 10.0 * std::exp(-5.0 * k) * area_integral;
  const double spread = area_integral / 20.0;  // L sinc sinc = (1/B) * bottom integral of the phase
  const double diffraction = 5.0e4 * pi * omega * omega * std::exp(-2.5 * k) * spread;
  EXPECT_NEAR(b.heave_exciting_force(omega, beta).real(), fk - diffraction, 1e-6 * std::abs(fk));
}

TEST(BargeHeave, RadiatedWaveDampingSeedEq339) {
  // b = L rho g^2 A^2 / w^3 = 100 * 1000 * 100 * 0.25 / 1 = 2.5e6 kg/s at A = 0.5, w = 1.
  const Barge b = half_circle_barge();
  EXPECT_NEAR(b.heave_oscillator(DampingSpec::radiated_wave(0.5), 1.0).damping(), 2.5e6, 1e-6);
  // at w = 2 it is 8 times smaller
  EXPECT_NEAR(b.heave_oscillator(DampingSpec::radiated_wave(0.5), 2.0).damping(), 2.5e6 / 8.0, 1e-6);
  EXPECT_THROW(b.heave_oscillator(DampingSpec::radiated_wave(0.5), 0.0), Error);
  EXPECT_DOUBLE_EQ(b.heave_oscillator(DampingSpec::coefficient(123.0), 1.0).damping(), 123.0);
}

TEST(BargeHeave, ResponseAmplitudeAndPhaseByHand) {
  // At k = 0.01 (w = sqrt(0.1) = 0.3162278), zero speed, following waves, zeta_a = 1.5:
  //   F = 1.5 * 1.6772775e7 = 2.5159162e7 N (real, in phase with the crest)
  //   m = M + a_z = 2.5707963e7, c = 2e7, w_n = sqrt(2e7/2.5707963e7) = 0.8820255
  //   b = 2 * 0.1 * sqrt(2.5707963e7 * 2e7) = 0.2 * 2.2675080e7 = 4.5350161e6
  //   c - m w^2 = 2e7 - 2.5707963e6 = 1.7429204e7,   b w = 1.4340980e6
  //   Z = 2.5159162e7 / sqrt(1.7429204e7^2 + 1.4340980e6^2) = 2.5159162e7 / 1.7488104e7 = 1.438644 m
  //   eps = atan(1.4340980e6 / 1.7429204e7) = 0.0820964 rad, so the phase on the crest is -0.0820964
  //   r = 0.3162278 / 0.8820255 = 0.3585245
  const Barge b = half_circle_barge();
  RegularWave w;
  w.amplitude = 1.5;
  w.omega = std::sqrt(0.1);
  w.heading = 0.0;
  const BargeResponse r = b.respond(w, DampingSpec::ratio(0.1), DampingSpec::ratio(0.05));
  EXPECT_NEAR(r.heave.force.real(), 2.5159162e7, 10.0);
  EXPECT_NEAR(r.heave.amplitude, 1.438644, 2e-6);
  EXPECT_NEAR(r.heave.phase, -0.0820964, 1e-6);
  EXPECT_NEAR(r.heave.phase_lag, 0.0820964, 1e-6);
  EXPECT_NEAR(r.heave.frequency_ratio, 0.3585245, 1e-6);
  EXPECT_NEAR(r.heave.daf, r.heave.amplitude * 2e7 / 2.5159162e7, 1e-6);
  EXPECT_DOUBLE_EQ(r.heave.damping_ratio, 0.1);
}

TEST(BargeHeave, TotalTimeHistoryFromAResponse) {
  // z(t) = z_h + z_p from the response's own oscillator and force: starts at
  // the given state and settles on Re{Z e^{i w_e t}} (seed §3.3.1).
  const Barge b = half_circle_barge();
  RegularWave w;
  w.amplitude = 1.0;
  w.omega = 0.6;
  w.heading = pi;
  const BargeResponse r = b.respond(w, DampingSpec::ratio(0.1), DampingSpec::ratio(0.05));
  const Oscillator o = r.heave.oscillator();
  const double we = r.heave.encounter_frequency;
  EXPECT_NEAR(o.time_history(0.0, 0.4, -0.1, we, r.heave.force).total(), 0.4, 1e-14);
  // zeta w_n t = 0.1 * 0.882 * 400 = 35: transient gone.
  const double t = 400.0;
  EXPECT_NEAR(o.time_history(t, 0.4, -0.1, we, r.heave.force).total(),
              (r.heave.motion * std::polar(1.0, we * t)).real(), 1e-12);
}

TEST(BargeHeave, EncounterFrequencyFromTheWaveModule) {
  // Head seas, U = 5 m/s, w = 0.5: k = 0.025, w_e = 0.5 + 0.025 * 5 = 0.625 (eq. 3.29).
  const Barge b = half_circle_barge();
  RegularWave w;
  w.omega = 0.5;
  w.heading = pi;
  w.speed = 5.0;
  const BargeResponse r = b.respond(w, DampingSpec::ratio(0.1), DampingSpec::ratio(0.05));
  EXPECT_NEAR(r.heave.encounter_frequency, 0.625, 1e-12);
  EXPECT_NEAR(r.heave.frequency_ratio, 0.625 / std::sqrt(2e7 / (1e7 + 5e6 * pi)), 1e-12);
}

TEST(BargeHeave, RejectsBadParticulars) {
  BargeParticulars p = round_barge();
  p.draft = 0.0;
  EXPECT_THROW(Barge(p, {}, round_environment()), Error);
  p = round_barge();
  p.depth = 4.0;  // below the draft
  EXPECT_THROW(Barge(p, {}, round_environment()), Error);
}

}  // namespace
}  // namespace seastrip
