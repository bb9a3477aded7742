// Slicing a 100k-triangle hull into 50 strips (aim < 50 ms, docs/performance.md#targets),
// and the hydrostatics of the same mesh.
#include <benchmark/benchmark.h>

#include "seastrip/geometry/hull.hpp"
#include "seastrip/geometry/hydrostatics.hpp"
#include "seastrip/geometry/parametric.hpp"
#include "seastrip/geometry/slicer.hpp"

namespace {

seastrip::FloatingHull hull_with_triangles(int stations, int waterlines) {
  seastrip::WigleyParameters p;
  p.form = seastrip::WigleyForm::journee_1;
  p.stations = stations;
  p.waterlines = waterlines;
  seastrip::LoadingCondition lc;
  lc.draft = p.draft;
  lc.kg = 0.1;
  return seastrip::place_in_body_frame(seastrip::wigley_hull(p), lc);
}

void BM_Slice100kTrianglesInto50Strips(benchmark::State& state) {
  // 4 triangles per station interval and waterline interval (2 per side), so
  // 500 x 50 intervals give 100k triangles plus the deck.
  const seastrip::FloatingHull hull = hull_with_triangles(500, 50);
  for (auto _ : state) {
    const seastrip::MeshSlicer slicer(hull.mesh);
    auto strips = slicer.strips({50, seastrip::StripSpacing::uniform});
    benchmark::DoNotOptimize(strips);
  }
  state.counters["triangles"] = static_cast<double>(hull.mesh.triangle_count());
}
BENCHMARK(BM_Slice100kTrianglesInto50Strips)->Unit(benchmark::kMillisecond);

void BM_MeshHydrostatics100kTriangles(benchmark::State& state) {
  const seastrip::FloatingHull hull = hull_with_triangles(500, 50);
  for (auto _ : state) benchmark::DoNotOptimize(seastrip::integrate_wetted_mesh(hull.mesh));
  state.counters["triangles"] = static_cast<double>(hull.mesh.triangle_count());
}
BENCHMARK(BM_MeshHydrostatics100kTriangles)->Unit(benchmark::kMillisecond);

void BM_Repair100kTriangles(benchmark::State& state) {
  const seastrip::FloatingHull hull = hull_with_triangles(500, 50);
  for (auto _ : state) {
    seastrip::TriangleMesh copy = hull.mesh;
    benchmark::DoNotOptimize(seastrip::repair(copy));
  }
}
BENCHMARK(BM_Repair100kTriangles)->Unit(benchmark::kMillisecond);

}  // namespace
