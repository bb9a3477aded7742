#pragma once
// Parametric hulls, closed triangle meshes in the hull frame (keel at z = 0,
// x from 0 at the aft end to L at the bow, y to port), used by tests and to
// make the shipped hulls/.

#include "seastrip/geometry/mesh.hpp"
#include "seastrip/geometry/offsets.hpp"

namespace seastrip {

// A rectangular box L x B x D (D the depth, keel to deck), with `nx` x `ny` x
// `nz` subdivisions of its faces (a box needs none for exact hydrostatics;
// subdivisions exercise the slicer and make panel-code meshes).
TriangleMesh box_barge(double length, double breadth, double depth, int nx = 1, int ny = 1, int nz = 1);

// The Wigley hull family. With xi = 2x/L in [-1, 1] (x from mid-length) and
// zeta = z/T in [-1, 0] (z from the waterline),
//   2y/B = (1 - zeta^2)(1 - xi^2)(1 + 0.2 xi^2) + alpha zeta^2 (1 - zeta^8)(1 - xi^2)^4
// (Journee 1992, TU Delft report 909, eq. 1; alpha = 1 for models I and II,
// alpha = 0 for III and IV); the classic Wigley is 2y/B = (1 - xi^2)(1 - zeta^2).
enum class WigleyForm { classic, journee_1, journee_2, journee_3, journee_4 };

struct WigleyParameters {
  WigleyForm form = WigleyForm::classic;
  double length = 3.0, breadth = 0.3, draft = 0.1875;
  double depth = 0.0;  // keel to deck; 0 means 1.5 x draft. Above the waterline the sides are vertical.
  int stations = 64;   // divisions along the length
  int waterlines = 24; // divisions of the draft
};

// Half-breadth y(x, z) of a Wigley form; x from mid-length, z from the waterline (z <= 0).
double wigley_half_breadth(const WigleyParameters& p, double x, double z);

TriangleMesh wigley_hull(const WigleyParameters& p);

// The Wigley form as an offset table (stations from aft to fore, keel to deck).
OffsetTable wigley_offsets(const WigleyParameters& p);

}  // namespace seastrip
