#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "seastrip/core/error.hpp"
#include "seastrip/geometry/mesh.hpp"
#include "seastrip/geometry/parametric.hpp"

namespace seastrip {
namespace {

// A unit cube as 12 triangles with 8 vertices per face corner duplicated, the
// way STL stores it (every triangle its own three vertices).
TriangleMesh stl_like_cube() {
  TriangleMesh closed = box_barge(1.0, 1.0, 1.0);
  TriangleMesh soup;
  soup.vertices.resize(3 * closed.triangle_count(), 3);
  soup.triangles.resize(closed.triangle_count(), 3);
  for (Eigen::Index t = 0; t < closed.triangle_count(); ++t)
    for (int k = 0; k < 3; ++k) {
      soup.vertices.row(3 * t + k) = closed.vertices.row(closed.triangles(t, k));
      soup.triangles(t, k) = static_cast<int>(3 * t + k);
    }
  return soup;
}

TEST(Mesh, BoxBargeIsClosedAndOutward) {
  TriangleMesh box = box_barge(100.0, 20.0, 10.0, 4, 2, 3);
  const MeshReport report = repair(box);
  EXPECT_TRUE(report.closed());
  EXPECT_EQ(report.non_manifold_edges, 0);
  EXPECT_EQ(report.flipped_triangles, 0) << "loft must build outward triangles itself";
  EXPECT_NEAR(enclosed_volume(box), 100.0 * 20.0 * 10.0, 1e-9);
}

TEST(Mesh, MergesCoincidentVerticesOfATriangleSoup) {
  TriangleMesh soup = stl_like_cube();
  const MeshReport report = repair(soup);
  // Back to the shared vertices of the lofted box: 8 corners and 2 on the keel centreline.
  EXPECT_EQ(soup.vertex_count(), box_barge(1.0, 1.0, 1.0).vertex_count());
  EXPECT_EQ(soup.vertex_count(), 10);
  EXPECT_GT(report.merged_vertices, 0);
  EXPECT_TRUE(report.closed());
  EXPECT_NEAR(enclosed_volume(soup), 1.0, 1e-12);
}

TEST(Mesh, ReorientsInconsistentAndInsideOutTriangles) {
  TriangleMesh box = box_barge(2.0, 1.0, 1.0, 2, 2, 2);
  // Flip one triangle, then the whole mesh: repair must undo both.
  std::swap(box.triangles(3, 1), box.triangles(3, 2));
  for (Eigen::Index t = 0; t < box.triangle_count(); ++t) std::swap(box.triangles(t, 1), box.triangles(t, 2));
  EXPECT_LT(enclosed_volume(box), 0.0);
  const MeshReport report = repair(box);
  EXPECT_EQ(report.flipped_triangles, box.triangle_count() - 1);  // triangle 3 was flipped twice
  EXPECT_NEAR(enclosed_volume(box), 2.0, 1e-12);
}

TEST(Mesh, ReportsWhereAMeshIsOpen) {
  TriangleMesh box = box_barge(10.0, 4.0, 2.0, 5, 2, 2);
  // Remove the two triangles of one bottom quad: a hole of 4 edges.
  const Eigen::Index n = box.triangle_count();
  Triangles kept(n - 2, 3);
  Eigen::Index j = 0;
  int removed = 0;
  for (Eigen::Index t = 0; t < n; ++t) {
    const bool bottom = box.vertices(box.triangles(t, 0), 2) == 0.0 && box.vertices(box.triangles(t, 1), 2) == 0.0 &&
                        box.vertices(box.triangles(t, 2), 2) == 0.0;
    if (bottom && removed < 2) {
      ++removed;
      continue;
    }
    kept.row(j++) = box.triangles.row(t);
  }
  box.triangles = kept.topRows(j);
  RepairOptions options;
  options.gap_tolerance = 0.0;  // do not close it
  const MeshReport report = repair(box, options);
  ASSERT_EQ(report.open_boundaries.size(), 1u);
  EXPECT_TRUE(report.open_boundaries[0].closed);
  EXPECT_EQ(report.open_boundaries[0].vertices.size(), 4u);
  EXPECT_DOUBLE_EQ(report.open_boundaries[0].extent.min().z(), 0.0);
}

TEST(Mesh, ClosesGapsBelowTheTolerance) {
  TriangleMesh box = box_barge(10.0, 4.0, 2.0, 50, 20, 10);  // bottom quads 0.2 x 0.2 m
  // Drop one small quad (2 triangles) from the side.
  Triangles kept(box.triangle_count() - 2, 3);
  Eigen::Index j = 0;
  int removed = 0;
  for (Eigen::Index t = 0; t < box.triangle_count(); ++t) {
    const bool side = box.vertices(box.triangles(t, 0), 1) == 2.0 && box.vertices(box.triangles(t, 1), 1) == 2.0 &&
                      box.vertices(box.triangles(t, 2), 1) == 2.0;
    if (side && removed < 2) {
      ++removed;
      continue;
    }
    kept.row(j++) = box.triangles.row(t);
  }
  box.triangles = kept.topRows(j);
  const MeshReport report = repair(box);  // default tolerance 1e-3 x diagonal ~ 11 mm: too small
  EXPECT_FALSE(report.closed());
  RepairOptions wide;
  wide.gap_tolerance = 0.05;  // 0.55 m: closes a 0.2 m hole
  TriangleMesh again = box;
  const MeshReport closed = repair(again, wide);
  EXPECT_TRUE(closed.closed());
  EXPECT_EQ(closed.closed_gaps, 1);
  EXPECT_NEAR(enclosed_volume(again), 80.0, 1e-9);  // a flat patch in a flat side restores the volume exactly
}

TEST(Mesh, RejectsEmptyAndNonFiniteMeshes) {
  TriangleMesh empty;
  EXPECT_THROW(repair(empty), GeometryError);
  TriangleMesh box = box_barge(1.0, 1.0, 1.0);
  box.vertices(2, 1) = std::numeric_limits<double>::quiet_NaN();
  try {
    repair(box);
    FAIL() << "a NaN vertex must be rejected";
  } catch (const GeometryError& e) {
    EXPECT_NE(std::string(e.what()).find("vertex 2"), std::string::npos) << e.what();
  }
}

TEST(Offsets, LoftRejectsBadTables) {
  OffsetTable one;
  one.stations.push_back({0.0, {{Point2(0, 0), Point2(1, 1)}}, {}});
  EXPECT_THROW(loft(one), GeometryError);
  OffsetTable backwards = one;
  backwards.stations.push_back({-1.0, {{Point2(0, 0), Point2(1, 1)}}, {}});
  EXPECT_THROW(loft(backwards), GeometryError);
  OffsetTable negative = one;
  negative.stations.push_back({1.0, {{Point2(0, 0), Point2(-1, 1)}}, {}});
  EXPECT_THROW(loft(negative), GeometryError);
}

TEST(Offsets, LoftKeepsKnuckles) {
  // A hard-chine station: the chine point (2, 1) must be a vertex of the mesh.
  OffsetTable t;
  const std::vector<Point2> chine{Point2(0, 0), Point2(2, 1), Point2(2.5, 3)};
  const std::vector<Point2> round{Point2(0, 0), Point2(1, 0.2), Point2(2, 1.5), Point2(2.5, 3)};
  t.stations.push_back({0.0, {chine}, {}});
  t.stations.push_back({5.0, {round}, {}});
  const TriangleMesh m = loft(t);
  bool found = false;
  for (Eigen::Index v = 0; v < m.vertex_count(); ++v)
    found |= (m.vertex(v) - Eigen::Vector3d(0.0, 2.0, 1.0)).norm() < 1e-12;
  EXPECT_TRUE(found);
  MeshReport r;
  TriangleMesh copy = m;
  r = repair(copy);
  EXPECT_TRUE(r.closed());
  EXPECT_GT(enclosed_volume(m), 0.0);
}

}  // namespace
}  // namespace seastrip
