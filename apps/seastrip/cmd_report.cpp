// seastrip report CASE -o report.html [--hs H --tp T]: the case run through
// strip theory, then one self-contained HTML page of its results (issue 7 §2).
// The physics runs here; presentation::report_html only formats what it is given.
#include <filesystem>
#include <fmt/format.h>
#include <memory>

#include "commands.hpp"
#include "seastrip/core/error.hpp"
#include "seastrip/geometry/slicer.hpp"
#include "seastrip/io/staged_files.hpp"
#include "seastrip/workflow/barge.hpp"
#include "seastrip/presentation/report.hpp"
#include "seastrip/presentation/response.hpp"
#include "seastrip/io/scatter_file.hpp"

namespace seastrip::cli {

void add_report_command(CLI::App& app) {
  struct Options {
    std::string case_path, output;
    SpectrumOptions sea;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("report", "One self-contained HTML page of a case's results (inline SVG plots)");
  cmd->add_option("case", opt->case_path, "Case file (YAML)")->required();
  cmd->add_option("-o,--output", opt->output, "The HTML file to write (atomically)")->required();
  add_spectrum_options(*cmd, opt->sea, false);  // a sea state for the response spectra (optional)
  cmd->callback([opt] {
    if ((opt->sea.hs > 0.0) != (opt->sea.tp > 0.0))
      throw InputError("command line", opt->sea.hs > 0.0 ? "--tp" : "--hs", "the response spectra need both --hs and --tp");
    // A path that cannot be written fails before the run, not after it.
    const std::filesystem::path parent = std::filesystem::absolute(opt->output).parent_path();
    if (!std::filesystem::is_directory(parent))
      throw InputError(opt->output, "", fmt::format("directory {} does not exist", parent.string()));
    const CaseRun run = run_case(opt->case_path);
    presentation::ReportInput in{run.prepared, run.input, run.result};
    in.generator = "seastrip 0.1.0";
    const MeshSlicer slicer(run.prepared.floating.mesh);
    for (const Strip& s : run.prepared.strips) in.body_plan.push_back({s.x, slicer.cut_loops(s.x)});
    in.profile = presentation::hull_profile(run.prepared.floating.mesh);
    in.warnings = run.prepared.warnings;
    in.warnings.insert(in.warnings.end(), run.result.warnings.begin(), run.result.warnings.end());
    // A box hull gets the closed forms beside the strip engine, with the
    // defaults of `seastrip barge CASE --compare` so the numbers are the same.
    try {
      const workflow::CaseBox box = workflow::box_of_case(run.prepared);
      workflow::BargeComparisonInput ci;
      ci.particulars = box.particulars;
      ci.environment = box.environment;
      in.barge = workflow::compare_barge_with_strips(ci);
      for (const auto& m : in.barge->methods)
        for (const auto& w : m.warnings) in.warnings.push_back("barge comparison, " + m.name + ": " + w);
    } catch (const InputError& e) {
      in.barge_note = fmt::format("Not applicable: {}", e.what());
    }
    // The case's operability block, as `seastrip operability CASE` evaluates it.
    if (const auto& ob = run.prepared.case_file.operability; ob && !ob->scatter.empty()) {
      in.scatter = io::read_scatter_file(ob->scatter);
      in.operability = evaluate_case_operability(run.input, run.result, *in.scatter, ob->options);
      in.operability_label = fmt::format(
          "Over {} ({} Hs x {} {}), {}.", ob->scatter.filename().string(), in.scatter->hs.size(),
          in.operability->result.tp.size(), in.scatter->tz.empty() ? "Tp" : "Tz",
          presentation::operability_sea_text(ob->options, run.input.roll_damping.viscous != ViscousRollDamping::none));
      in.warnings.insert(in.warnings.end(), in.operability->result.warnings.begin(),
                         in.operability->result.warnings.end());
    }
    if (opt->sea.hs > 0.0) {
      in.spectrum = make_spectrum(opt->sea);
      in.spectrum_label = presentation::spectrum_label(*in.spectrum);
    }
    warn(in.warnings);
    io::write_file_atomically(opt->output, presentation::report_html(in));
  });
}

}  // namespace seastrip::cli
