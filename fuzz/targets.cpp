#include "targets.hpp"

#include <cmath>
#include <fmt/format.h>

#include "seastrip/core/error.hpp"
#include "seastrip/geometry/hull.hpp"
#include "seastrip/geometry/offsets.hpp"
#include "seastrip/geometry/slicer.hpp"
#include "seastrip/io/contour_file.hpp"
#include "seastrip/io/mesh_files.hpp"
#include "seastrip/io/offset_files.hpp"
#include "seastrip/io/scatter_file.hpp"
#ifndef SEASTRIP_FUZZ_READERS_ONLY
#include "seastrip/workflow/case_file.hpp"
#endif

namespace seastrip::fuzz {
namespace {

void require(bool ok, const std::string& what) {
  if (!ok) throw ContractViolation(what);
}

void require_finite_section(const Section& s, const std::string& where) {
  require(std::isfinite(s.area) && std::isfinite(s.waterline_breadth) && std::isfinite(s.draft),
          fmt::format("{}: a non-finite section (area {}, breadth {}, draft {})", where, s.area, s.waterline_breadth,
                      s.draft));
}

// What a run does with a hull mesh after reading it: repair, float at half
// its depth, slice into strips. Geometry errors are the hull's, reported
// with the file as prepare_case does.
void use_hull(TriangleMesh mesh, const std::string& source) {
  try {
    repair(mesh);
    const Eigen::AlignedBox3d box = mesh.bounding_box();
    LoadingCondition loading;
    loading.draft = 0.5 * box.sizes().z();
    loading.kg = loading.draft;
    const FloatingHull hull = place_in_body_frame(mesh, loading);
    const MeshSlicer slicer(hull.mesh);
    for (const Strip& s : slicer.strips(StripLayout{8, StripSpacing::uniform}))
      require_finite_section(s.section, fmt::format("{}: strip at x = {}", source, s.x));
  } catch (const GeometryError& e) {
    throw InputError(source, "", e.what());
  }
}

void run(std::string_view target, const std::string& bytes, const std::string& source) {
  if (target == "case_yaml") {
#ifndef SEASTRIP_FUZZ_READERS_ONLY
    workflow::parse_case(bytes, source);
#endif
  } else if (target == "offsets_seastrip" || target == "offsets_pdstrip") {
    const OffsetTable table = target == "offsets_seastrip" ? io::parse_seastrip_offsets(bytes, source)
                                                           : io::parse_pdstrip_offsets(bytes, source).table;
    TriangleMesh mesh;
    try {
      mesh = loft(table);
    } catch (const GeometryError& e) {
      throw InputError(source, "", e.what());
    }
    use_hull(std::move(mesh), source);
  } else if (target.substr(0, 5) == "mesh_") {
    std::string extension = ".";
    extension.append(target.substr(5));
    use_hull(io::parse_mesh(bytes, extension, source), source);
  } else if (target == "contour") {
    require_finite_section(io::parse_contour(bytes, source), source);
  } else if (target == "scatter") {
    const ScatterDiagram sc = io::parse_scatter(bytes, source);
    require(sc.probability.allFinite(), source + ": non-finite probabilities");
  } else {
    throw std::invalid_argument(fmt::format("no fuzz target '{}'", target));
  }
}

}  // namespace

const std::vector<std::string>& target_names() {
  static const std::vector<std::string> names{"case_yaml", "offsets_seastrip", "offsets_pdstrip", "mesh_stl", "mesh_obj",
                                              "mesh_ply",  "mesh_gdf",         "mesh_dat",        "contour",  "scatter"};
  return names;
}

std::string run_target(std::string_view target, const std::string& bytes, const std::string& source) {
  try {
    run(target, bytes, source);
    return "";
  } catch (const InputError& e) {
    const std::string what = e.what();
    require(e.source() == source && what.rfind(source + ":", 0) == 0,
            fmt::format("an input error that does not name the input '{}': {}", source, what));
    require(!e.message().empty(), "an input error without a message");
    return what;
  } catch (const ContractViolation&) {
    throw;
  } catch (const std::exception& e) {
    throw ContractViolation(fmt::format("not an input error naming the file: {}", e.what()));
  }
}

}  // namespace seastrip::fuzz
