#include "seastrip/geometry/hull.hpp"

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
  const Eigen::Vector3d origin(x_reference, 0.0, z_keel + draft);
  return rotation() * (p - origin);
}

FloatingHull place_in_body_frame(const TriangleMesh& hull_mesh, const LoadingCondition& loading,
                                 std::optional<double> x_reference) {
  const Eigen::AlignedBox3d box = hull_mesh.bounding_box();
  if (box.isEmpty()) throw GeometryError("the hull mesh is empty");
  const double depth = box.max().z() - box.min().z();
  if (!std::isfinite(loading.draft) || !(loading.draft > 0.0))
    throw GeometryError(fmt::format("draft must be positive, got {} m", loading.draft));
  // A mesh of the wetted surface only (open at the waterline) has its top at
  // the draft; allow the draft to reach the top within rounding.
  if (loading.draft > depth * (1.0 + 1e-9))
    throw GeometryError(fmt::format("draft {} m is above the top of the hull (its depth is {} m)", loading.draft, depth));
  if (!std::isfinite(loading.trim) || std::abs(loading.trim) >= 0.5)
    throw GeometryError(fmt::format("trim {} rad is not a small angle", loading.trim));

  FloatingHull hull;
  hull.frame.x_reference = x_reference.value_or(0.5 * (box.min().x() + box.max().x()));
  hull.frame.z_keel = box.min().z();
  hull.frame.draft = loading.draft;
  hull.frame.trim = loading.trim;
  hull.mesh = hull_mesh;
  const Eigen::Vector3d origin(hull.frame.x_reference, 0.0, hull.frame.z_keel + loading.draft);
  transform(hull.mesh, hull.frame.rotation(), -hull.frame.rotation() * origin);
  const Eigen::AlignedBox3d body_box = hull.mesh.bounding_box();
  hull.z_keel = body_box.min().z();
  hull.z_top = body_box.max().z();
  hull.length_overall = box.sizes().x();
  hull.breadth_overall = box.sizes().y();
  hull.depth = depth;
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
