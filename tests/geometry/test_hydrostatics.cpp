// Hydrostatics by the two routes against the closed forms (docs/design.md#accuracy-targets).
//
// The mesh route is exact for the faceted surface it is given: on the box the
// faceted surface *is* the hull, so the closed forms hold to rounding (1e-12
// relative); on the Wigley hull the facets differ from the analytic surface by
// O(h^2) in the station/waterline spacing h, which the test shows by the error
// falling 4x per halving of h. The strip route (midpoint rule on sections cut
// from the same mesh) converges to the mesh route at second order in the strip
// length.

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "seastrip/geometry/hydrostatics.hpp"
#include "seastrip/geometry/parametric.hpp"
#include "seastrip/geometry/slicer.hpp"

namespace seastrip {
namespace {

struct Routes {
  Hydrostatics mesh, strips;
};

Routes both_routes(const TriangleMesh& m, const LoadingCondition& lc, int strips,
                   StripSpacing spacing = StripSpacing::uniform) {
  const FloatingHull hull = place_in_body_frame(m, lc);
  const Environment env;
  const MeshSlicer slicer(hull.mesh);
  return {evaluate_hydrostatics(integrate_wetted_mesh(hull.mesh), lc, hull.z_keel, env),
          evaluate_hydrostatics(integrate_strips(slicer.strips({strips, spacing})), lc, hull.z_keel, env)};
}

TEST(Hydrostatics, BoxBargeClosedForms) {
  const double L = 100.0, B = 20.0, T = 5.0, D = 8.0, KG = 6.0;
  LoadingCondition lc;
  lc.draft = T;
  lc.kg = KG;
  const Routes r = both_routes(box_barge(L, B, D, 4, 3, 2), lc, 7);
  for (const Hydrostatics* h : {&r.mesh, &r.strips}) {
    EXPECT_NEAR(h->volume, L * B * T, 1e-12 * L * B * T);
    EXPECT_NEAR(h->displacement_mass, 1025.0 * L * B * T, 1e-6);
    EXPECT_NEAR(h->lcb, 0.0, 1e-12 * L);
    EXPECT_NEAR(h->lcf, 0.0, 1e-12 * L);
    EXPECT_NEAR(h->kb, T / 2, 1e-12 * T);
    EXPECT_NEAR(h->waterplane_area, L * B, 1e-12 * L * B);
    EXPECT_NEAR(h->bmt, B * B / (12 * T), 1e-12 * B);
    EXPECT_NEAR(h->gmt, T / 2 + B * B / (12 * T) - KG, 1e-11);
    EXPECT_NEAR(h->kg, KG, 0.0);
    const double rg = 1025.0 * 9.81;
    EXPECT_NEAR(h->stiffness(2, 2), rg * L * B, 1e-9 * rg * L * B);
    EXPECT_NEAR(h->stiffness(3, 3), rg * L * B * T * h->gmt, 1e-9 * rg * L * B * T);
    EXPECT_NEAR(h->stiffness(2, 4), 0.0, 1e-9 * rg * L * B);
  }
  // The midpoint rule integrates x^2 B(x) with an error of B dx^3 / 12 per
  // strip, so the strip BMl is short by (L/N)^2 / (12 T) exactly for the box.
  EXPECT_NEAR(r.mesh.bml, L * L / (12 * T), 1e-12 * L);
  const double dx = L / 7;
  EXPECT_NEAR(r.strips.bml, L * L / (12 * T) - dx * dx / (12 * T), 1e-9 * L);
  const double rg = 1025.0 * 9.81;
  EXPECT_NEAR(r.mesh.stiffness(4, 4), rg * L * B * T * (T / 2 + L * L / (12 * T) - KG), 1e-9 * rg * L * L * L * B);
}

TEST(Hydrostatics, MeshRouteIsExactForTheFacetedSurface) {
  // At a draft equal to the depth the wetted volume is the enclosed volume,
  // computed independently as the sum of signed tetrahedra a.(b x c)/6.
  WigleyParameters p;
  p.depth = p.draft;
  const TriangleMesh m = wigley_hull(p);
  LoadingCondition lc;
  lc.draft = p.draft;
  lc.kg = p.draft;
  const FloatingHull hull = place_in_body_frame(m, lc);
  const HydrostaticIntegrals in = integrate_wetted_mesh(hull.mesh);
  EXPECT_NEAR(in.volume, enclosed_volume(hull.mesh), 1e-14);
}

// Classic Wigley, 2y/B = (1 - xi^2)(1 - zeta^2): V = 4/9 LBT, KB = 5T/8, Awp = 2/3 LB,
// I_T = 4/105 B^3 L (so BMt = 3/35 B^2/T), I_L = B L^3 / 30 (BMl = 3/40 L^2/T).
struct WigleyClosedForm {
  double volume, kb, awp, bmt, bml;
};
WigleyClosedForm classic(const WigleyParameters& p) {
  const double L = p.length, B = p.breadth, T = p.draft;
  return {4.0 / 9.0 * L * B * T, 5.0 * T / 8.0, 2.0 / 3.0 * L * B, 3.0 / 35.0 * B * B / T, 3.0 / 40.0 * L * L / T};
}

TEST(Hydrostatics, WigleyMeshRouteConvergesToTheClosedFormsAtSecondOrder) {
  WigleyParameters p;  // L = 3, B = 0.3, T = 0.1875 (Journee 1992 model size)
  const WigleyClosedForm exact = classic(p);
  LoadingCondition lc;
  lc.draft = p.draft;
  lc.kg = 0.17;
  std::vector<double> err_v, err_awp, err_bmt;
  for (int n : {16, 32, 64}) {
    p.stations = 2 * n;
    p.waterlines = n;
    const Routes r = both_routes(wigley_hull(p), lc, 10);
    err_v.push_back(std::abs(r.mesh.volume / exact.volume - 1.0));
    err_awp.push_back(std::abs(r.mesh.waterplane_area / exact.awp - 1.0));
    err_bmt.push_back(std::abs(r.mesh.bmt / exact.bmt - 1.0));
    EXPECT_NEAR(r.mesh.kb, exact.kb, 2e-3 * exact.kb);
    EXPECT_NEAR(r.mesh.bml, exact.bml, 2e-3 * exact.bml);
    EXPECT_NEAR(r.mesh.lcb, 0.0, 1e-12);
  }
  // Halving h must cut the facet error about 4x (second order); accept 3.5-4.5.
  for (const auto* e : {&err_v, &err_awp, &err_bmt}) {
    EXPECT_LT((*e)[2], 2e-3);
    for (int i = 0; i < 2; ++i) {
      const double ratio = (*e)[i] / (*e)[i + 1];
      EXPECT_GT(ratio, 3.5);
      EXPECT_LT(ratio, 4.5);
    }
  }
}

TEST(Hydrostatics, StripRouteConvergesToTheMeshRouteAtSecondOrder) {
  WigleyParameters p;
  p.form = WigleyForm::journee_1;
  p.stations = 400;  // fine stations: the sectional area is smooth at the strip scale
  p.waterlines = 16;
  LoadingCondition lc;
  lc.draft = p.draft;
  lc.kg = 0.17;
  std::vector<double> err;
  double mesh_volume = 0.0;
  for (int n : {10, 20, 40}) {
    const Routes r = both_routes(wigley_hull(p), lc, n);
    mesh_volume = r.mesh.volume;
    err.push_back(std::abs(r.strips.volume - r.mesh.volume));
    EXPECT_NEAR(r.strips.kb, r.mesh.kb, 1e-2 * r.mesh.kb);
  }
  EXPECT_LT(err[2], 1e-3 * mesh_volume);
  const double order1 = std::log2(err[0] / err[1]), order2 = std::log2(err[1] / err[2]);
  EXPECT_NEAR(order1, 2.0, 0.3);
  EXPECT_NEAR(order2, 2.0, 0.3);
}

TEST(Hydrostatics, MassWarningWhenGivenMassDisagrees) {
  LoadingCondition lc;
  lc.draft = 5.0;
  lc.kg = 5.0;
  lc.mass = 1025.0 * 100 * 20 * 5 * 1.02;
  const Routes r = both_routes(box_barge(100.0, 20.0, 8.0), lc, 4);
  ASSERT_FALSE(r.mesh.warnings.empty());
  EXPECT_NE(r.mesh.warnings[0].find("2.0%"), std::string::npos) << r.mesh.warnings[0];
  lc.mass = 1025.0 * 100 * 20 * 5 * 1.005;
  EXPECT_TRUE(both_routes(box_barge(100.0, 20.0, 8.0), lc, 4).mesh.warnings.empty());
}

}  // namespace
}  // namespace seastrip
