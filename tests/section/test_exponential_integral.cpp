// E1(z) against independent references: Boost.Math quadrature of an integral
// representation in the complex plane, and Boost.Math's real expint / Ei on the
// real axis. Tolerance 1e-13 relative: the implementation is designed for ~2e-14
// (series cancellation bounded by e^{4.5} eps, see exponential_integral.cpp) and
// the long-double quadrature reference is good to ~1e-17; the margin is for the
// libm log/exp on other platforms.

#include "seastrip/section/exponential_integral.hpp"

#include <boost/math/constants/constants.hpp>
#include <boost/math/quadrature/exp_sinh.hpp>
#include <boost/math/special_functions/expint.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdio>
#include <vector>

namespace {

using cd = std::complex<double>;
using cld = std::complex<long double>;
constexpr double pi = boost::math::constants::pi<double>();

// E1(z) = e^{-z} int_0^inf e^{-t}/(z + t) dt (substitute t -> z + t in A&S 5.1.1), |arg z| < pi.
// The pole t = -z comes close to the path when z is near the negative real axis,
// so the path is rotated to t = tau e^{i theta}, theta = +-pi/4 on the side away
// from the pole (Cauchy: no singularity is crossed; e^{-t} still decays). On the
// cut itself (Im z = +0) the rotation upwards gives the limit from above.
cd e1_by_quadrature(cd z) {
  const long double quarter_pi = boost::math::constants::pi<long double>() / 4;
  long double theta = std::signbit(z.imag()) ? -quarter_pi : quarter_pi;
  if (z.real() > 0.0 && std::abs(z.imag()) < z.real()) theta = 0.0L;
  const cld e(std::cos(theta), std::sin(theta));
  const cld zl(z.real(), z.imag());
  boost::math::quadrature::exp_sinh<long double> quad;
  auto integrand = [&](long double tau) { return std::exp(-tau * e) / (zl + tau * e); };
  const long double re = quad.integrate([&](long double t) { return integrand(t).real(); }, 1e-19L);
  const long double im = quad.integrate([&](long double t) { return integrand(t).imag(); }, 1e-19L);
  const cld value = std::exp(-zl) * e * cld(re, im);
  return {static_cast<double>(value.real()), static_cast<double>(value.imag())};
}

double relative_error(cd value, cd reference) { return std::abs(value - reference) / std::abs(reference); }

TEST(ExponentialIntegral, MatchesQuadratureOverTheComplexPlane) {
  // Radii across both algorithms and their switch (series where |z| + Re z <= 4.5),
  // angles over the whole principal sheet, including 1e-6 from the cut.
  double worst = 0.0;
  for (double r : {1e-3, 0.1, 0.7, 1.5, 2.2, 2.3, 3.0, 4.4, 4.6, 7.0, 12.0, 25.0, 40.0, 49.9, 50.1, 80.0, 150.0}) {
    for (int k = 0; k <= 48; ++k) {
      double arg = -pi + pi * k / 24.0;
      if (k == 0) arg = -pi + 1e-6;
      if (k == 48) arg = pi - 1e-6;
      const cd z = std::polar(r, arg);
      if (std::abs(z) > 40.0 && z.real() > 30.0) continue;  // E1 underflows towards 1e-300 there
      const double err = relative_error(seastrip::exponential_integral_e1(z), e1_by_quadrature(z));
      worst = std::max(worst, err);
      EXPECT_LT(err, 1e-13) << "z = " << z;
    }
  }
  char text[32];
  std::snprintf(text, sizeof text, "%.2e", worst);
  RecordProperty("worst_relative_error", text);
}

TEST(ExponentialIntegral, SmoothAcrossTheSeriesFractionSwitch) {
  // Points just inside and outside |z| + Re z = 4.5 along several directions:
  // both algorithms must give the same function there.
  for (double arg : {0.0, 0.6, 1.2, 1.8, 2.4, 2.9}) {
    const double c = std::cos(arg);
    const double r = 4.5 / (1.0 + c);
    for (double f : {1.0 - 1e-9, 1.0 + 1e-9}) {
      const cd z = std::polar(r * f, arg);
      EXPECT_LT(relative_error(seastrip::exponential_integral_e1(z), e1_by_quadrature(z)), 1e-13) << z;
    }
  }
}

TEST(ExponentialIntegral, MatchesBoostExpintOnThePositiveRealAxis) {
  for (double x : {1e-8, 1e-3, 0.1, 0.5, 1.0, 2.0, 2.25, 2.26, 3.0, 5.0, 10.0, 30.0, 100.0, 600.0}) {
    const cd v = seastrip::exponential_integral_e1(cd(x, 0.0));
    const double ref = boost::math::expint(1, x);
    EXPECT_LT(std::abs(v.real() - ref) / ref, 1e-13) << x;
    EXPECT_EQ(v.imag(), 0.0) << x;
  }
}

TEST(ExponentialIntegral, BranchOnTheNegativeRealAxis) {
  // E1(-x +- i0) = -Ei(x) -+ i pi (A&S 5.1.7): the sign of the zero imaginary part
  // picks the side of the cut, as for std::log.
  for (double x : {1e-6, 0.3, 1.0, 4.0, 10.0, 30.0, 49.0, 60.0, 300.0, 700.0}) {
    const double ei = boost::math::expint(x);
    const cd above = seastrip::exponential_integral_e1(cd(-x, 0.0));
    const cd below = seastrip::exponential_integral_e1(cd(-x, -0.0));
    EXPECT_LT(std::abs(above.real() + ei) / std::abs(ei), 1e-13) << x;
    EXPECT_NEAR(above.imag(), -pi, 1e-13) << x;
    EXPECT_LT(std::abs(below.real() + ei) / std::abs(ei), 1e-13) << x;
    EXPECT_NEAR(below.imag(), pi, 1e-13) << x;
  }
}

TEST(ExponentialIntegral, ScaledFormFarOut) {
  // The Green function meets |z| up to K times the section size at high frequency,
  // e.g. 1e5 in the infinite-frequency checks: no overflow, ~1/z behaviour.
  for (cd z : {cd(-2e5, 1e3), cd(-2e5, 0.0), cd(-1e4, -3e3), cd(0.0, 1e6), cd(5e4, 1.0)}) {
    const cd u = 1.0 / z;
    EXPECT_LT(relative_error(seastrip::scaled_exponential_integral_e1(z), u * (1.0 - u + 2.0 * u * u - 6.0 * u * u * u)), 1e-12) << z;
  }
}

TEST(ExponentialIntegral, ScaledFormAndSymmetry) {
  for (cd z : {cd(-3.0, 0.5), cd(-20.0, 15.0), cd(0.5, 8.0), cd(70.0, -3.0), cd(-1.0, 1e-12)}) {
    const cd e1 = seastrip::exponential_integral_e1(z);
    const cd scaled = seastrip::scaled_exponential_integral_e1(z);
    if (std::abs(z) < 50.0) {
      EXPECT_LT(relative_error(scaled, std::exp(z) * e1), 1e-13) << z;
    }
    // Schwarz reflection: E1(conj z) = conj E1(z).
    EXPECT_LT(relative_error(seastrip::exponential_integral_e1(std::conj(z)), std::conj(e1)), 1e-15) << z;
  }
  // e^z E1(z) ~ 1/z (1 - 1/z + 2/z^2 - ...) for large |z| (A&S 5.1.51).
  const cd z(400.0, -300.0);
  // Truncated after the 24/z^4 term, so the reference itself is off by ~120/|z|^5 = 4e-12.
  const cd u = 1.0 / z;
  const cd asym = u * (1.0 - u + 2.0 * u * u - 6.0 * u * u * u + 24.0 * u * u * u * u);
  EXPECT_LT(relative_error(seastrip::scaled_exponential_integral_e1(z), asym), 2e-11);
}

}  // namespace

