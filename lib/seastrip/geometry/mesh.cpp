#include "seastrip/geometry/mesh.hpp"
#include "seastrip/geometry/mesh_check.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <fmt/format.h>
#include <numeric>
#include <queue>
#include <unordered_map>

#include "seastrip/core/error.hpp"

namespace seastrip {
namespace {

double diagonal(const TriangleMesh& mesh) {
  const Eigen::AlignedBox3d box = mesh.bounding_box();
  return box.isEmpty() ? 0.0 : box.diagonal().norm();
}

// The triangles on each undirected edge.
std::unordered_map<EdgeKey, std::vector<int>> edge_triangles(const TriangleMesh& mesh) {
  std::unordered_map<EdgeKey, std::vector<int>> edges;
  edges.reserve(static_cast<std::size_t>(mesh.triangle_count()) * 2);
  for (int t = 0; t < mesh.triangle_count(); ++t)
    for (int e = 0; e < 3; ++e) edges[edge_key(mesh.triangles(t, e), mesh.triangles(t, (e + 1) % 3))].push_back(t);
  return edges;
}

// +1 if triangle t runs a -> b, -1 if b -> a.
int edge_direction(const TriangleMesh& mesh, int t, int a, int b) {
  for (int e = 0; e < 3; ++e) {
    if (mesh.triangles(t, e) == a && mesh.triangles(t, (e + 1) % 3) == b) return 1;
    if (mesh.triangles(t, e) == b && mesh.triangles(t, (e + 1) % 3) == a) return -1;
  }
  return 0;
}

void flip(TriangleMesh& mesh, int t) { std::swap(mesh.triangles(t, 1), mesh.triangles(t, 2)); }

// Merges vertices closer than tol. Vertices are visited in order of x; each
// one not yet merged claims every unmerged vertex within tol of it, found in
// a hash grid of cells of size tol (the 27 cells around it), so the cost
// stays linear even for a hostile mesh whose vertices all share one x (a
// sweep over x alone would compare every pair). Returns the number removed.
Eigen::Index merge_vertices(TriangleMesh& mesh, double tol) {
  const Eigen::Index n = mesh.vertex_count();
  std::vector<int> order(static_cast<std::size_t>(n));
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) { return mesh.vertices(a, 0) < mesh.vertices(b, 0); });
  // Cells at least tol wide (so a neighbour within tol is in one of the 27),
  // counted from the bounding box's corner, at most 1e12 of them along the
  // diagonal: the indices fit in 64 bits whatever the tolerance. The key
  // mixes the three; a collision only costs a comparison.
  const Eigen::AlignedBox3d box = mesh.bounding_box();
  const double size = std::max(tol, 1e-12 * box.diagonal().norm());
  const Eigen::Vector3d corner = box.min();
  auto cell = [&](Eigen::Index v, int axis) {
    return static_cast<std::int64_t>(std::floor((mesh.vertices(v, axis) - corner(axis)) / size));
  };
  auto key = [](std::int64_t i, std::int64_t j, std::int64_t k) {
    return static_cast<std::uint64_t>(i) * 0x9E3779B97F4A7C15ull ^ static_cast<std::uint64_t>(j) * 0xC2B2AE3D27D4EB4Full ^
           static_cast<std::uint64_t>(k) * 0x165667B19E3779F9ull;
  };
  std::unordered_map<std::uint64_t, std::vector<int>> grid;
  grid.reserve(static_cast<std::size_t>(n));
  for (Eigen::Index v = 0; v < n; ++v) grid[key(cell(v, 0), cell(v, 1), cell(v, 2))].push_back(static_cast<int>(v));
  std::vector<int> representative(static_cast<std::size_t>(n), -1);
  const double tol2 = tol * tol;
  for (std::size_t i = 0; i < order.size(); ++i) {
    const int vi = order[i];
    if (representative[vi] >= 0) continue;
    representative[vi] = vi;
    const std::int64_t ci = cell(vi, 0), cj = cell(vi, 1), ck = cell(vi, 2);
    for (std::int64_t di = -1; di <= 1; ++di)
      for (std::int64_t dj = -1; dj <= 1; ++dj)
        for (std::int64_t dk = -1; dk <= 1; ++dk) {
          const auto it = grid.find(key(ci + di, cj + dj, ck + dk));
          if (it == grid.end()) continue;
          for (int vj : it->second)
            if (representative[vj] < 0 && (mesh.vertices.row(vj) - mesh.vertices.row(vi)).squaredNorm() <= tol2)
              representative[vj] = vi;
        }
  }
  std::vector<int> new_index(static_cast<std::size_t>(n), -1);
  int kept = 0;
  for (Eigen::Index v = 0; v < n; ++v)
    if (representative[v] == v) new_index[v] = kept++;
  Vertices merged(kept, 3);
  for (Eigen::Index v = 0; v < n; ++v)
    if (representative[v] == v) merged.row(new_index[v]) = mesh.vertices.row(v);
  for (Eigen::Index t = 0; t < mesh.triangle_count(); ++t)
    for (int e = 0; e < 3; ++e) mesh.triangles(t, e) = new_index[representative[mesh.triangles(t, e)]];
  mesh.vertices = std::move(merged);
  return n - kept;
}

