#pragma once
// A case made ready to run: its hull read and repaired, floated at the
// loading condition, checked for openings below water, sliced into strips,
// and its hydrostatics by the mesh and by the strips. What every job of a
// case starts from (hydrostatics, sections, coefficients, RAOs, exports...).

#include <string>
#include <vector>

#include "seastrip/geometry/hull.hpp"
#include "seastrip/geometry/hydrostatics.hpp"
#include "seastrip/geometry/mesh.hpp"
#include "seastrip/geometry/slicer.hpp"
#include "seastrip/motion/seakeeping.hpp"
#include "seastrip/workflow/case_file.hpp"

namespace seastrip::workflow {

struct LoadedHull {
  TriangleMesh mesh;  // hull frame, repaired
  MeshReport report;
  std::string source;  // file it came from
};

// The hull of a case from its mesh or offset file. Throws InputError naming the file.
LoadedHull load_hull(const HullSource& source);

// Everything the jobs need from the geometry of a case.
struct PreparedCase {
  CaseFile case_file;
  LoadedHull hull;
  FloatingHull floating;
  std::vector<Strip> strips;
  Hydrostatics from_mesh;    // exact for the faceted surface
  Hydrostatics from_strips;  // integrated over the strips
  std::vector<std::string> warnings;
};

// Throws InputError naming the file and the field (the case's loading, a hole
// below the waterline, a hull the slicer cannot cut).
PreparedCase prepare_case(const CaseFile& case_file);

// The seakeeping input of a prepared case (strips, hydrostatics, the case's
// frequencies, headings, speeds and points).
SeakeepingInput seakeeping_input(const PreparedCase& pc);

}  // namespace seastrip::workflow
