// The S-175 container ship of hulls/s175 against VERES 4.02.3's strip theory
// (STF, Salvesen, Tuck & Faltinsen 1970) on the same digitised sections and
// loading: heave and pitch RAO amplitudes at all five speeds (Fn 0 to 0.248)
// and seven headings (tests/data/ships/s175_veres_strip_theory_rao.csv, whose
// header names the run and the repository it comes from). Code to code: both
// are STF strip theory with close-fit sections, so what differs is the
// section discretisation (VERES re-interpolates each section to 40 points),
// the strips (40 here, VERES's 24 sections) and the two programs' own
// choices at low encounter frequency. Roll, sway and yaw are not compared:
// VERES's run has bilge keels and two passive anti-roll tanks, which seastrip
// does not model (the tanks change the roll response itself, not only its
// damping).
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <fmt/format.h>
#include <map>
#include <numbers>
#include <string>
#include <vector>

#include "reference_table.hpp"
#include "seastrip/core/dof.hpp"
#include "seastrip/workflow/run.hpp"

namespace seastrip::workflow {
namespace {

// Bounds, per speed and heading over VERES's 36 frequencies. Both RAOs are
// normalised to 1 in long waves (heave in m/m, pitch as |eta5| / (k zeta_a)),
// so 0.03 is 3% of their long-wave value: what two STF codes on the same
// sections should meet when the hydrostatics they float agree to 0.1-0.4%
// (volume 24006 against ShipX's 24009 m^3, waterplane 3156 against 3151 m^2,
// LCB 0.01 m apart) and the remaining difference is the sections'
// discretisation. Measured (hulls/s175/README.md): heave 0.0008-0.024,
// pitch 0.0018-0.019. The heave peak, sensitive to the damping at resonance
// in beam seas, within 5% of VERES's (measured +1.7 to +2.8% in beam seas,
// -1.8% in head seas at 15 kn, within 0.5% elsewhere).
constexpr double kHeaveBound = 0.03, kPitchBound = 0.03, kPeakRatioBound = 0.05;

struct Difference {
  double heave_rms = 0.0, pitch_rms = 0.0;  // heave [m/m]; pitch as |eta5| / (k zeta_a) [-]
  double heave_peak_ours = 0.0, heave_peak_veres = 0.0;
  int points = 0;
};

TEST(S175Validation, HeaveAndPitchAgreeWithVeresAtEverySpeedAndHeading) {
  const CaseRun run = run_case(std::string(SEASTRIP_SOURCE_DIR) + "/hulls/s175/s175.yaml");
  const CaseFile& c = run.prepared.case_file;
  const test::Table veres = test::read_table("ships/s175_veres_strip_theory_rao.csv");
  const double g = c.environment.g;

  auto index_of = [](const std::vector<double>& values, double v, double tol) {
    for (std::size_t i = 0; i < values.size(); ++i)
      if (std::abs(values[i] - v) <= tol) return i;
    ADD_FAILURE() << "no " << v << " in the case";
    return std::size_t{0};
  };
  std::map<std::pair<std::size_t, std::size_t>, Difference> diff;  // [speed, heading]
  for (std::size_t row = 0; row < veres.rows.size(); ++row) {
    const std::size_t s = index_of(c.analysis.speeds, veres.number(row, "speed_ms"), 1e-3);
    const std::size_t b = index_of(c.analysis.headings_deg, veres.number(row, "beta_180_head_deg"), 1e-9);
    const double omega = veres.number(row, "omega_rad_s");
    const std::size_t w = index_of(c.analysis.omega, omega, 1e-6);
    const Vector6cd& x = run.result.motion[s][b][w];
    const double k = omega * omega / g;
    const double heave = std::abs(x(index(Dof::heave))), pitch = std::abs(x(index(Dof::pitch))) / k;
    Difference& d = diff[{s, b}];
    d.heave_rms += std::pow(heave - veres.number(row, "heave_amp"), 2);
    d.pitch_rms += std::pow(pitch - veres.number(row, "pitch_over_kA"), 2);
    d.heave_peak_ours = std::max(d.heave_peak_ours, heave);
    d.heave_peak_veres = std::max(d.heave_peak_veres, veres.number(row, "heave_amp"));
    ++d.points;
  }
  ASSERT_EQ(diff.size(), c.analysis.speeds.size() * c.analysis.headings_deg.size());
  std::string table = "speed [m/s]  heading [deg]  RMS heave [m/m]  RMS pitch/(k A)  heave peak ours/VERES\n";
  for (auto& [key, d] : diff) {
    EXPECT_EQ(d.points, 36);
    d.heave_rms = std::sqrt(d.heave_rms / d.points);
    d.pitch_rms = std::sqrt(d.pitch_rms / d.points);
    table += fmt::format("{:11.3f}  {:13.0f}  {:15.4f}  {:15.4f}  {:.3f} / {:.3f}\n", c.analysis.speeds[key.first],
                         c.analysis.headings_deg[key.second], d.heave_rms, d.pitch_rms, d.heave_peak_ours,
                         d.heave_peak_veres);
  }
  std::cout << table;
  for (const auto& [key, d] : diff) {
    const std::string where = fmt::format("U = {} m/s, heading {} deg", c.analysis.speeds[key.first],
                                          c.analysis.headings_deg[key.second]);
    EXPECT_LT(d.heave_rms, kHeaveBound) << where;
    EXPECT_LT(d.pitch_rms, kPitchBound) << where;
    EXPECT_NEAR(d.heave_peak_ours / d.heave_peak_veres, 1.0, kPeakRatioBound) << where;
  }
}

}  // namespace
}  // namespace seastrip::workflow