Eigen::Index remove_degenerate(TriangleMesh& mesh, double area_tol) {
  std::vector<int> keep;
  keep.reserve(static_cast<std::size_t>(mesh.triangle_count()));
  for (int t = 0; t < mesh.triangle_count(); ++t) {
    const int a = mesh.triangles(t, 0), b = mesh.triangles(t, 1), c = mesh.triangles(t, 2);
    if (a == b || b == c || a == c) continue;
    const Eigen::Vector3d n = (mesh.vertex(b) - mesh.vertex(a)).cross(mesh.vertex(c) - mesh.vertex(a));
    if (0.5 * n.norm() <= area_tol) continue;
    keep.push_back(t);
  }
  const Eigen::Index removed = mesh.triangle_count() - static_cast<Eigen::Index>(keep.size());
  Triangles kept(static_cast<Eigen::Index>(keep.size()), 3);
  for (std::size_t i = 0; i < keep.size(); ++i) kept.row(static_cast<Eigen::Index>(i)) = mesh.triangles.row(keep[i]);
  mesh.triangles = std::move(kept);
  return removed;
}

// Orients every connected component consistently (breadth-first over manifold
// edges: a neighbour must run the shared edge the other way), then outwards:
// a component whose enclosed volume is negative is flipped whole. For a
// component open at its top (a wetted-surface panel mesh), the volume is taken
// against the plane of its highest point, which closes it exactly when the
// opening is the waterplane.
Eigen::Index orient(TriangleMesh& mesh, const std::unordered_map<EdgeKey, std::vector<int>>& edges) {
  const int nt = static_cast<int>(mesh.triangle_count());
  std::vector<int> component(static_cast<std::size_t>(nt), -1);
  std::vector<char> flipped(static_cast<std::size_t>(nt), 0);
  int components = 0;
  for (int seed = 0; seed < nt; ++seed) {
    if (component[seed] >= 0) continue;
    std::queue<int> queue;
    queue.push(seed);
    component[seed] = components;
    while (!queue.empty()) {
      const int t = queue.front();
      queue.pop();
      for (int e = 0; e < 3; ++e) {
        const int a = mesh.triangles(t, e), b = mesh.triangles(t, (e + 1) % 3);
        const auto& shared = edges.at(edge_key(a, b));
        if (shared.size() != 2) continue;
        const int u = shared[0] == t ? shared[1] : shared[0];
        if (component[u] >= 0) continue;
        if (edge_direction(mesh, u, a, b) == 1) {
          flip(mesh, u);
          flipped[u] ^= 1;
        }
        component[u] = components;
        queue.push(u);
      }
    }
    ++components;
  }
  std::vector<double> top(static_cast<std::size_t>(components), -std::numeric_limits<double>::infinity());
  for (int t = 0; t < nt; ++t)
    for (int e = 0; e < 3; ++e) top[component[t]] = std::max(top[component[t]], mesh.vertices(mesh.triangles(t, e), 2));
  std::vector<double> volume(static_cast<std::size_t>(components), 0.0);
  for (int t = 0; t < nt; ++t) {
    const Eigen::Vector3d a = mesh.vertex(mesh.triangles(t, 0)), b = mesh.vertex(mesh.triangles(t, 1)),
                          c = mesh.vertex(mesh.triangles(t, 2));
    const double nz = (b - a).cross(c - a).z();
    const double mean_depth = (a.z() + b.z() + c.z()) / 3.0 - top[component[t]];
    volume[component[t]] += 0.5 * nz * mean_depth;  // int (z - z_top) n_z dS
  }
  Eigen::Index changed = 0;
  for (int t = 0; t < nt; ++t) {
    if (volume[component[t]] < 0.0) {
      flip(mesh, t);
      flipped[t] ^= 1;
    }
    changed += flipped[t];
  }
  return changed;
}

