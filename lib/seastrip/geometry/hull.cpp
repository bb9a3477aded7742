#include "seastrip/geometry/hull.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

#include "seastrip/core/error.hpp"

namespace seastrip {

Eigen::Matrix3d BodyFrame::rotation() const {
  // Right-hand rotation about +y by the trim angle: (x, z) -> (x cos + z sin, -x sin + z cos),
  // which moves the bow (x > 0) down for trim > 0.
  const double c = std::cos(trim), s = std::sin(trim);
  Eigen::Matrix3d r;
  r << c, 0.0, s, 0.0, 1.0, 0.0, -s, 0.0, c;
  return r;
}

Eigen::Vector3d BodyFrame::to_body(const Eigen::Vector3d& p) const {
  const Eigen::Vector3d origin(x_reference, 0.0, z_datum + draft);
  return rotation() * (p - origin);
}

namespace {

// The part of the hull below the hull-frame height z0 (a dome, a bulb, a
// skeg): its depth below z0 and its x-extent, for a warning that says where.
struct PartBelow {
  double depth = 0.0;
  double x_from = 0.0, x_to = 0.0;
};

PartBelow part_below(const TriangleMesh& mesh, double z0, double tolerance) {
  PartBelow part;
  bool any = false;
  for (Eigen::Index i = 0; i < mesh.vertex_count(); ++i) {
    const double z = mesh.vertices(i, 2), x = mesh.vertices(i, 0);
    if (!(z < z0 - tolerance)) continue;
    part.x_from = any ? std::min(part.x_from, x) : x;
    part.x_to = any ? std::max(part.x_to, x) : x;
    part.depth = std::max(part.depth, z0 - z);
    any = true;
  }
  return part;
}

}  // namespace

FloatingHull place_in_body_frame(const TriangleMesh& hull_mesh, const LoadingCondition& loading,
                                 std::optional<double> x_reference) {
  const Eigen::AlignedBox3d box = hull_mesh.bounding_box();
  if (box.isEmpty()) throw GeometryError("the hull mesh is empty");
  const double depth = box.max().z() - box.min().z();
  if (!std::isfinite(loading.draft) || !(loading.draft > 0.0))
    throw GeometryError(fmt::format("draft must be positive, got {} m", loading.draft));
  const bool baseline = loading.datum == DraftDatum::baseline;
  const double z_datum = baseline ? 0.0 : box.min().z();
  // A mesh of the wetted surface only (open at the waterline) has its top at
  // the draft; allow the draft to reach the top within rounding.
  if (z_datum + loading.draft - box.max().z() > depth * 1e-9) {
    if (baseline)
      throw GeometryError(fmt::format("draft {} m above the baseline (z = 0, loading.datum: baseline) is above the top "
                                      "of the hull (z = {} m)",
                                      loading.draft, box.max().z()));
    throw GeometryError(fmt::format("draft {} m is above the top of the hull (its depth is {} m)", loading.draft, depth));
  }
  if (baseline && !(loading.draft > box.min().z()))
    throw GeometryError(fmt::format("draft {} m above the baseline (z = 0, loading.datum: baseline) leaves the hull out "
                                    "of the water: its lowest point is at z = {} m",
                                    loading.draft, box.min().z()));
  if (!std::isfinite(loading.trim) || std::abs(loading.trim) >= 0.5)
    throw GeometryError(fmt::format("trim {} rad is not a small angle", loading.trim));

  FloatingHull hull;
  hull.frame.x_reference = x_reference.value_or(0.5 * (box.min().x() + box.max().x()));
  hull.frame.z_keel = box.min().z();
  hull.frame.z_datum = z_datum;
  hull.frame.draft = loading.draft;
  hull.frame.trim = loading.trim;
  hull.mesh = hull_mesh;
  const Eigen::Vector3d origin(hull.frame.x_reference, 0.0, z_datum + loading.draft);
  transform(hull.mesh, hull.frame.rotation(), -hull.frame.rotation() * origin);
  const Eigen::AlignedBox3d body_box = hull.mesh.bounding_box();
  hull.z_keel = body_box.min().z();
  // The lowest point as before (the body-frame minimum, so a trimmed hull
  // keeps its KG); the baseline through the reference point.
  hull.z_datum = baseline ? hull.frame.to_body(Eigen::Vector3d(hull.frame.x_reference, 0.0, 0.0)).z() : hull.z_keel;
  hull.z_top = body_box.max().z();
  hull.length_overall = box.sizes().x();
  hull.breadth_overall = box.sizes().y();
  hull.depth = depth;

  // Below the baseline: with the baseline as datum, part of the hull is deeper
  // than the draft; with the lowest point, the draft is not the baseline's.
  const double tolerance = 1e-6 * std::max(1.0, box.sizes().maxCoeff());
  const PartBelow below = part_below(hull_mesh, 0.0, tolerance);
  if (below.depth > 0.0 && baseline)
    hull.warnings.push_back(fmt::format(
        "the hull reaches {:.4g} m below its baseline (z = 0 of the hull file, the datum of loading.draft and "
        "loading.kg), between x = {:.4g} and {:.4g} m of the hull file (a dome, bulb or skeg?): its draft at the lowest "
        "point is {:.4g} m",
        below.depth, below.x_from, below.x_to, loading.draft + below.depth));
  else if (below.depth > 0.0 && below.depth < loading.draft - tolerance)
    hull.warnings.push_back(fmt::format(
        "the hull's lowest point is {:.4g} m below z = 0 of the hull file (between x = {:.4g} and {:.4g} m of the file: "
        "a dome, bulb or skeg?), and loading.draft and loading.kg are measured from that lowest point "
        "(loading.datum: lowest_point, the default); if they are measured from the baseline z = 0, give "
        "loading.datum: baseline (the waterline then lies {:.4g} m higher on the hull)",
        below.depth, below.x_from, below.x_to, below.depth));
  return hull;
}

std::vector<std::string> openings_below_waterline(const FloatingHull& hull, const std::vector<MeshBoundary>& open,
                                                  double tolerance) {
  std::vector<std::string> out;
  for (const MeshBoundary& b : open) {
    Eigen::AlignedBox3d body;
    for (int v : b.vertices) body.extend(hull.mesh.vertex(v));
    if (body.min().z() >= -tolerance) continue;  // open along or above the waterline: a wetted-surface mesh
    const Eigen::Vector3d c = body.center();
    out.push_back(fmt::format("{} open edge{} ({}, length {:.4g} m) around x = {:.4g}, y = {:.4g}, z = {:.4g} m "
                              "(body frame), reaching {:.4g} m below the waterline",
                              b.vertices.size(), b.vertices.size() == 1 ? "" : "s",
                              b.closed ? "a hole" : "an open run", b.length, c.x(), c.y(), c.z(), -body.min().z()));
  }
  return out;
}

}  // namespace seastrip
