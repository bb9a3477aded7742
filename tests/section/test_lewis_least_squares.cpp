// The Ursell-Tasai least squares (lewis.cpp) against the solution before it
// was built column by column: a change in how the fit is computed must not
// change what it computes beyond round-off.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <tuple>
#include <vector>

#include "reference_table.hpp"
#include "seastrip/section/lewis.hpp"

namespace seastrip {
namespace {

// tests/data/lewis_ursell_tasai_regression_computed.csv: 88 form-frequency
// pairs from seastrip 54a4b81 (its header). Each value is compared relative
// to the largest of that quantity over the form's frequencies, floored at 1e-3
// of its natural unit (rho M_s^n for a_ij and b_ij / omega, M_s^0 or M_s for
// the wave ratios, rho g M_s^n for the forces; the floor the truncation test
// uses, lewis.hpp), so that a quantity identically zero by symmetry (a
// semicircle's roll) is judged against the size it would have, not against its
// own round-off. The stopping point (multipoles, converged) must be the same.
TEST(UrsellTasaiLeastSquares, ColumnByColumnQrMatchesTheWholeBasisQr) {
  const test::Table t = test::read_table("lewis_ursell_tasai_regression_computed.csv");
  const Environment env;
  const LewisSectionModel model;
  struct Quantity {
    std::string column;
    int length_power;  // natural unit rho^r g^s M_s^n: n
    bool per_omega;    // a damping coefficient, compared as b / omega
    bool force;        // per unit wave amplitude: times rho g
    bool dimensionless_wave;  // far-field ratio: no rho
  };
  const std::vector<Quantity> quantities = {
      {"a22", 2, false, false, false}, {"b22", 2, true, false, false}, {"a33", 2, false, false, false},
      {"b33", 2, true, false, false},  {"a44", 4, false, false, false}, {"b44", 4, true, false, false},
      {"a24", 3, false, false, false}, {"b24", 3, true, false, false}, {"a42", 3, false, false, false},
      {"b42", 3, true, false, false},  {"sway_wave_ratio", 0, false, false, true},
      {"heave_wave_ratio", 0, false, false, true}, {"roll_wave_ratio", 1, false, false, true},
      {"fd2_re", 1, false, true, false}, {"fd2_im", 1, false, true, false}, {"fd3_re", 1, false, true, false},
      {"fd3_im", 1, false, true, false}, {"fd4_re", 2, false, true, false}, {"fd4_im", 2, false, true, false}};

  // Rows grouped by form; computed values per row.
  using FormKey = std::tuple<double, double, double>;
  std::map<FormKey, std::vector<std::size_t>> forms;
  std::vector<std::map<std::string, double>> computed(t.rows.size());
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    const double B = t.number(i, "B"), T = t.number(i, "T"), sigma = t.number(i, "sigma");
    const double omega = t.number(i, "omega");
    forms[{B, T, sigma}].push_back(i);
    const LewisForm form = fit_lewis_form(B, T, sigma);
    const LewisRadiation r = solve_ursell_tasai(form, omega, env);
    SCOPED_TRACE(testing::Message() << "B " << B << " T " << T << " sigma " << sigma << " omega " << omega);
    EXPECT_EQ(r.multipoles, static_cast<int>(t.number(i, "multipoles")));
    EXPECT_EQ(r.converged, t.number(i, "converged") != 0.0);
    const SectionCoefficients& c = r.coefficients;
    const SectionWaveForce w = model.solve(form, omega, env)->wave_force(2.0);
    computed[i] = {{"a22", c.a22}, {"b22", c.b22}, {"a33", c.a33}, {"b33", c.b33}, {"a44", c.a44},
                   {"b44", c.b44}, {"a24", c.a24}, {"b24", c.b24}, {"a42", r.a42}, {"b42", r.b42},
                   {"sway_wave_ratio", r.sway_wave_ratio}, {"heave_wave_ratio", r.heave_wave_ratio},
                   {"roll_wave_ratio", r.roll_wave_ratio},
                   {"fd2_re", w.diffraction[section_mode::sway].real()},
                   {"fd2_im", w.diffraction[section_mode::sway].imag()},
                   {"fd3_re", w.diffraction[section_mode::heave].real()},
                   {"fd3_im", w.diffraction[section_mode::heave].imag()},
                   {"fd4_re", w.diffraction[section_mode::roll].real()},
                   {"fd4_im", w.diffraction[section_mode::roll].imag()}};
  }
  double worst = 0.0;
  for (const auto& [key, rows] : forms) {
    const double Ms = fit_lewis_form(std::get<0>(key), std::get<1>(key), std::get<2>(key)).scale;
    for (const Quantity& q : quantities) {
      auto value = [&](std::size_t i, double v) { return q.per_omega ? v / t.number(i, "omega") : v; };
      const double unit = (q.dimensionless_wave ? 1.0 : env.rho) * (q.force ? env.g : 1.0) *
                          std::pow(Ms, q.length_power);
      double largest = 0.0;
      for (std::size_t i : rows) largest = std::max(largest, std::abs(value(i, t.number(i, q.column))));
      const double scale = std::max(largest, 1e-3 * unit);
      for (std::size_t i : rows) {
        const double error = std::abs(value(i, computed[i][q.column]) - value(i, t.number(i, q.column))) / scale;
        worst = std::max(worst, error);
        EXPECT_LE(error, 1e-9) << q.column << " at B " << std::get<0>(key) << " T " << std::get<1>(key)
                               << " sigma " << std::get<2>(key) << " omega " << t.number(i, "omega");
      }
    }
  }
  EXPECT_EQ(t.rows.size(), 88u);
  RecordProperty("worst_relative_error", (testing::Message() << worst).GetString());
}

}  // namespace
}  // namespace seastrip
