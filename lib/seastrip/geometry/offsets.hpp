#pragma once
// Offset tables: a hull given as stations, each the port half of its section
// from the keel to the deck. Lofted into a closed triangle mesh so that one
// slicer and one hydrostatics serve meshes and tables alike.

#include <vector>

#include "seastrip/geometry/mesh.hpp"
#include "seastrip/geometry/section.hpp"

namespace seastrip {

struct OffsetStation {
  double x = 0.0;  // [m], hull frame
  // Pieces of the station, each a polyline of (y = half-breadth >= 0, z = height
  // above the base) points from the keel (or the piece's lowest point) to the
  // deck. Straight lines join the points, so knuckles stay where they are given.
  // A symmetric monohull has one piece; a catamaran demi-hull, for instance, is
  // given as a full (non-symmetric) piece in `full_pieces` instead.
  std::vector<std::vector<Point2>> half_pieces;
  // Pieces given round their whole contour (y of either sign), closed from the
  // last point back to the first; used by PDStrip's non-symmetric sections.
  std::vector<std::vector<Point2>> full_pieces;
};

struct OffsetTable {
  std::vector<OffsetStation> stations;  // in increasing x
};

// Lofts the table into a closed mesh: neighbouring stations are joined by
// ruled surfaces between points of equal normalised arc length (the union of
// both stations' own points, so each keeps its knuckles), mirrored to
// starboard, closed by the deck and by flat end caps where the end stations
// have area (a transom). The number of pieces may change from station to
// station: pieces are paired by the overlap of their heights (half pieces) or
// extents (full contours); a piece with no partner is born or ends half way
// between the stations, closing to a point (a bulb, a dome); a piece whose
// neighbour has several pieces one above the other is split half way up each
// gap between them and each part joined to one (a bulb and a stem that meet,
// twin pieces that merge). Throws GeometryError naming the station for fewer
// than two stations, x not increasing, a negative half-breadth, points given
// from the deck down (reversed), or pieces that cannot be paired.
TriangleMesh loft(const OffsetTable& table);

}  // namespace seastrip
