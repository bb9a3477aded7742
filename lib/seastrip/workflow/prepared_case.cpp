#include "seastrip/workflow/prepared_case.hpp"

#include <algorithm>
#include <fmt/format.h>
#include <fmt/ranges.h>
#include <numbers>

#include "seastrip/core/error.hpp"
#include "seastrip/io/mesh_files.hpp"
#include "seastrip/io/offset_files.hpp"
#include "seastrip/io/text_input.hpp"

namespace seastrip::workflow {

LoadedHull load_hull(const HullSource& source) {
  LoadedHull h;
  if (!source.mesh.empty()) {
    h.source = source.mesh.string();
    h.mesh = io::read_mesh(source.mesh, source.scale);
  } else {
    h.source = source.offsets.string();
    const std::string text = io::read_text_file(source.offsets, "offset");
    OffsetTable table = source.offsets_format == OffsetFormat::pdstrip
                            ? io::parse_pdstrip_offsets(text, h.source, source.scale).table
                            : io::parse_seastrip_offsets(text, h.source, source.scale);
    try {
      h.mesh = loft(table);
    } catch (const GeometryError& e) {
      throw InputError(h.source, "", e.what());
    }
  }
  try {
    h.report = repair(h.mesh);
  } catch (const GeometryError& e) {
    throw InputError(h.source, "", e.what());
  }
  return h;
}

PreparedCase prepare_case(const CaseFile& case_file) {
  PreparedCase pc;
  pc.case_file = case_file;
  pc.hull = load_hull(case_file.hull);
  const std::string where = case_file.path.string();
  try {
    pc.floating = place_in_body_frame(pc.hull.mesh, case_file.loading, case_file.hull.origin_x);
  } catch (const GeometryError& e) {
    throw InputError(where, "loading", e.what());
  }
  const double tolerance = 1e-6 * std::max(1.0, pc.floating.length_overall);
  const auto holes = openings_below_waterline(pc.floating, pc.hull.report.open_boundaries, tolerance);
  if (!holes.empty())
    throw InputError(pc.hull.source, "",
                     fmt::format("the hull is open below the waterline: {}{}", holes.front(),
                                 holes.size() > 1 ? fmt::format(" (and {} more openings)", holes.size() - 1) : ""));
  if (pc.hull.report.closed_gaps > 0)
    pc.warnings.push_back(fmt::format("{}: closed {} small gap{} in the mesh", pc.hull.source, pc.hull.report.closed_gaps,
                                      pc.hull.report.closed_gaps == 1 ? "" : "s"));
  if (const MeshReport& report = pc.hull.report; report.non_manifold_edges > 0) {
    const Eigen::Vector3d& e = report.non_manifold_example;
    const Eigen::AlignedBox3d& box = report.non_manifold_extent;
    pc.warnings.push_back(fmt::format(
        "{}: {} non-manifold edge{} (shared by more than two triangles), the lowest at x = {:.4g}, y = {:.4g}, "
        "z = {:.4g} m of the hull file{}",
        pc.hull.source, report.non_manifold_edges, report.non_manifold_edges == 1 ? "" : "s", e.x(), e.y(), e.z(),
        report.non_manifold_edges == 1
            ? ""
            : fmt::format(", all within x = {:.4g} to {:.4g}, z = {:.4g} to {:.4g} m", box.min().x(), box.max().x(),
                          box.min().z(), box.max().z())));
  }
  for (const auto& w : pc.floating.warnings) pc.warnings.push_back(fmt::format("{}: {}", where, w));
  try {
    const MeshSlicer slicer(pc.floating.mesh);
    pc.strips = slicer.strips(case_file.analysis.strips);
    // KB and KG above the datum of the draft (loading.datum), so GM = KB + BM - KG holds for either.
    pc.from_mesh = evaluate_hydrostatics(integrate_wetted_mesh(pc.floating.mesh), case_file.loading,
                                         pc.floating.z_datum, case_file.environment);
    pc.from_strips = evaluate_hydrostatics(integrate_strips(pc.strips), case_file.loading, pc.floating.z_datum,
                                           case_file.environment);
  } catch (const GeometryError& e) {
    throw InputError(where, "", e.what());
  }
  for (const auto& w : pc.from_mesh.warnings) pc.warnings.push_back(w);
  std::vector<std::string> several;
  for (std::size_t i = 0; i < pc.strips.size(); ++i)
    if (pc.strips[i].section.multiple_contours()) several.push_back(std::to_string(i + 1));
  if (!several.empty())
    pc.warnings.push_back(fmt::format("{} strip{} ({}) have several separate wetted contours (twin hulls, appendages "
                                      "or submerged parts)",
                                      several.size(), several.size() == 1 ? "" : "s", fmt::join(several, ", ")));
  return pc;
}

SeakeepingInput seakeeping_input(const PreparedCase& pc) {
  const CaseFile& c = pc.case_file;
  SeakeepingInput in;
  in.strips = pc.strips;
  in.hydrostatics = pc.from_mesh;
  in.gyration = c.loading.gyration;
  in.environment = c.environment;
  in.omega = c.analysis.omega;
  for (double d : c.analysis.headings_deg) in.headings.push_back(d * std::numbers::pi / 180.0);
  in.speeds = c.analysis.speeds;
  in.roll_damping = c.analysis.roll_damping;
  in.roll_damping.bilge_keels = c.appendages.bilge_keels;
  for (const auto& p : c.points) in.points.push_back(p.position);
  in.strip_theory = c.analysis.numerics.strip_theory;
  return in;
}

}  // namespace seastrip::workflow