Eigen::Index fill_small_gaps(TriangleMesh& mesh, std::vector<MeshBoundary>& boundaries, double gap) {
  Eigen::Index filled = 0;
  std::vector<MeshBoundary> remaining;
  std::vector<Eigen::Vector3d> new_vertices;
  std::vector<Eigen::Vector3i> new_triangles;
  int next_vertex = static_cast<int>(mesh.vertex_count());
  for (MeshBoundary& b : boundaries) {
    if (!b.closed || b.extent.diagonal().norm() > gap) {
      remaining.push_back(std::move(b));
      continue;
    }
    // The boundary runs the way its own triangles do; the patch must run it
    // the other way to keep the orientation consistent.
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    for (int v : b.vertices) centre += mesh.vertex(v);
    centre /= static_cast<double>(b.vertices.size());
    new_vertices.push_back(centre);
    const int c = next_vertex++;
    for (std::size_t i = 0; i < b.vertices.size(); ++i)
      new_triangles.emplace_back(c, b.vertices[(i + 1) % b.vertices.size()], b.vertices[i]);
    ++filled;
  }
  if (filled > 0) {
    const Eigen::Index nv = mesh.vertex_count(), nt = mesh.triangle_count();
    mesh.vertices.conservativeResize(nv + static_cast<Eigen::Index>(new_vertices.size()), 3);
    for (std::size_t i = 0; i < new_vertices.size(); ++i)
      mesh.vertices.row(nv + static_cast<Eigen::Index>(i)) = new_vertices[i].transpose();
    mesh.triangles.conservativeResize(nt + static_cast<Eigen::Index>(new_triangles.size()), 3);
    for (std::size_t i = 0; i < new_triangles.size(); ++i)
      mesh.triangles.row(nt + static_cast<Eigen::Index>(i)) = new_triangles[i].transpose();
  }
  boundaries = std::move(remaining);
  return filled;
}

}  // namespace

Eigen::AlignedBox3d TriangleMesh::bounding_box() const {
  Eigen::AlignedBox3d box;
  for (Eigen::Index i = 0; i < vertices.rows(); ++i) box.extend(vertex(i));
  return box;
}

TriangleMesh concatenate(const std::vector<TriangleMesh>& parts) {
  Eigen::Index nv = 0, nt = 0;
  for (const auto& p : parts) {
    nv += p.vertex_count();
    nt += p.triangle_count();
  }
  TriangleMesh out;
  out.vertices.resize(nv, 3);
  out.triangles.resize(nt, 3);
  Eigen::Index v = 0, t = 0;
  for (const auto& p : parts) {
    out.vertices.middleRows(v, p.vertex_count()) = p.vertices;
    out.triangles.middleRows(t, p.triangle_count()) = p.triangles.array() + static_cast<int>(v);
    v += p.vertex_count();
    t += p.triangle_count();
  }
  return out;
}

void transform(TriangleMesh& mesh, const Eigen::Matrix3d& rotation, const Eigen::Vector3d& translation,
               double scale) {
  for (Eigen::Index i = 0; i < mesh.vertex_count(); ++i)
    mesh.vertices.row(i) = (scale * rotation * mesh.vertex(i) + translation).transpose();
  if (rotation.determinant() * scale < 0.0)  // a mirror turns the triangles inside out
    for (Eigen::Index t = 0; t < mesh.triangle_count(); ++t) std::swap(mesh.triangles(t, 1), mesh.triangles(t, 2));
}

std::vector<MeshBoundary> find_boundaries(const TriangleMesh& mesh) {
  const auto edges = edge_triangles(mesh);
  // Boundary edges, directed as their triangle runs them.
  std::unordered_multimap<int, int> next;  // from -> to
  for (const auto& [key, tris] : edges) {
    if (tris.size() != 1) continue;
    const int a = static_cast<int>(key >> 32), b = static_cast<int>(key & 0xffffffffu);
    if (edge_direction(mesh, tris[0], a, b) == 1)
      next.emplace(a, b);
    else
      next.emplace(b, a);
  }
  std::unordered_map<int, int> incoming;
  for (const auto& [from, to] : next) ++incoming[to];
  std::vector<MeshBoundary> out;
  auto walk = [&](int start) {
    MeshBoundary b;
    int v = start;
    b.vertices.push_back(v);
    b.extent.extend(mesh.vertex(v));
    for (;;) {
      auto it = next.find(v);
      if (it == next.end()) break;
      const int w = it->second;
      next.erase(it);
      b.length += (mesh.vertex(w) - mesh.vertex(v)).norm();
      if (w == start) {
        b.closed = true;
        break;
      }
      b.vertices.push_back(w);
      b.extent.extend(mesh.vertex(w));
      v = w;
    }
    out.push_back(std::move(b));
  };
  // Open runs first (they start where no boundary edge arrives), then loops.
  std::vector<int> starts;
  for (const auto& [from, to] : next)
    if (incoming.find(from) == incoming.end()) starts.push_back(from);
  std::sort(starts.begin(), starts.end());
  starts.erase(std::unique(starts.begin(), starts.end()), starts.end());
  for (int s : starts)
    while (next.find(s) != next.end()) walk(s);
  while (!next.empty()) {
    int s = next.begin()->first;
    for (const auto& kv : next) s = std::min(s, kv.first);  // deterministic order
    walk(s);
  }
  return out;
}

