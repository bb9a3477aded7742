#pragma once
// Triangle meshes of hull surfaces, and the repairs every imported mesh needs
// before it can be sliced: merging coincident vertices, orienting triangles
// consistently outwards, finding and closing small gaps.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

namespace seastrip {

using Vertices = Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>;
using Triangles = Eigen::Matrix<int, Eigen::Dynamic, 3, Eigen::RowMajor>;

// A triangulated surface. Coordinates are in metres in the hull frame: x
// forward, y to port, z up (docs/conventions.md#axes-and-body-frame). Triangles are counter-
// clockwise seen from outside (outward normals) once orient_outward() has run.
struct TriangleMesh {
  Vertices vertices;
  Triangles triangles;

  Eigen::Index vertex_count() const noexcept { return vertices.rows(); }
  Eigen::Index triangle_count() const noexcept { return triangles.rows(); }
  Eigen::Vector3d vertex(Eigen::Index i) const { return vertices.row(i).transpose(); }
  Eigen::AlignedBox3d bounding_box() const;
};

// The key of the undirected edge between vertices a and b, for the hash maps
// that find a mesh's neighbours (repair) and chain its cuts (slicer).
using EdgeKey = std::uint64_t;
inline EdgeKey edge_key(int a, int b) {
  const auto lo = static_cast<std::uint32_t>(std::min(a, b));
  const auto hi = static_cast<std::uint32_t>(std::max(a, b));
  return (static_cast<EdgeKey>(lo) << 32) | hi;
}

// Concatenates meshes (vertex indices are offset, nothing is merged).
TriangleMesh concatenate(const std::vector<TriangleMesh>& parts);

// Applies x' = scale * R * x + t to every vertex.
void transform(TriangleMesh& mesh, const Eigen::Matrix3d& rotation, const Eigen::Vector3d& translation,
               double scale = 1.0);

// A run of boundary edges (edges with one triangle) forming a chain.
struct MeshBoundary {
  std::vector<int> vertices;     // in order along the boundary
  bool closed = false;           // the chain returns to its start
  Eigen::AlignedBox3d extent;    // bounding box of its vertices
  double length = 0.0;           // total edge length [m]
};

// What repair() did and what is left open.
struct MeshReport {
  Eigen::Index merged_vertices = 0;       // vertices removed as coincident
  Eigen::Index degenerate_triangles = 0;  // removed (repeated vertex or zero area)
  Eigen::Index flipped_triangles = 0;     // re-oriented to agree with their neighbours
  Eigen::Index non_manifold_edges = 0;    // edges shared by more than two triangles
  Eigen::AlignedBox3d non_manifold_extent;  // bounding box of those edges (empty if none)
  Eigen::Vector3d non_manifold_example = Eigen::Vector3d::Zero();  // midpoint of one of them (the lowest)
  Eigen::Index closed_gaps = 0;           // boundary loops smaller than the gap tolerance, filled
  std::vector<MeshBoundary> open_boundaries;  // what is still open after repair
  bool closed() const noexcept { return open_boundaries.empty(); }
};

struct RepairOptions {
  // Vertices closer than this (relative to the bounding-box diagonal) are one.
  double merge_tolerance = 1e-7;
  // Boundary loops whose extent is below this (relative to the diagonal) are
  // filled with a fan of triangles: they are cracks left by an exporter.
  double gap_tolerance = 1e-3;
};

// Merges coincident vertices, drops degenerate triangles, orients triangles
// consistently (flipping the whole mesh if the enclosed volume is negative) and
// closes small gaps. Throws GeometryError for an empty mesh or non-finite
// coordinates (naming the vertex).
MeshReport repair(TriangleMesh& mesh, const RepairOptions& options = {});

// Boundary edges of the mesh chained into runs.
std::vector<MeshBoundary> find_boundaries(const TriangleMesh& mesh);

// Signed volume enclosed by the mesh (divergence theorem); positive when the
// triangles face outwards. Meaningful for closed meshes only.
double enclosed_volume(const TriangleMesh& mesh);

}  // namespace seastrip