namespace {

TEST(ExponentialIntegral, BatchContinuedScaledE1MatchesQuadrature) {
  // H(z) = e^z E1(z) + i pi sgn(Im z) e^z on the left half plane, in one batch call
  // (the close-fit solver's path: series by the Goertzel recurrence, four lanes of
  // unequal |z| at a time), against the quadrature E1. Same 1e-13 as above: the
  // batch is designed for the same ~2e-14 relative to |H|.
  std::vector<cd> z;
  for (double r : {1e-3, 0.1, 0.7, 1.5, 2.3, 3.0, 4.4, 4.6, 7.0, 12.0, 25.0, 49.9, 50.1, 80.0}) {
    for (int k = 0; k <= 24; ++k) {
      double arg = 0.5 * pi + 0.5 * pi * k / 12.0;  // pi/2 .. 3 pi/2, i.e. Re z <= 0
      if (k == 12) arg = pi - 1e-6;  // just above the cut ...
      if (k == 13) arg = pi + 1e-6;  // ... and just below
      z.push_back(std::polar(r, arg));
    }
  }
  std::vector<cd> exp_z, log_minus_z, h(z.size()), phi(z.size());
  for (const cd& x : z) exp_z.push_back(std::exp(x)), log_minus_z.push_back(std::log(-x));
  seastrip::continued_scaled_exponential_integral_e1(z, exp_z, log_minus_z, h, phi);
  double worst = 0.0;
  for (std::size_t i = 0; i < z.size(); ++i) {
    const double sgn = std::signbit(z[i].imag()) ? -1.0 : 1.0;
    const cd reference = exp_z[i] * e1_by_quadrature(z[i]) + sgn * cd(0.0, pi) * exp_z[i];
    const double err = relative_error(h[i], reference);
    worst = std::max(worst, err);
    EXPECT_LT(err, 1e-13) << "batch, z = " << z[i];
    // Phi exactly H + ln(-z), on the short series's and the tables' paths alike.
    EXPECT_EQ(phi[i], h[i] + log_minus_z[i]) << "batch Phi, z = " << z[i];
    // The point function agrees with the batch.
    EXPECT_LT(relative_error(seastrip::continued_scaled_exponential_integral_e1(z[i], exp_z[i], log_minus_z[i]), reference), 1e-13)
        << "point, z = " << z[i];
  }
  std::printf("batch H: worst relative error %.2e\n", worst);
}

}  // namespace