double enclosed_volume(const TriangleMesh& mesh) {
  double six_v = 0.0;
  for (Eigen::Index t = 0; t < mesh.triangle_count(); ++t) {
    const Eigen::Vector3d a = mesh.vertex(mesh.triangles(t, 0)), b = mesh.vertex(mesh.triangles(t, 1)),
                          c = mesh.vertex(mesh.triangles(t, 2));
    six_v += a.dot(b.cross(c));
  }
  return six_v / 6.0;
}

void check_mesh(const TriangleMesh& mesh) {
  if (mesh.vertex_count() == 0 || mesh.triangle_count() == 0) throw GeometryError("the mesh has no triangles");
  for (Eigen::Index i = 0; i < mesh.vertex_count(); ++i)
    if (!mesh.vertices.row(i).allFinite())
      throw GeometryError(fmt::format("vertex {} has a non-finite coordinate ({}, {}, {})", i, mesh.vertices(i, 0),
                                      mesh.vertices(i, 1), mesh.vertices(i, 2)));
    else if (mesh.vertices.row(i).cwiseAbs().maxCoeff() > 1e5)
      throw GeometryError(fmt::format("vertex {} at ({}, {}, {}) is more than 1e5 m (100 km) from the origin: "
                                      "a wrong unit (hull.scale)?",
                                      i, mesh.vertices(i, 0), mesh.vertices(i, 1), mesh.vertices(i, 2)));
  for (Eigen::Index t = 0; t < mesh.triangle_count(); ++t)
    for (int e = 0; e < 3; ++e)
      if (mesh.triangles(t, e) < 0 || mesh.triangles(t, e) >= mesh.vertex_count())
        throw GeometryError(fmt::format("triangle {} refers to vertex {}, the mesh has {}", t, mesh.triangles(t, e),
                                        mesh.vertex_count()));
}

MeshReport repair(TriangleMesh& mesh, const RepairOptions& options) {
  check_mesh(mesh);
  const double diag = diagonal(mesh);
  if (!(diag > 0.0)) throw GeometryError("the mesh has zero extent");
  if (diag < 1e-6) throw GeometryError(fmt::format("the mesh spans {:g} m; expected at least a micrometre", diag));

  MeshReport report;
  report.merged_vertices = merge_vertices(mesh, options.merge_tolerance * diag);
  report.degenerate_triangles = remove_degenerate(mesh, 1e-14 * diag * diag);
  if (mesh.triangle_count() == 0) throw GeometryError("the mesh has only degenerate triangles");
  auto edges = edge_triangles(mesh);
  for (const auto& [key, tris] : edges) {
    if (tris.size() <= 2) continue;
    ++report.non_manifold_edges;
    // Where they are, for a message that points to them; the example is the
    // lowest midpoint (the map's order is not deterministic).
    const Eigen::Vector3d a = mesh.vertex(static_cast<int>(key >> 32)), b = mesh.vertex(static_cast<int>(key & 0xffffffffu));
    const Eigen::Vector3d mid = 0.5 * (a + b);
    if (report.non_manifold_extent.isEmpty() || mid.z() < report.non_manifold_example.z() ||
        (mid.z() == report.non_manifold_example.z() && mid.x() < report.non_manifold_example.x()))
      report.non_manifold_example = mid;
    report.non_manifold_extent.extend(a);
    report.non_manifold_extent.extend(b);
  }
  report.flipped_triangles = orient(mesh, edges);
  report.open_boundaries = find_boundaries(mesh);
  report.closed_gaps = fill_small_gaps(mesh, report.open_boundaries, options.gap_tolerance * diag);
  return report;
}

}  // namespace seastrip
