// seastrip coefficients CASE / seastrip rao CASE: strip theory over a case's
// frequencies, headings and speeds.
#include <memory>

#include "commands.hpp"
#include "seastrip/io/staged_files.hpp"
#include "seastrip/presentation/case_text.hpp"
#include "seastrip/presentation/json.hpp"

namespace seastrip::cli {

void add_rao_command(CLI::App& app) {
  struct Options {
    std::string case_path;
    std::string plot;
    OutputOptions output;
  };
  {
    auto opt = std::make_shared<Options>();
    CLI::App* cmd = app.add_subcommand("rao", "Response amplitude operators of a case by strip theory");
    cmd->add_option("case", opt->case_path, "Case file (YAML)")->required();
    cmd->add_option("--plot", opt->plot, "Draw RAO amplitude and phase per motion and heading into this SVG");
    add_output_options(*cmd, opt->output, true);
    cmd->callback([opt] {
      check_outputs(opt->output, {opt->plot});
      const CaseRun r = run_case(opt->case_path);
      warn(r.prepared.warnings);
      warn(r.result.warnings);
      if (!opt->plot.empty()) io::write_file_atomically(opt->plot, presentation::rao_svg(r));
      switch (opt->output.format) {
        case Format::json:
          warn(r.drift.warnings);  // the mean forces' own, shown where they are written
          emit(opt->output, to_text(presentation::rao_json(r)));
          break;
        case Format::csv: emit(opt->output, presentation::rao_csv(r)); break;
        case Format::text: emit(opt->output, presentation::rao_text(r)); break;
      }
    });
  }
  {
    auto opt = std::make_shared<Options>();
    CLI::App* cmd = app.add_subcommand("coefficients", "Added mass, damping and wave excitation of a case");
    cmd->add_option("case", opt->case_path, "Case file (YAML)")->required();
    add_output_options(*cmd, opt->output);
    cmd->callback([opt] {
      check_outputs(opt->output);
      const CaseRun r = run_case(opt->case_path);
      warn(r.prepared.warnings);
      warn(r.result.warnings);
      emit(opt->output, opt->output.format == Format::json ? to_text(presentation::coefficients_json(r.prepared, r.result))
                                                           : presentation::coefficients_text(r));
    });
  }
}

}  // namespace seastrip::cli