namespace {

// The batch's tabulated H (|z| >= 4.5 outside the short series: Taylor tiles in
// u = ln(-z), exponential_integral.cpp) against the point function, which takes
// the series, the continued fraction or the asymptotic series there (each held to
// the quadrature above): on a dense polar grid over the whole tiled region of the
// left half plane, 4.5 <= |z| < 4096, both sides of the negative real axis and
// right up to the imaginary axis. The bound is the point function's own accuracy
// (~2e-14 relative): the tables add no error that a close-fit solve could see.
// (The old batch, series and continued fraction, gives the same values as the
// point function, so this is also the change the tables make to a solve.)
TEST(ExponentialIntegral, TabulatedBatchEqualsThePointFunction) {
  std::vector<cd> z;
  for (int a = 0; a <= 600; ++a) {
    const double r = 4.5 * std::pow(4095.0 / 4.5, a / 600.0);
    for (int k = 0; k <= 180; ++k) {
      // pi/2 .. 3 pi/2 with the cut itself approached from both sides; the
      // offsets keep the points off the tiles' edges and centres alike.
      double arg = 0.5 * pi + pi * (k + 0.37 * (a % 3) / 3.0) / 180.0;
      if (k == 90) arg = pi - 1e-9;
      if (k == 91) arg = pi + 1e-9;
      z.push_back(std::polar(r, std::min(arg, 1.5 * pi)));
    }
  }
  std::vector<cd> exp_z, log_minus_z, h(z.size()), phi(z.size());
  for (const cd& x : z) exp_z.push_back(std::exp(x)), log_minus_z.push_back(std::log(-x));
  seastrip::continued_scaled_exponential_integral_e1(z, exp_z, log_minus_z, h, phi);
  double worst = 0.0;
  cd worst_z;
  for (std::size_t i = 0; i < z.size(); ++i) {
    const cd reference = seastrip::continued_scaled_exponential_integral_e1(z[i], exp_z[i], log_minus_z[i]);
    // Relative to the size of the two terms H = e^z E1(z) + i pi sgn e^z: where
    // they cancel (H has zeros in the left half plane; |H| = 0.002 against terms
    // of 0.15 near z = -3 - 6i) no evaluation is relatively accurate in |H|, the
    // quadrature reference either.
    const double size = std::abs(reference - cd(0.0, pi) * exp_z[i]) + pi * std::abs(exp_z[i]);
    const double err = std::abs(h[i] - reference) / size;
    if (err > worst) worst = err, worst_z = z[i];
  }
  EXPECT_LT(worst, 3e-14) << "at z = " << worst_z;
  std::printf("tabulated H: worst relative difference from the point function %.2e at z = (%g, %g)\n", worst,
              worst_z.real(), worst_z.imag());
}

}  // namespace
