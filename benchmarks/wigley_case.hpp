#pragma once
// The Wigley I run the seakeeping benchmarks share: Journee's (1992) model 1
// (hulls/wigley-1: L 3 m, KG 0.11 m, radii 0.12 / 0.75 / 0.75 m, fresh water),
// 40 uniform strips, 100 frequencies over 2-14 rad/s, 13 headings 0-180 deg.

#include <numbers>
#include <vector>

#include "seastrip/geometry/hydrostatics.hpp"
#include "seastrip/geometry/parametric.hpp"
#include "seastrip/geometry/slicer.hpp"
#include "seastrip/motion/seakeeping.hpp"

namespace seastrip::benchmarks {

inline SeakeepingInput wigley_input(std::vector<double> speeds = {0.0}) {
  SeakeepingInput input;
  WigleyParameters p;
  p.form = WigleyForm::journee_1;
  LoadingCondition lc;
  lc.draft = p.draft;
  lc.kg = 0.11;
  lc.gyration = {0.12, 0.75, 0.75};
  const FloatingHull hull = place_in_body_frame(wigley_hull(p), lc);
  input.environment.rho = 1000.0;
  input.strips = MeshSlicer(hull.mesh).strips({40, StripSpacing::uniform});
  input.hydrostatics = evaluate_hydrostatics(integrate_wetted_mesh(hull.mesh), lc, hull.z_keel, input.environment);
  input.gyration = lc.gyration;
  for (int i = 0; i < 100; ++i) input.omega.push_back(2.0 + 12.0 * i / 99.0);
  for (int i = 0; i < 13; ++i) input.headings.push_back(i * std::numbers::pi / 12.0);
  input.speeds = std::move(speeds);
  return input;
}

}  // namespace seastrip::benchmarks
