#pragma once
// One-sided wave spectra S(omega) [m^2 s/rad] in wave frequency omega [rad/s],
// and cos^2s directional spreading. Every spectrum here has
//   m0 = int_0^inf S(omega) d omega = Hs^2 / 16            (Hs = 4 sqrt(m0)).
// Each spectrum is a small value type with an inline operator()(omega); the
// variant WaveSpectrum and evaluate() give one dispatch per array, not per point.

#include <Eigen/Core>
#include <cmath>
#include <variant>

namespace seastrip {

// Pierson-Moskowitz in the (Hs, Tp) form of DNV-RP-C205 (2010) eq. 3.5.5.1:
//   S_PM(omega) = 5/16 Hs^2 omega_p^4 omega^-5 exp(-5/4 (omega/omega_p)^-4),
// omega_p = 2 pi / Tp. Its peak is at omega_p exactly.
struct PiersonMoskowitz {
  double hs;  // significant wave height Hs [m]
  double tp;  // peak period Tp [s]

  PiersonMoskowitz(double hs_, double tp_);
  double peak_frequency() const noexcept;  // omega_p [rad/s]
  inline double operator()(double omega) const noexcept;
};

// JONSWAP, DNV-RP-C205 eq. 3.5.5.3:
//   S_J(omega) = A_gamma S_PM(omega) gamma^exp(-(omega - omega_p)^2 / (2 sigma^2 omega_p^2)),
// sigma = sigma_a for omega <= omega_p, sigma_b above. DNV's A_gamma = 1 - 0.287 ln(gamma)
// is a fit, good to about 1%; here A_gamma is computed once per object by adaptive
// Gauss-Kronrod quadrature (Boost.Math) so that m0 = Hs^2/16 to quadrature accuracy
// (relative 1e-12). A_gamma depends on gamma and sigma only (the integral is
// dimensionless in omega / omega_p). Peak at omega_p exactly (both factors are stationary there).
class Jonswap {
 public:
  Jonswap(double hs, double tp, double gamma = 3.3, double sigma_a = 0.07, double sigma_b = 0.09);

  double hs() const noexcept { return pm_.hs; }
  double tp() const noexcept { return pm_.tp; }
  double gamma() const noexcept { return gamma_; }
  double sigma_a() const noexcept { return sigma_a_; }
  double sigma_b() const noexcept { return sigma_b_; }
  double peak_frequency() const noexcept { return pm_.peak_frequency(); }
  // A_gamma as computed by quadrature.
  double normalisation() const noexcept { return normalisation_; }
  // DNV-RP-C205's approximation 1 - 0.287 ln(gamma), for comparison only.
  static double approximate_normalisation(double gamma) noexcept;

  inline double operator()(double omega) const noexcept;

 private:
  PiersonMoskowitz pm_;
  double gamma_;
  double sigma_a_;
  double sigma_b_;
  double normalisation_;
};

// Bretschneider / ITTC two-parameter spectrum (15th ITTC 1978):
//   S(omega) = A omega^-5 exp(-B omega^-4),  A = 173 Hs^2 / T1^4, B = 691 / T1^4.
// It is the Pierson-Moskowitz shape with Tp as the free period; ITTC's 173 and 691
// are rounded, so here A and B follow from the exact period ratios of that shape,
// m_n = Hs^2/16 (5/4)^(n/4) Gamma(1 - n/4) omega_p^n:
//   T1 = 2 pi m0/m1 = Tp / ((5/4)^(1/4) Gamma(3/4))   ~ 0.772 Tp,
//   Tz = 2 pi sqrt(m0/m2) = Tp / ((5/4)^(1/4) pi^(1/4)) ~ 0.710 Tp,
// which keeps m0 = Hs^2/16 exact (with 173 and 691 it is off by 0.1%).
struct Bretschneider {
  PiersonMoskowitz shape;

  static Bretschneider from_t1(double hs, double t1);  // mean period T1 [s]
  static Bretschneider from_tz(double hs, double tz);  // zero-crossing period Tz [s]
  static Bretschneider from_tp(double hs, double tp);
  double hs() const noexcept { return shape.hs; }
  double tp() const noexcept { return shape.tp; }
  double t1() const noexcept;
  double tz() const noexcept;
  double operator()(double omega) const noexcept { return shape(omega); }

  static double t1_over_tp() noexcept;
  static double tz_over_tp() noexcept;
};

// Ochi-Hubble six-parameter spectrum (Ochi & Hubble 1976, "Six-parameter wave
// spectra", Proc. 15th Coastal Eng. Conf., eq. 7), swell (j = 1) plus wind sea (j = 2):
//   S(omega) = 1/4 sum_j [((4 lambda_j + 1)/4) omega_mj^4]^lambda_j / Gamma(lambda_j)
//              Hs_j^2 omega^-(4 lambda_j + 1) exp(-((4 lambda_j + 1)/4) (omega_mj/omega)^4).
// Each component has m0 = Hs_j^2/16 exactly and its peak at omega_mj; the sea state's
// Hs = sqrt(Hs_1^2 + Hs_2^2). lambda_j = 1 is the Pierson-Moskowitz shape; larger
// lambda is narrower (swell).
struct OchiHubbleComponent {
  double hs;      // Hs_j [m]
  double tp;      // modal period 2 pi / omega_mj [s]
  double lambda;  // shape parameter lambda_j [-], > 0
};

class OchiHubble {
 public:
  OchiHubble(OchiHubbleComponent swell, OchiHubbleComponent wind_sea);

