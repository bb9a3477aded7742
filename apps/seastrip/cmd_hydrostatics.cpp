// seastrip hydrostatics CASE / seastrip sections CASE: the geometry of a case.
#include <memory>

#include "commands.hpp"
#include "seastrip/workflow/prepared_case.hpp"
#include "seastrip/presentation/json.hpp"
#include "seastrip/presentation/case_text.hpp"
#include "seastrip/presentation/svg.hpp"
#include "seastrip/presentation/text_table.hpp"
#include "seastrip/io/staged_files.hpp"

namespace seastrip::cli {

void add_hydrostatics_command(CLI::App& app) {
  struct Options {
    std::string case_path;
    OutputOptions output;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("hydrostatics", "Hydrostatics of a case, from the mesh and from the strips");
  cmd->add_option("case", opt->case_path, "Case file (YAML)")->required();
  add_output_options(*cmd, opt->output);
  cmd->callback([opt] {
    check_outputs(opt->output);
    const workflow::PreparedCase pc = workflow::prepare_case(workflow::read_case_file(opt->case_path));
    warn(pc.warnings);
    emit(opt->output, opt->output.format == Format::json ? to_text(presentation::hydrostatics_json(pc)) : presentation::hydrostatics_text(pc));
  });
}

void add_sections_command(CLI::App& app) {
  struct Options {
    std::string case_path;
    std::string plot;
    OutputOptions output;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("sections", "The strips a case is sliced into, and its body plan");
  cmd->add_option("case", opt->case_path, "Case file (YAML)")->required();
  cmd->add_option("--plot", opt->plot, "Draw the body plan into this SVG file");
  add_output_options(*cmd, opt->output, true);
  cmd->callback([opt] {
    check_outputs(opt->output, {opt->plot});
    const workflow::PreparedCase pc = workflow::prepare_case(workflow::read_case_file(opt->case_path));
    warn(pc.warnings);
    if (!opt->plot.empty()) {
      const MeshSlicer slicer(pc.floating.mesh);
      std::vector<presentation::BodyPlanStation> stations;
      for (const Strip& s : pc.strips) stations.push_back({s.x, slicer.cut_loops(s.x)});
      io::write_file_atomically(opt->plot, presentation::body_plan_svg(stations, pc.case_file.name + ": body plan"));
    }
    switch (opt->output.format) {
      case Format::json: emit(opt->output, to_text(presentation::sections_json(pc))); break;
      case Format::csv: emit(opt->output, presentation::sections_csv(pc)); break;
      case Format::text: emit(opt->output, presentation::sections_text(pc)); break;
    }
  });
}

}  // namespace seastrip::cli
