// seastrip operability CASE [--scatter FILE]: the case's criteria checked over a
// wave scatter diagram, per speed and heading: the limiting Hs against Tp, the
// percentage of time operable, and the cargo design accelerations in the worst
// operable sea state.
#include <memory>
#include <utility>

#include "commands.hpp"
#include "seastrip/io/staged_files.hpp"
#include "seastrip/presentation/operability.hpp"
#include "seastrip/presentation/svg.hpp"
#include "seastrip/workflow/operability.hpp"

namespace seastrip::cli {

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
    check_outputs(opt->output, {opt->plot});
    workflow::OperabilityJob job = workflow::operability_job(workflow::read_case_file(opt->case_path), opt->scatter);
    const CaseRun run = run_case(opt->case_path);
    const workflow::CaseOperabilityResult result = workflow::evaluate_operability(run, std::move(job));
    warn(result.warnings);
    if (!opt->plot.empty())
      io::write_file_atomically(
          opt->plot, presentation::polar_plot_svg(presentation::operability_polar_plot(
                         result.evaluated.result, result.job.scatter,
                         opt->plot_quantity == "percentage" ? presentation::OperabilityPlot::percentage
                                                            : presentation::OperabilityPlot::limiting_hs,
                         run.prepared.case_file.name)));
    emit(opt->output, opt->output.format == Format::json ? to_text(presentation::operability_json(run, result))
                                                         : presentation::operability_text(run, result));
  });
}

}  // namespace seastrip::cli