  const OchiHubbleComponent& swell() const noexcept { return parts_[0].parameters; }
  const OchiHubbleComponent& wind_sea() const noexcept { return parts_[1].parameters; }
  double hs() const noexcept;

  inline double operator()(double omega) const noexcept;

 private:
  struct Part {
    OchiHubbleComponent parameters;
    double log_scale;  // ln of 1/4 [c]^lambda / Gamma(lambda) Hs^2, c = (4 lambda + 1)/4 omega_m^4
    double c;          // (4 lambda + 1)/4 omega_m^4
    double exponent;   // 4 lambda + 1
  };
  static Part make_part(const OchiHubbleComponent& p);
  static inline double evaluate(const Part& part, double omega) noexcept;
  Part parts_[2];
};

using WaveSpectrum = std::variant<PiersonMoskowitz, Jonswap, Bretschneider, OchiHubble>;

// S(omega) on an array of wave frequencies: one std::visit, then an inlined loop.
Eigen::ArrayXd evaluate(const WaveSpectrum& spectrum, const Eigen::ArrayXd& omega);
// The sea state's Hs (the spectrum's parameter, not a quadrature).
double significant_wave_height(const WaveSpectrum& spectrum);

// cos^2s spreading about a mean direction theta_m (Longuet-Higgins, Cartwright &
// Smith 1963, eq. 37):
//   D(theta) = C(s) cos^2s((theta - theta_m)/2),  C(s) = Gamma(s + 1) / (2 sqrt(pi) Gamma(s + 1/2)),
// for theta - theta_m in [-pi, pi], so that int_{-pi}^{pi} D = 1. (C(s) equals
// 2^(2s-1) Gamma(s+1)^2 / (pi Gamma(2s+1)) by Legendre's duplication formula; the ratio
// form is evaluated with boost::math::tgamma_ratio so that s of thousands does not overflow.)
struct CosineSpreading {
  double s;               // spreading exponent s [-], > 0; s -> infinity is long-crested
  double mean_direction;  // theta_m [rad], a direction of wave travel (DESIGN.md beta)

  CosineSpreading(double s_, double mean_direction_);
  double normalisation() const noexcept;  // C(s)
  double operator()(double theta) const noexcept;
};

// Discrete directions for a short-crested sea: headings [rad] and weights summing to 1.
struct DirectionalWeights {
  Eigen::ArrayXd headings;
  Eigen::ArrayXd weights;
  double captured = 1.0;  // int of D over the bins before renormalisation (1 if the bins cover the circle)
};

// Long-crested: one direction, weight 1.
DirectionalWeights long_crested(double heading);

// Headings must be strictly increasing and span less than 2 pi + the last spacing.
// Each heading owns the bin between the midpoints to its neighbours (the end bins are
// symmetric about their heading); its weight is the integral of D over that bin by
// adaptive Gauss-Kronrod quadrature, not D at the heading times the bin width, so that
// the weights stay right however narrow D is (as s -> infinity the bin holding the mean
// direction gets weight 1). The weights are then divided by their sum ('captured'),
// putting spreading energy outside the bins back in proportion.
DirectionalWeights direction_weights(const CosineSpreading& spreading, const Eigen::ArrayXd& headings);

// ---- inline definitions -------------------------------------------------------------

inline double PiersonMoskowitz::operator()(double omega) const noexcept {
  if (!(omega > 0.0)) return 0.0;
  const double wp = peak_frequency();
  const double r = wp / omega;
  const double r4 = (r * r) * (r * r);
  // 5/16 Hs^2 wp^4 omega^-5 = 5/16 Hs^2 r^4 / omega; exp underflows to 0 for omega -> 0.
  return 0.3125 * hs * hs * r4 / omega * std::exp(-1.25 * r4);
}

inline double Jonswap::operator()(double omega) const noexcept {
  const double wp = pm_.peak_frequency();
  const double sigma = omega <= wp ? sigma_a_ : sigma_b_;
  const double d = (omega - wp) / (sigma * wp);
  return normalisation_ * pm_(omega) * std::pow(gamma_, std::exp(-0.5 * d * d));
}

inline double OchiHubble::evaluate(const Part& part, double omega) noexcept {
  if (!(omega > 0.0) || part.parameters.hs == 0.0) return 0.0;
  const double w4 = (omega * omega) * (omega * omega);
  // In logs: omega^-(4 lambda + 1) overflows long before exp(-c/omega^4) underflows.
  return std::exp(part.log_scale - part.exponent * std::log(omega) - part.c / w4);
}

inline double OchiHubble::operator()(double omega) const noexcept {
  return evaluate(parts_[0], omega) + evaluate(parts_[1], omega);
}

}  // namespace seastrip
