// Close-fit on exact Lewis contours against the Ursell-Tasai multipole solution
// of the same forms (lewis.hpp): two independent methods on one geometry. The
// accuracy target (docs/design.md#accuracy-targets) is 1% over 0.05 <= omega^2 B/(2g) <= 3 for sway, heave and roll;
// the sway-roll coupling and the wave forces are checked the same way.
// Tolerance: 1% of the mode's size max(|a|, |b|/omega) (the scale the multipole
// truncation criterion uses), so that coefficients passing through zero (b22 at
// low frequency, a44 of a nearly circular form) are held to the same absolute
// standard as the rest. 96 close-fit panels on the half (0.1-0.3% discretisation
// error on smooth forms, see the convergence table in the close-fit report);
// Ursell-Tasai converged to ~1e-4.

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <utility>

#include "seastrip/section/close_fit.hpp"
#include "seastrip/section/lewis.hpp"

namespace {

using namespace seastrip;

TEST(CloseFitLewisCrossCheck, AgreesWithUrsellTasai) {
  const Environment env{};
  CloseFitOptions options;
  options.panels = 96;
  const CloseFit cf(options);
  const LewisSectionModel lewis;
  constexpr double pi = 3.14159265358979323846;
  int forms = 0;
  double worst = 0.0;
  for (double b_over_t : {1.0, 2.0, 4.0}) {
    for (double sigma : {0.6, 0.8, 0.95}) {
      const double T = 1.0, B = b_over_t * T;
      const LewisSigmaRange range = lewis_sigma_range(0.5 * b_over_t);
      if (sigma <= range.min || sigma >= range.max) continue;
      const LewisForm form = fit_lewis_form(B, T, sigma);
      ASSERT_FALSE(form.adjusted);
      ++forms;
      const auto panels = cf.prepare(section_from_port_half(form.port_half(1200)));
      for (double nd : {0.05, 0.2, 0.5, 1.0, 1.5, 2.0, 3.0}) {
        const double omega = std::sqrt(nd * 2.0 * env.g / B);
        const SectionCoefficients c = cf.solve(panels, omega, env)->coefficients();
        const SectionCoefficients u = solve_ursell_tasai(form, omega, env).coefficients;
        auto check = [&](const char* mode, double a, double b, double ua, double ub) {
          const double scale = std::max(std::abs(ua), std::abs(ub) / omega);
          const double ea = std::abs(a - ua) / scale, eb = std::abs(b - ub) / omega / scale;
          worst = std::max({worst, ea, eb});
          EXPECT_LT(ea, 0.01) << mode << " a, B/T " << b_over_t << " sigma " << sigma << " nd " << nd << ": " << a << " vs " << ua;
          EXPECT_LT(eb, 0.01) << mode << " b, B/T " << b_over_t << " sigma " << sigma << " nd " << nd << ": " << b << " vs " << ub;
        };
        check("sway", c.a22, c.b22, u.a22, u.b22);
        check("heave", c.a33, c.b33, u.a33, u.b33);
        check("roll", c.a44, c.b44, u.a44, u.b44);
        // Sway-roll coupling on the geometric mean of the two modes' scales.
        const double s22 = std::max(std::abs(u.a22), std::abs(u.b22) / omega);
        const double s44 = std::max(std::abs(u.a44), std::abs(u.b44) / omega);
        const double s24 = std::sqrt(s22 * s44);
        EXPECT_LT(std::abs(c.a24 - u.a24) / s24, 0.01) << "a24 B/T " << b_over_t << " sigma " << sigma << " nd " << nd;
        EXPECT_LT(std::abs(c.b24 - u.b24) / omega / s24, 0.01) << "b24 B/T " << b_over_t << " sigma " << sigma << " nd " << nd;
        // Wave forces (Froude-Krylov + STF diffraction, both methods) in beam and
        // bow-quartering seas, on 1% of the mode's Froude-Krylov size.
        const auto lewis_solution = lewis.solve(form, omega, env);
        const auto close_fit_solution = cf.solve(panels, omega, env);
        // Also at forward speed: radiation at omega_e = omega, the wave at 1.3 omega.
        for (auto [beta, omega_0] : {std::pair{0.5 * pi, omega}, std::pair{2.0 * pi / 3.0, omega}, std::pair{2.0 * pi / 3.0, 1.3 * omega}}) {
          const auto f = close_fit_solution->wave_force_at_speed(beta, omega_0);
          const auto l = lewis_solution->wave_force_at_speed(beta, omega_0);
          for (int j = 0; j < 3; ++j) {
            const double size = std::max(std::abs(l.froude_krylov[j]), std::abs(l.total()[j]));
            EXPECT_LT(std::abs(f.total()[j] - l.total()[j]), 0.01 * size)
                << "force " << j << " beta " << beta << " B/T " << b_over_t << " sigma " << sigma << " nd " << nd;
          }
        }
      }
    }
  }
  EXPECT_GE(forms, 6);
  RecordProperty("worst", std::to_string(worst));
}

}  // namespace
