#pragma once
// Offset tables: seastrip's own format and PDStrip's, read into the
// geometry's OffsetTable (lofted into a mesh by geometry/offsets.hpp).

#include <string>

#include "seastrip/geometry/offsets.hpp"

namespace seastrip::io {

// The seastrip offset format (documented in README "Offset tables"):
//   # comments
//   seastrip-offsets 1
//   station <x>
//   <height above base> <half-breadth>     one line per point, keel to deck
//   piece                                  (optional) starts another piece of the same station
//   station <x>
//   ...
OffsetTable parse_seastrip_offsets(const std::string& text, const std::string& source, double scale = 1.0);
std::string format_seastrip_offsets(const OffsetTable& table, const std::string& comment);

// PDStrip's offset file (whitespace-separated, Fortran list style):
//   nse sym draft
//   then per section:  x nof ngap [gap indices]
//                      y(1..nof)
//                      z(1..nof)
// sym = t/f (.true./T/...); y to port, z up from the base. With sym, the points
// are the port half from the keel up; without, the whole contour. A gap index
// i splits the contour between points i and i+1 (separate pieces).
struct PdstripOffsets {
  OffsetTable table;
  double draft = 0.0;
  bool symmetric = true;
};
PdstripOffsets parse_pdstrip_offsets(const std::string& text, const std::string& source, double scale = 1.0);

}  // namespace seastrip::io
