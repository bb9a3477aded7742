// seastrip hydrostatics CASE / seastrip sections CASE: the geometry of a case.
#include <cmath>
#include <fmt/format.h>
#include <memory>
#include <numbers>

#include "commands.hpp"
#include "seastrip/workflow/prepared_case.hpp"
#include "seastrip/presentation/json.hpp"
#include "seastrip/presentation/report.hpp"
#include "seastrip/presentation/svg.hpp"
#include "seastrip/presentation/text_table.hpp"
#include "seastrip/io/staged_files.hpp"

namespace seastrip::cli {
namespace {

// Prints -0 as 0.
double clean(double v, double negligible) { return std::abs(v) <= negligible ? 0.0 : v; }

std::string hydrostatics_text(const workflow::PreparedCase& pc) {
  const Hydrostatics& m = pc.from_mesh;
  std::string out = fmt::format(
      "{}: hydrostatics at draft {:.4g} m, trim {:.3g} deg\n"
      "hull {} ({} triangles, {}), {:.4g} x {:.4g} x {:.4g} m overall\n\n",
      pc.case_file.name, pc.case_file.loading.draft, pc.case_file.loading.trim * 180.0 / std::numbers::pi, pc.hull.source,
      pc.hull.mesh.triangle_count(), pc.hull.report.closed() ? "closed" : "open above the waterline",
      pc.floating.length_overall, pc.floating.breadth_overall, pc.floating.depth);
  const double length_scale = presentation::negligible_length(pc), stiffness_scale = presentation::negligible_stiffness(pc);
  const presentation::TextTable t = presentation::hydrostatics_table(pc);
  out += t.str();
  out += fmt::format("\nG at x = {:.4g}, y = {:.4g}, z = {:.4g} m (body frame: origin on the waterline at mid-length)\n",
                     clean(m.centre_of_gravity.x(), length_scale), m.centre_of_gravity.y(), m.centre_of_gravity.z());
  out += "\nhydrostatic stiffness about G (mesh), N/m, N/rad, N m/rad:\n";
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j < 6; ++j) out += fmt::format("{:>13.5e}", clean(m.stiffness(i, j), stiffness_scale));
    out += '\n';
  }
  return out;
}

std::string sections_text(const workflow::PreparedCase& pc) {
  presentation::TextTable t({"strip", "x [m]", "dx [m]", "B [m]", "T [m]", "A [m2]", "sigma", "B/T", "contours", "symmetric"});
  int i = 0;
  for (const Strip& s : pc.strips) {
    const Section& c = s.section;
    t.add_row({std::to_string(++i), fmt::format("{:.4g}", s.x), fmt::format("{:.4g}", s.length),
               fmt::format("{:.4g}", c.waterline_breadth), fmt::format("{:.4g}", c.draft), fmt::format("{:.4g}", c.area),
               fmt::format("{:.4f}", c.area_coefficient),
               c.draft > 0 ? fmt::format("{:.3g}", c.waterline_breadth / c.draft) : "-",
               c.empty() ? "empty" : std::to_string(c.contours.size()), c.symmetric ? "yes" : "no"});
  }
  return fmt::format("{}: {} strips over the immersed length\n\n", pc.case_file.name, pc.strips.size()) + t.str();
}

std::string sections_csv(const workflow::PreparedCase& pc) {
  presentation::TextTable t({"x", "dx", "waterline_breadth", "draft", "area", "area_coefficient", "centroid_y", "centroid_z",
                   "contours", "symmetric"});
  for (const Strip& s : pc.strips) {
    const Section& c = s.section;
    t.add_row({fmt::format("{}", s.x), fmt::format("{}", s.length), fmt::format("{}", c.waterline_breadth),
               fmt::format("{}", c.draft), fmt::format("{}", c.area), fmt::format("{}", c.area_coefficient),
               fmt::format("{}", c.centroid.x()), fmt::format("{}", c.centroid.y()), std::to_string(c.contours.size()),
               c.symmetric ? "1" : "0"});
  }
  return t.csv();
}

}  // namespace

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
    const workflow::PreparedCase pc = workflow::prepare_case(workflow::read_case_file(opt->case_path));
    warn(pc.warnings);
    emit(opt->output, opt->output.format == Format::json ? to_text(presentation::hydrostatics_json(pc)) : hydrostatics_text(pc));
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
      case Format::csv: emit(opt->output, sections_csv(pc)); break;
      case Format::text: emit(opt->output, sections_text(pc)); break;
    }
  });
}

}  // namespace seastrip::cli
