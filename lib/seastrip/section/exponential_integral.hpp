#pragma once
// Complex exponential integral E1(z) = int_z^inf e^{-t}/t dt (Abramowitz & Stegun
// 5.1.1), principal branch: cut along the negative real axis, |arg z| < pi.
//
// Why it is hand-written: Boost.Math has expint(n, x) and expint(x) (= Ei) for real
// arguments only; the free-surface Green function (green_function.hpp) needs E1 at
// z = K((z_p + z_q) + i (y_p - y_q)), i.e. in the left half plane, right up to the
// negative real axis, and inside the hot loop of the close-fit solver.

#include <complex>
#include <span>

namespace seastrip {

// E1(z) to near double precision (relative error below ~5e-14 over the tested
// region |z| <= 60, see tests/section/test_exponential_integral.cpp).
// On the negative real axis (Im z == +0.0) the value is the limit from above,
// E1(-x + i0) = -Ei(x) - i pi; with Im z == -0.0 the limit from below,
// -Ei(x) + i pi (the sign of zero decides, as std::log does). z = 0 gives +inf.
std::complex<double> exponential_integral_e1(std::complex<double> z);

// e^z E1(z), the combination the Green function uses; finite and slowly varying
// for large |z| where e^z and E1(z) separately over/underflow.
std::complex<double> scaled_exponential_integral_e1(std::complex<double> z);

// e^z E1(z), e^z and ln z from one evaluation: what the Green function needs per
// panel end (green_function.cpp), without computing the logarithm and the
// exponential twice.
struct ExponentialIntegralParts {
  std::complex<double> scaled;  // e^z E1(z)
  std::complex<double> exp_z;   // e^z
  std::complex<double> log_z;   // ln z, principal branch
};
ExponentialIntegralParts exponential_integral_parts(std::complex<double> z);
// The same with e^z supplied by the caller (the Green function gets it as a
// product of per-point factors, without a complex exp per pair).
ExponentialIntegralParts exponential_integral_parts(std::complex<double> z, std::complex<double> exp_z);

// H(z) = e^z E1(z) + i pi sgn(Im z) e^z for Re z <= 0, z != 0: the continuation of
// e^z E1(z) across the cut, regular on the left half plane but for a logarithm at
// z = 0 (green_function.hpp). In the series region it is
//   H(z) = -e^z (gamma + ln(-z) + sum_{n>=1} (-z)^n / (n n!))
// (ln z - i pi sgn(Im z) = ln(-z) there), so given e^z and ln(-z) -- the close-fit
// solver has ln(-z) = ln K + ln(-w) with ln(-w) of the frequency-independent
// geometry -- it needs neither a logarithm nor an exponential of its own. The sign
// of a zero Im z is taken as +.
std::complex<double> continued_scaled_exponential_integral_e1(std::complex<double> z, std::complex<double> exp_z,
                                                              std::complex<double> log_minus_z);

// The same for many points at once (h[i] for z[i], exp_z[i], log_minus_z[i]; all
// spans of one length): the points are sorted by the work they need, and for
// |z| <= 12 in the series region the power series of points of about the same
// degree run interleaved, which hides the latency of its serial recurrence;
// elsewhere on Re z <= 0 with 4.5 <= |z| < 4096, where the point function needs a
// long series or the continued fraction, Taylor expansions on tiles in ln(-z)
// (exponential_integral.cpp). Equal to the point function to 3e-14 of the size of
// H's terms (test_exponential_integral.cpp). Give it many points per call (the
// close-fit solver gives it thousands): the sort pays for itself over a batch.
// phi[i] = h[i] + log_minus_z[i] as well, the Green function's Phi (green_function.hpp),
// written where h[i] is (one pass over the arrays fewer for the caller).
void continued_scaled_exponential_integral_e1(std::span<const std::complex<double>> z,
                                              std::span<const std::complex<double>> exp_z,
                                              std::span<const std::complex<double>> log_minus_z,
                                              std::span<std::complex<double>> h, std::span<std::complex<double>> phi);

}  // namespace seastrip
