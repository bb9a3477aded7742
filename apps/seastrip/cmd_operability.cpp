// seastrip operability CASE [--scatter FILE]: the case's criteria checked over a
// wave scatter diagram, per speed and heading: the limiting Hs against Tp, the
// percentage of time operable, and the cargo design accelerations in the worst
// operable sea state.
#include <cmath>
#include <fmt/format.h>
#include <memory>
#include <numbers>

#include "commands.hpp"
#include "seastrip/core/error.hpp"
#include "seastrip/io/staged_files.hpp"
#include "seastrip/workflow/case_file.hpp"
#include "seastrip/presentation/report.hpp"
#include "seastrip/io/scatter_file.hpp"
#include "seastrip/presentation/svg.hpp"
#include "seastrip/presentation/text_table.hpp"
#include "seastrip/operability/operability.hpp"

namespace seastrip::cli {
namespace {

constexpr double deg = 180.0 / std::numbers::pi;

// Limiting Hs for a table cell: '>H' when above the scatter's largest Hs.
std::string hs_cell(double hs, double hs_max) {
  if (!(hs <= hs_max)) return fmt::format(">{:g}", hs_max);
  return fmt::format("{:.2f}", hs);
}

nlohmann::json number_or_null(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

}  // namespace

void add_operability_command(CLI::App& app) {
  struct Options {
    std::string case_path, scatter, plot;
    std::string plot_quantity = "percentage";
    OutputOptions output;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "operability", "Operability over a wave scatter diagram: limiting Hs vs Tp and % of time operable per heading");
  cmd->add_option("case", opt->case_path, "Case file (YAML) with an 'operability:' block")->required();
  cmd->add_option("--scatter", opt->scatter,
                  "Scatter diagram (CSV: first row Tp or Tz [s] after a label Hs\\Tp or Hs\\Tz, first column Hs [m]); default: operability.scatter of the case");
  cmd->add_option("--plot", opt->plot, "Draw a polar plot per heading into this SVG");
  cmd->add_option("--plot-quantity", opt->plot_quantity,
                  "percentage (of time operable) | limiting-hs (overall, one curve per Tp)")
      ->check(CLI::IsMember({"percentage", "limiting-hs"}))
      ->default_str("percentage");
  add_output_options(*cmd, opt->output);

  cmd->callback([opt] {
    // Everything that can be wrong with the input is checked before the run.
    const workflow::CaseFile probe = workflow::read_case_file(opt->case_path);
    if (!probe.operability)
      throw InputError(opt->case_path, "operability",
                       "missing: give an 'operability:' block with 'criteria' (and 'scatter' or --scatter)");
    const std::filesystem::path scatter_path =
        opt->scatter.empty() ? probe.operability->scatter : std::filesystem::path(opt->scatter);
    if (scatter_path.empty())
      throw InputError("command line", "--scatter",
                       "no scatter diagram: give --scatter FILE or operability.scatter in the case");
    const ScatterDiagram scatter = io::read_scatter_file(scatter_path);

    const CaseRun case_run = run_case(opt->case_path);
    const auto& c = case_run.prepared.case_file;
    const OperabilityOptions& options = c.operability->options;
    // Viscous roll damping depends on the sea state: each sea state is then run with
    // the damping linearised for it (its RMS roll velocity); otherwise one run per Tp, scaled.
    const bool viscous = case_run.input.roll_damping.viscous != ViscousRollDamping::none;
    const CaseOperability evaluated = evaluate_case_operability(case_run.input, case_run.result, scatter, options);
    const OperabilityResult& op = evaluated.result;
    const auto& cargo = evaluated.cargo;
    warn(case_run.prepared.warnings);
    warn(case_run.result.warnings);
    warn(op.warnings);

    const double hs_max = scatter.hs.back();
    // A diagram in zero-crossing periods is labelled in them; its sea states are
    // run at Tp = Tz / (Tz/Tp of the case's spectrum).
    const bool in_tz = !op.tz.empty();
    const double tz_over_tp = in_tz ? op.tz[0] / op.tp[0] : 0.0;  // the ratio the evaluation used
    auto period_label = [&](std::size_t j) {
      return in_tz ? fmt::format("Tz {:g}", op.tz[j]) : fmt::format("Tp {:g}", op.tp[j]);
    };
    const std::string sea_text = presentation::operability_sea_text(options, viscous);

    if (!opt->plot.empty())
      io::write_file_atomically(
          opt->plot, presentation::polar_plot_svg(presentation::operability_polar_plot(
                         op, scatter,
                         opt->plot_quantity == "percentage" ? presentation::OperabilityPlot::percentage
                                                            : presentation::OperabilityPlot::limiting_hs,
                         c.name)));

    if (opt->output.format == Format::json) {
      nlohmann::json criteria = nlohmann::json::array();
      for (const auto& k : options.criteria)
        criteria.push_back({{"name", k.name},
                            {"quantity", presentation::criterion_quantity_name(k.quantity)},
                            {"statistic", presentation::criterion_statistic_name(k.statistic)},
                            {"dof", k.dof},
                            {"point", k.point},
                            {"axis", k.axis},
                            {"limit", k.limit}});
      nlohmann::json cases = nlohmann::json::array();
      for (std::size_t k = 0; k < op.cases.size(); ++k) {
        const HeadingOperability& h = op.cases[k];
        nlohmann::json lim = nlohmann::json::array();
        for (const auto& per_c : h.limiting_hs) {
          nlohmann::json row = nlohmann::json::array();
          for (double v : per_c) row.push_back(number_or_null(v));
          lim.push_back(row);
        }
        nlohmann::json overall = nlohmann::json::array();
        for (double v : h.overall_limiting_hs) overall.push_back(number_or_null(v));
        nlohmann::json operable = nlohmann::json::array();
        for (Eigen::Index i = 0; i < h.operable.rows(); ++i) {
          nlohmann::json row = nlohmann::json::array();
          for (Eigen::Index j = 0; j < h.operable.cols(); ++j) row.push_back(static_cast<bool>(h.operable(i, j)));
          operable.push_back(row);
        }
        nlohmann::json design = nlohmann::json::array();
        for (const auto& d : cargo[k])
          design.push_back({{"point", c.points[d.point].name},
                            {"longitudinal", d.longitudinal},
                            {"transverse", d.transverse},
                            {"vertical_down", d.vertical_down},
                            {"vertical_up", d.vertical_up},
                            {"hs", d.hs},
                            {"tp", d.tp}});
        cases.push_back({{"speed", h.speed},
                         {"heading_deg", h.heading * deg},
                         {"percentage_operable", h.percentage_operable},
                         {"limiting_hs", lim},
                         {"overall_limiting_hs", overall},
                         {"governing", h.governing},
                         {"operable", operable},
                         {"cargo_design_accelerations", design}});
      }
      nlohmann::json j{{"name", c.name},
                       {"scatter", scatter_path.string()},
                       {"hs", op.hs},
                       {"tp", op.tp},
                       {"tz", in_tz ? nlohmann::json(op.tz) : nlohmann::json(nullptr)},
                       {"tz_over_tp", in_tz ? nlohmann::json(tz_over_tp) : nlohmann::json(nullptr)},
                       {"spectrum", options.spectrum == SpectrumShape::pierson_moskowitz ? "pm"
                                    : options.spectrum == SpectrumShape::torsethaugen ? "torsethaugen"
                                                                                        : "jonswap"},
                       {"gamma", options.gamma},
                       {"spreading", options.spreading ? nlohmann::json(*options.spreading) : nlohmann::json(nullptr)},
                       {"duration", options.duration},
                       {"linear", op.linear},
                       {"criteria", criteria},
                       {"cases", cases},
                       {"warnings", op.warnings}};
      emit(opt->output, to_text(j));
      return;
    }

    std::string out = fmt::format("{}: operability over {} ({} Hs x {} {}), {}\n", c.name, scatter_path.string(),
                                  op.hs.size(), op.tp.size(), in_tz ? "Tz" : "Tp", sea_text);
    if (in_tz)
      out += fmt::format("the diagram's zero-crossing periods are run as Tp = Tz / {:.4f} (Tz/Tp of the spectrum)\n",
                         tz_over_tp);
    out += "criteria (each must hold; the relative motion is to the incident wave only):\n";
    for (std::size_t k = 0; k < options.criteria.size(); ++k) {
      const auto& cr = options.criteria[k];
      out += fmt::format("  C{} {}\n", k + 1, presentation::criterion_text(cr));
    }
    out += "\npercentage of time operable\n" + presentation::operability_table(op).str();

    std::vector<std::string> header{"speed", "heading"};
    for (std::size_t j = 0; j < op.tp.size(); ++j) header.push_back(period_label(j));
    presentation::TextTable overall(header);
    for (const auto& h : op.cases) {
      std::vector<std::string> row{fmt::format("{:g}", h.speed), fmt::format("{:g}", h.heading * deg)};
      for (std::size_t j = 0; j < op.tp.size(); ++j) {
        const int g = h.governing[j];
        row.push_back(hs_cell(h.overall_limiting_hs[j], hs_max) + (g >= 0 && h.overall_limiting_hs[j] <= hs_max ? fmt::format(" C{}", g + 1) : ""));
      }
      overall.add_row(row);
    }
    out += fmt::format("\nlimiting Hs [m] against {} [s], all criteria (Cn: the criterion that limits; >{:g}: none "
                       "within the scatter's Hs)\n",
                       in_tz ? "Tz" : "Tp", hs_max) +
           overall.str();
    for (std::size_t k = 0; k < options.criteria.size(); ++k) {
      presentation::TextTable t(header);
      for (const auto& h : op.cases) {
        std::vector<std::string> row{fmt::format("{:g}", h.speed), fmt::format("{:g}", h.heading * deg)};
        for (double v : h.limiting_hs[k]) row.push_back(hs_cell(v, hs_max));
        t.add_row(row);
      }
      out += fmt::format("\nlimiting Hs [m], C{} {}\n", k + 1, options.criteria[k].name) + t.str();
    }
    if (!c.points.empty()) {
      out += "\ncargo design accelerations [m/s2]: most probable maxima in the sea state's duration of the felt "
             "accelerations\n(ship axes, gravity component of roll and pitch included; vertical with g), worst "
             "operable sea state per heading\n(DNV-ST-N001 (2016) / GL Noble Denton 0030/ND: design accelerations "
             "from a motion response analysis)\n";
      presentation::TextTable t({"speed", "heading", "point", "longitudinal", "transverse", "vertical down", "vertical up",
                       "at Hs [m]", "Tp [s]"});
      for (std::size_t k = 0; k < op.cases.size(); ++k) {
        const HeadingOperability& h = op.cases[k];
        if (cargo[k].empty()) {
          t.add_row({fmt::format("{:g}", h.speed), fmt::format("{:g}", h.heading * deg), "-", "no operable sea state",
                     "", "", "", "", ""});
          continue;
        }
        for (const auto& d : cargo[k])
          t.add_row({fmt::format("{:g}", h.speed), fmt::format("{:g}", h.heading * deg), c.points[d.point].name,
                     fmt::format("{:.3f}", d.longitudinal), fmt::format("{:.3f}", d.transverse),
                     fmt::format("{:.3f}", d.vertical_down), fmt::format("{:.3f}", d.vertical_up),
                     fmt::format("{:g}", d.hs), fmt::format("{:g}", d.tp)});
      }
      out += t.str();
    }
    emit(opt->output, out);
  });
}

}  // namespace seastrip::cli
