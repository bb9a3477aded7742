// seastrip response CASE --hs H --tp T: short-term statistics in an irregular sea.
#include <cmath>
#include <fmt/format.h>
#include <memory>
#include <numbers>
#include <optional>

#include "commands.hpp"
#include "seastrip/core/dof.hpp"
#include "seastrip/core/error.hpp"
#include "seastrip/workflow/prepared_case.hpp"
#include "seastrip/presentation/json.hpp"
#include "seastrip/presentation/text_table.hpp"
#include "seastrip/motion/response.hpp"
#include "seastrip/section/section_model.hpp"

namespace seastrip::cli {

void add_response_command(CLI::App& app) {
  struct Options {
    std::string case_path;
    SpectrumOptions sea;
    double spreading = 0.0;  // 0: long-crested
    double duration = 3.0 * 3600.0;
    OutputOptions output;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("response", "Short-term statistics of the motions in an irregular sea");
  cmd->add_option("case", opt->case_path, "Case file (YAML)")->required();
  add_spectrum_options(*cmd, opt->sea, true);
  cmd->add_option("--spreading", opt->spreading,
                  "cos^2s spreading exponent s over the case's headings (default: long-crested)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--duration", opt->duration, "Duration for the most probable maximum [s]")
      ->check(CLI::PositiveNumber)
      ->default_str("10800");
  add_output_options(*cmd, opt->output);

  cmd->callback([opt] {
    const CaseRun case_run = run_case(opt->case_path);
    const workflow::PreparedCase& pc = case_run.prepared;
    const SeakeepingInput& input = case_run.input;
    const SeakeepingResult& run = case_run.result;
    SeaState sea;
    sea.spectrum = make_spectrum(opt->sea);
    if (opt->spreading > 0.0) sea.spreading = opt->spreading;
    sea.duration = opt->duration;
    // With viscous roll damping the RAOs are solved again with the damping
    // linearised for this sea (stochastic, RMS roll velocity).
    const LinearisedShortTermResponse lin = short_term_response_linearised(input, run, sea);
    const ShortTermResponse& r = lin.response;
    warn(pc.warnings);
    warn(run.warnings);
    warn(r.warnings);
    const auto& c = pc.case_file;
    const double deg = 180.0 / std::numbers::pi;
    // Deck wetness at the points above the calm waterline (z > 0 in the body
    // frame): the point's height is its freeboard f, and green water comes
    // aboard when the relative motion s = z_P - zeta falls below -f.
    auto deck_wetness = [&](std::size_t p, const ResponseValue& s) -> std::optional<Exceedance> {
      const double freeboard = input.points[p].z();
      if (!(freeboard > 0.0)) return std::nullopt;
      return amplitude_exceedance(freeboard, s.statistics);
    };
    // Below it (z < 0: a point of the bottom, e.g. the forefoot), its emergence
    // and Ochi's slamming, with the threshold velocity for the hull's waterline length.
    const double slam_velocity = ochi_threshold_velocity(waterline_length(input.strips), input.environment.g);
    auto emergence = [&](std::size_t p, const ResponseValue& s) -> std::optional<Exceedance> {
      const double depth = -input.points[p].z();
      if (!(depth > 0.0)) return std::nullopt;
      return amplitude_exceedance(depth, s.statistics);
    };
    auto slam = [&](std::size_t p, const ResponseValue& s) -> std::optional<Exceedance> {
      const double depth = -input.points[p].z();
      if (!(depth > 0.0)) return std::nullopt;
      return slamming(depth, slam_velocity, s.statistics);
    };

    if (opt->output.format == Format::json) {
      nlohmann::json j{{"name", c.name},
                       {"omega", c.analysis.omega},
                       {"speeds", c.analysis.speeds},
                       {"headings_deg", c.analysis.headings_deg},
                       {"spectrum", spectrum_json(sea.spectrum)},
                       {"spreading", opt->spreading > 0.0 ? nlohmann::json(opt->spreading) : nlohmann::json(nullptr)},
                       {"duration", opt->duration},
                       {"wave_significant_height_on_grid", r.wave_significant_height_on_grid}};
      nlohmann::json dofs = nlohmann::json::array();
      for (auto n : kDofNames) dofs.push_back(std::string(n));
      j["dofs"] = dofs;
      auto field = [&](auto get) { return presentation::nested_json<3>(r.motions, get); };
      j["significant_amplitude"] = field([](const ResponseValue& v) { return v.statistics.significant_amplitude; });
      j["rms"] = field([](const ResponseValue& v) { return v.statistics.rms; });
      j["zero_crossing_period"] = field([](const ResponseValue& v) { return v.statistics.zero_crossing_period; });
      j["most_probable_maximum"] = field([](const ResponseValue& v) { return v.most_probable_maximum; });
      nlohmann::json points = nlohmann::json::array();
      for (std::size_t p = 0; p < c.points.size(); ++p) {
        // [speed][heading] of this point (the leaf picks it from the per-heading points).
        auto axes = [&](auto member, auto get) {
          return presentation::nested_json<2>(r.points, [&](const std::vector<PointStatistics>& at) {
            const AxisValues& v = at[p].*member;
            return nlohmann::json{get(v[0]), get(v[1]), get(v[2])};
          });
        };
        auto sig = [](const ResponseValue& v) { return v.statistics.significant_amplitude; };
        auto mpm = [](const ResponseValue& v) { return v.most_probable_maximum; };
        auto relative = [&](auto get) {
          return presentation::nested_json<2>(r.points,
                                    [&](const std::vector<PointStatistics>& at) { return get(at[p].relative_motion); });
        };
        auto exceedance = [&](auto of, auto member) {
          return relative([&](const ResponseValue& v) {
            const auto d = of(p, v);
            return d ? nlohmann::json((*d).*member) : nlohmann::json(nullptr);
          });
        };
        points.push_back({{"name", c.points[p].name},
                          {"significant_relative_motion", relative(sig)},
                          {"most_probable_maximum_relative_motion", relative(mpm)},
                          {"deck_wetness_probability", exceedance(deck_wetness, &Exceedance::probability)},
                          {"deck_wettings_per_hour", exceedance(deck_wetness, &Exceedance::per_hour)},
                          {"emergence_probability", exceedance(emergence, &Exceedance::probability)},
                          {"slamming_probability", exceedance(slam, &Exceedance::probability)},
                          {"slams_per_hour", exceedance(slam, &Exceedance::per_hour)},
                          {"significant_motion", axes(&PointStatistics::motion, sig)},
                          {"significant_velocity", axes(&PointStatistics::velocity, sig)},
                          {"significant_acceleration", axes(&PointStatistics::acceleration, sig)},
                          {"significant_felt_acceleration", axes(&PointStatistics::felt_acceleration, sig)},
                          {"most_probable_maximum_felt_acceleration", axes(&PointStatistics::felt_acceleration, mpm)}});
      }
      j["points"] = points;
      j["slamming_threshold_velocity"] = slam_velocity;
      if (!lin.roll.empty()) {  // [speed][heading]: the stochastic linearisation of the viscous roll damping
        j["roll_linearisation"] = presentation::nested_json<2>(lin.roll, presentation::roll_linearisation_json);
      }
      j["warnings"] = r.warnings;
      emit(opt->output, to_text(j));
      return;
    }

    std::string out = fmt::format(
        "{}: short-term response, {}, {}; most probable maxima in {:g} h\n"
        "(the frequency grid holds Hs {:.3g} m of the spectrum)\n",
        c.name, spectrum_label(sea.spectrum),
        opt->spreading > 0.0 ? fmt::format("short-crested cos^2s, s = {:g}", opt->spreading) : "long-crested",
        opt->duration / 3600.0, r.wave_significant_height_on_grid);
    for (std::size_t s = 0; s < c.analysis.speeds.size(); ++s)
      for (std::size_t b = 0; b < c.analysis.headings_deg.size(); ++b) {
        out += fmt::format("\nspeed {:g} m/s, heading {:g} deg\n", c.analysis.speeds[s], c.analysis.headings_deg[b]);
        if (!lin.roll.empty()) {
          const RollLinearisation& l = lin.roll[s][b];
          out += fmt::format("viscous roll damping linearised for this sea: damping ratio {:.4f} at omega_n {:.4f} "
                             "rad/s (RMS roll velocity {:.3g} deg/s), {} iterations, {}\n",
                             l.damping_ratio, l.frequency, l.roll_velocity_rms * deg, l.iterations,
                             l.converged ? "converged" : "NOT converged");
        }
        presentation::TextTable t({"motion", "significant amplitude", "rms", "Tz [s]", "most probable max", "unit"});
        for (int d = 0; d < 6; ++d) {
          const ResponseValue& v = r.motions[s][b][static_cast<std::size_t>(d)];
          const double k = is_rotation(d) ? deg : 1.0;
          if (v.statistics.rms < 1e-9) {  // a motion this heading cannot excite: rounding noise
            t.add_row({std::string(kDofNames[d]), "0", "0", "-", "0", is_rotation(d) ? "deg" : "m"});
            continue;
          }
          t.add_row({std::string(kDofNames[d]), fmt::format("{:.4g}", v.statistics.significant_amplitude * k),
                     fmt::format("{:.4g}", v.statistics.rms * k),
                     v.statistics.rms > 1e-12 ? fmt::format("{:.2f}", v.statistics.zero_crossing_period) : "-",
                     fmt::format("{:.4g}", v.most_probable_maximum * k), is_rotation(d) ? "deg" : "m"});
        }
        for (std::size_t p = 0; p < c.points.size(); ++p) {
          const PointStatistics& ps = r.points[s][b][p];
          const char* axis[3] = {"x", "y", "z"};
          for (int k = 0; k < 3; ++k) {
            const ResponseValue& v = ps.felt_acceleration[static_cast<std::size_t>(k)];
            if (v.statistics.rms < 1e-9) {
              t.add_row({fmt::format("{}: felt a_{}", c.points[p].name, axis[k]), "0", "0", "-", "0", "m/s2"});
              continue;
            }
            t.add_row({fmt::format("{}: felt a_{}", c.points[p].name, axis[k]),
                       fmt::format("{:.4g}", v.statistics.significant_amplitude), fmt::format("{:.4g}", v.statistics.rms),
                       v.statistics.rms > 1e-12 ? fmt::format("{:.2f}", v.statistics.zero_crossing_period) : "-",
                       fmt::format("{:.4g}", v.most_probable_maximum), "m/s2"});
          }
        }
        out += t.str();
        if (!c.points.empty()) {
          presentation::TextTable w({"point", "z [m]", "relative motion signif. [m]", "Tz [s]", "most probable max [m]",
                           "P(deck wet)", "wet per hour", "P(emerge)", "P(slam)", "slams per hour"});
          auto cell = [](const std::optional<Exceedance>& e, bool per_hour) {
            return e ? fmt::format("{:.3g}", per_hour ? e->per_hour : e->probability) : std::string("-");
          };
          for (std::size_t p = 0; p < c.points.size(); ++p) {
            const ResponseValue& v = r.points[s][b][p].relative_motion;
            const auto wet = deck_wetness(p, v), out_of_water = emergence(p, v), slams = slam(p, v);
            w.add_row({c.points[p].name, fmt::format("{:.3g}", input.points[p].z()),
                       fmt::format("{:.4g}", v.statistics.significant_amplitude),
                       v.statistics.rms > 1e-12 ? fmt::format("{:.2f}", v.statistics.zero_crossing_period) : "-",
                       fmt::format("{:.4g}", v.most_probable_maximum), cell(wet, false), cell(wet, true),
                       cell(out_of_water, false), cell(slams, false), cell(slams, true)});
          }
          out += fmt::format(
              "relative vertical motion to the incident wave (no swell-up); per oscillation: deck wetness at points above "
              "the waterline, emergence and slamming (Ochi 1964, threshold {:.3g} m/s) at points below it\n",
              slam_velocity) +
                 w.str();
        }
      }
    emit(opt->output, out);
  });
}

}  // namespace seastrip::cli
