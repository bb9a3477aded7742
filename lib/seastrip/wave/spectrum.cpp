#include "seastrip/wave/spectrum.hpp"

#include <boost/math/quadrature/gauss_kronrod.hpp>
#include <boost/math/special_functions/gamma.hpp>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>
#include <type_traits>

#include "seastrip/core/error.hpp"

namespace seastrip {
namespace {

constexpr double kPi = std::numbers::pi;

void require_positive(double value, const char* what) {
  if (!(value > 0.0) || !std::isfinite(value)) {
    throw Error(std::string(what) + " must be positive and finite, got " + std::to_string(value));
  }
}

// Adaptive Gauss-Kronrod (61 points) to relative 1e-12; Boost maps infinite limits.
template <class F>
double integrate(F f, double a, double b, unsigned max_depth = 15) {
  return boost::math::quadrature::gauss_kronrod<double, 61>::integrate(f, a, b, max_depth, 1e-12);
}

}  // namespace

PiersonMoskowitz::PiersonMoskowitz(double hs_, double tp_) : hs(hs_), tp(tp_) {
  if (!(hs >= 0.0) || !std::isfinite(hs)) throw Error("Hs must be non-negative and finite");
  require_positive(tp, "Tp");
}

double PiersonMoskowitz::peak_frequency() const noexcept { return 2.0 * kPi / tp; }

Jonswap::Jonswap(double hs, double tp, double gamma, double sigma_a, double sigma_b)
    : pm_(hs, tp), gamma_(gamma), sigma_a_(sigma_a), sigma_b_(sigma_b), normalisation_(1.0) {
  if (!(gamma >= 1.0) || !std::isfinite(gamma)) throw Error("JONSWAP gamma must be >= 1");
  require_positive(sigma_a, "JONSWAP sigma_a");
  require_positive(sigma_b, "JONSWAP sigma_b");
  // In x = omega / omega_p the unnormalised spectrum over Hs^2 / omega_p... is
  //   g(x) = 5/16 x^-5 exp(-5/4 x^-4) gamma^exp(-(x-1)^2 / (2 sigma^2)),
  // and m0 = Hs^2 int g dx, so A_gamma = 1 / (16 int g dx). Split at x = 1 where
  // sigma jumps (the integrand's second derivative does), so each piece is smooth.
  const double log_gamma = std::log(gamma);
  auto g = [log_gamma](double x, double sigma) {
    if (!(x > 0.0)) return 0.0;
    const double x4 = (x * x) * (x * x);
    const double d = (x - 1.0) / sigma;
    return 0.3125 * std::exp(-1.25 / x4 - 5.0 * std::log(x) + log_gamma * std::exp(-0.5 * d * d));
  };
  const double below = integrate([&](double x) { return g(x, sigma_a); }, 0.0, 1.0);
  const double above = integrate([&](double x) { return g(x, sigma_b); }, 1.0,
                                 std::numeric_limits<double>::infinity());
  normalisation_ = 1.0 / (16.0 * (below + above));
}

double Jonswap::approximate_normalisation(double gamma) noexcept { return 1.0 - 0.287 * std::log(gamma); }

double Bretschneider::t1_over_tp() noexcept {
  return 1.0 / (std::pow(1.25, 0.25) * std::tgamma(0.75));
}

double Bretschneider::tz_over_tp() noexcept {
  return 1.0 / (std::pow(1.25, 0.25) * std::pow(kPi, 0.25));
}

Bretschneider Bretschneider::from_tp(double hs, double tp) { return Bretschneider{PiersonMoskowitz(hs, tp)}; }

Bretschneider Bretschneider::from_t1(double hs, double t1) {
  require_positive(t1, "T1");
  return from_tp(hs, t1 / t1_over_tp());
}

Bretschneider Bretschneider::from_tz(double hs, double tz) {
  require_positive(tz, "Tz");
  return from_tp(hs, tz / tz_over_tp());
}

double Bretschneider::t1() const noexcept { return shape.tp * t1_over_tp(); }
double Bretschneider::tz() const noexcept { return shape.tp * tz_over_tp(); }

OchiHubble::Part OchiHubble::make_part(const OchiHubbleComponent& p) {
  if (!(p.hs >= 0.0) || !std::isfinite(p.hs)) throw Error("Ochi-Hubble Hs must be non-negative and finite");
  require_positive(p.tp, "Ochi-Hubble modal period");
  require_positive(p.lambda, "Ochi-Hubble lambda");
  const double wm = 2.0 * kPi / p.tp;
  const double exponent = 4.0 * p.lambda + 1.0;
  const double c = 0.25 * exponent * (wm * wm) * (wm * wm);
  const double log_scale = p.hs > 0.0 ? std::log(0.25 * p.hs * p.hs) + p.lambda * std::log(c) -
                                            boost::math::lgamma(p.lambda)
                                      : -std::numeric_limits<double>::infinity();
  return Part{p, log_scale, c, exponent};
}

OchiHubble::OchiHubble(OchiHubbleComponent swell, OchiHubbleComponent wind_sea)
    : parts_{make_part(swell), make_part(wind_sea)} {}

double OchiHubble::hs() const noexcept {
  const double a = parts_[0].parameters.hs;
  const double b = parts_[1].parameters.hs;
  return std::sqrt(a * a + b * b);
}

Eigen::ArrayXd evaluate(const WaveSpectrum& spectrum, const Eigen::ArrayXd& omega) {
  return std::visit(
      [&omega](const auto& s) {
        Eigen::ArrayXd out(omega.size());
        for (Eigen::Index i = 0; i < omega.size(); ++i) out[i] = s(omega[i]);
        return out;
      },
      spectrum);
}

double significant_wave_height(const WaveSpectrum& spectrum) {
  return std::visit([](const auto& s) -> double {
    if constexpr (std::is_same_v<std::decay_t<decltype(s)>, PiersonMoskowitz>) {
      return s.hs;
    } else {
      return s.hs();
    }
  }, spectrum);
}

// ---- spreading ----------------------------------------------------------------------

namespace {

// theta wrapped to [-pi, pi].
double wrap(double theta) {
  return std::remainder(theta, 2.0 * kPi);
}

// cos^2s(phi/2) as exp(s ln(1 - sin^2(phi/2))): near the peak cos(phi/2) is 1 - O(phi^2)
// and its rounding error (1e-16), raised to the power 2s, would be noise of 2s 1e-16
// relative, enough to stall the adaptive quadrature for s of thousands; sin(phi/2) is
// accurate to its last bit there. Wrapping keeps phi in [-pi, pi].
double spreading_shape(double s, double phi) {
  const double h = std::sin(0.5 * wrap(phi));
  return std::exp(s * std::log1p(-h * h));
}

}  // namespace

CosineSpreading::CosineSpreading(double s_, double mean_direction_) : s(s_), mean_direction(mean_direction_) {
  require_positive(s, "spreading exponent s");
}

double CosineSpreading::normalisation() const noexcept {
  return boost::math::tgamma_ratio(s + 1.0, s + 0.5) / (2.0 * std::sqrt(kPi));
}

double CosineSpreading::operator()(double theta) const noexcept {
  return normalisation() * spreading_shape(s, theta - mean_direction);
}

DirectionalWeights long_crested(double heading) {
  DirectionalWeights w;
  w.headings = Eigen::ArrayXd::Constant(1, heading);
  w.weights = Eigen::ArrayXd::Ones(1);
  w.captured = 1.0;
  return w;
}

DirectionalWeights direction_weights(const CosineSpreading& spreading, const Eigen::ArrayXd& headings) {
  const Eigen::Index n = headings.size();
  if (n == 0) throw Error("direction_weights: no headings");
  if (n == 1) return long_crested(headings[0]);
  for (Eigen::Index i = 1; i < n; ++i) {
    if (!(headings[i] > headings[i - 1])) throw Error("direction_weights: headings must increase strictly");
  }
  const double span = headings[n - 1] - headings[0];
  const double first_half = 0.5 * (headings[1] - headings[0]);
  const double last_half = 0.5 * (headings[n - 1] - headings[n - 2]);
  if (span + first_half + last_half > 2.0 * kPi * (1.0 + 1e-12)) {
    throw Error("direction_weights: the direction bins overlap (headings span more than 2 pi)");
  }
  // D is 2 pi periodic with its maximum at theta_m; splitting a bin at theta_m (or
  // its periodic image) leaves monotone pieces that the adaptive quadrature resolves
  // even for large s, where D is a spike of width ~ 2/sqrt(s).
  const double normal = spreading.normalisation();
  auto density = [&](double theta) {
    return normal * spreading_shape(spreading.s, theta - spreading.mean_direction);
  };
  auto bin_integral = [&](double a, double b) {
    // Image of theta_m nearest the bin's middle.
    const double m = 0.5 * (a + b);
    const double peak = m + wrap(spreading.mean_direction - m);
    if (peak > a && peak < b) return integrate(density, a, peak) + integrate(density, peak, b);
    // Outside the bin D is monotone, largest at the end nearer the mean. Boost's error
    // test is relative, so a bin where D is ~1e-200 would be subdivided to the full depth
    // for nothing: one 61-point rule is enough when the bin cannot hold 1e-15 of the total.
    const double bound = std::max(density(a), density(b)) * (b - a);
    return integrate(density, a, b, bound < 1e-15 ? 0U : 15U);
  };

  DirectionalWeights w;
  w.headings = headings;
  w.weights.resize(n);
  // Summed in the loop rather than with weights.sum(): GCC 12 -Wnull-dereference
  // misreads Eigen's reduction on a freshly resized array.
  double captured = 0.0;
  for (Eigen::Index i = 0; i < n; ++i) {
    const double lo = i == 0 ? headings[0] - first_half : 0.5 * (headings[i - 1] + headings[i]);
    const double hi = i == n - 1 ? headings[n - 1] + last_half : 0.5 * (headings[i] + headings[i + 1]);
    w.weights[i] = bin_integral(lo, hi);
    captured += w.weights[i];
  }
  w.captured = captured;
  if (!(w.captured > 0.0)) throw Error("direction_weights: the spreading puts no energy in these headings");
  w.weights /= w.captured;
  return w;
}

}  // namespace seastrip
