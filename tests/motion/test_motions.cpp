// Rigid-body kinematics of points and the equations of motion.
#include <gtest/gtest.h>

#include <cmath>

#include "seastrip/motion/motions.hpp"

namespace seastrip {
namespace {

using cd = std::complex<double>;

TEST(PointMotion, SmallRotationsAboutG) {
  // Roll 0.01 rad moves a point 10 m to port and 2 m above G by
  // theta x r = (0.01, 0, 0) x (0, 10, 2) = (0, -0.02, 0.1): port side up.
  Vector6cd x = Vector6cd::Zero();
  x(3) = 0.01;
  const Eigen::Vector3d g(5.0, 0.0, -1.0), p(5.0, 10.0, 1.0);
  const Eigen::Vector3cd m = point_motion(x, p, g);
  EXPECT_NEAR(std::abs(m.x()), 0.0, 1e-15);
  EXPECT_NEAR(m.y().real(), -0.02, 1e-15);
  EXPECT_NEAR(m.z().real(), 0.1, 1e-15);
  // Pitch (bow down) lowers a point forward of G: (0, 0.01, 0) x (20, 0, 0) = (0, 0, -0.2).
  x = Vector6cd::Zero();
  x(4) = 0.01;
  EXPECT_NEAR(point_motion(x, Eigen::Vector3d(25.0, 0.0, -1.0), g).z().real(), -0.2, 1e-15);
  // Heave adds to every point alike.
  x = Vector6cd::Zero();
  x(2) = cd(0.3, -0.4);
  EXPECT_NEAR(std::abs(point_motion(x, p, g).z() - cd(0.3, -0.4)), 0.0, 1e-15);
}

TEST(FeltAcceleration, GravityOfATiltedDeck) {
  // In a slow roll the point barely accelerates, but the deck is tilted: the
  // lashing feels g phi transversely, and g theta (backwards) for pitch.
  const double g = 9.81, w = 1e-4;
  Vector6cd x = Vector6cd::Zero();
  x(3) = 0.05;
  const Eigen::Vector3d cog = Eigen::Vector3d::Zero(), p(0.0, 0.0, 0.0);
  const Eigen::Vector3cd a = felt_acceleration(x, w, p, cog, g);
  EXPECT_NEAR(a.y().real(), g * 0.05, 1e-9);
  x = Vector6cd::Zero();
  x(4) = 0.02;
  EXPECT_NEAR(felt_acceleration(x, w, p, cog, g).x().real(), -g * 0.02, 1e-9);
  // A fast heave: only the kinematic acceleration -omega^2 z.
  x = Vector6cd::Zero();
  x(2) = 1.0;
  EXPECT_NEAR(felt_acceleration(x, 2.0, p, cog, g).z().real(), -4.0, 1e-12);
}

TEST(EquationsOfMotion, UncoupledOscillatorAndNaturalMode) {
  // One heave oscillator: X = F / (C - omega^2 (M + A) + i omega B).
  Matrix6d m = Matrix6d::Zero(), c = Matrix6d::Zero();
  m(2, 2) = 2.0;
  c(2, 2) = 8.0;
  RadiationMatrices r;
  r.solved_frequency = 1.5;
  r.added_mass(2, 2) = 1.0;
  r.damping(2, 2) = 0.6;
  Vector6cd f = Vector6cd::Zero();
  f(2) = 1.0;
  const Vector6cd x = solve_motions(1.5, m, r, Matrix6d::Zero(), c, f);
  const cd expected = 1.0 / cd(8.0 - 2.25 * 3.0, 1.5 * 0.6);
  EXPECT_NEAR(std::abs(x(2) - expected), 0.0, 1e-14);
  for (int j : {0, 1, 3, 4, 5}) EXPECT_EQ(x(j), cd(0.0));  // restrained where nothing acts
  // Natural frequency with A = 1 at all frequencies: sqrt(8 / 3); damping ratio 0.6 / (2 sqrt(3 * 8)).
  const NaturalMode mode = natural_mode(2, m, c, [&](double) { return r; });
  EXPECT_TRUE(mode.converged);
  EXPECT_NEAR(mode.frequency, std::sqrt(8.0 / 3.0), 1e-9);
  EXPECT_NEAR(mode.damping_ratio, 0.6 / (2.0 * std::sqrt(24.0)), 1e-12);
}

TEST(EquationsOfMotion, NaturalModeFromASlopeTakesANewtonStep) {
  // A(omega) = 1 + 0.5 / (1 + omega^2), smooth as a ship's near resonance. From
  // a start 1e-7 off the root with the root's slope (as the iteration on
  // interpolated coefficients gives them), the first step is Newton's and the
  // second evaluation meets the 1e-8 test; without the slope the damped step
  // halves the error only, and a third evaluation is needed.
  Matrix6d m = Matrix6d::Zero(), c = Matrix6d::Zero();
  m(2, 2) = 2.0;
  c(2, 2) = 8.0;
  int evaluations = 0;
  auto radiation = [&](double w) {
    ++evaluations;
    RadiationMatrices r;
    r.solved_frequency = w;
    r.added_mass(2, 2) = 1.0 + 0.5 / (1.0 + w * w);
    r.damping(2, 2) = 0.1;
    return r;
  };
  const NaturalMode root = natural_mode(2, m, c, radiation);
  ASSERT_TRUE(root.converged);
  ASSERT_LT(root.slope, 0.0);  // f = sqrt(C / (M + A)) - omega falls through its root
  const double start = root.frequency * (1.0 + 1e-7);
  evaluations = 0;
  const NaturalMode newton = natural_mode(2, m, c, radiation, 0.0, start, root.slope);
  EXPECT_TRUE(newton.converged);
  EXPECT_EQ(evaluations, 2);
  EXPECT_NEAR(newton.frequency, root.frequency, 2e-8 * root.frequency);
  evaluations = 0;
  const NaturalMode damped = natural_mode(2, m, c, radiation, 0.0, start);
  EXPECT_TRUE(damped.converged);
  EXPECT_GE(evaluations, 3);
  // A slope that would step beyond the factor-2 guard is not taken.
  evaluations = 0;
  const NaturalMode guarded = natural_mode(2, m, c, radiation, 0.0, start, -1e-12);
  EXPECT_TRUE(guarded.converged);
  EXPECT_NEAR(guarded.frequency, root.frequency, 2e-8 * root.frequency);
}

TEST(EquationsOfMotion, NaturalModeWithoutAPositiveVirtualMassIsFiniteAndNotConverged) {
  // A negative added mass larger than the mass at the frequencies near
  // sqrt(C/M) (as a spiky hull can give): omega^2 (M + A) = C has no root there.
  // The iteration must stop with a finite frequency, flagged unconverged,
  // instead of taking the square root of a negative number (a NaN that then
  // failed the next section solve).
  Matrix6d m = Matrix6d::Zero(), c = Matrix6d::Zero();
  m(2, 2) = 2.0;
  c(2, 2) = 8.0;
  auto radiation = [](double w) {
    RadiationMatrices r;
    r.solved_frequency = w;
    r.added_mass(2, 2) = w > 1.0 ? -3.0 : 1.0;  // M + A = -1 above 1 rad/s
    r.damping(2, 2) = 0.6;
    return r;
  };
  const NaturalMode mode = natural_mode(2, m, c, radiation);
  EXPECT_FALSE(mode.converged);
  EXPECT_TRUE(std::isfinite(mode.frequency)) << mode.frequency;
  EXPECT_GT(mode.frequency, 0.0);
  EXPECT_TRUE(std::isfinite(mode.period));
  EXPECT_TRUE(std::isfinite(mode.damping_ratio));
}

}  // namespace
}  // namespace seastrip
