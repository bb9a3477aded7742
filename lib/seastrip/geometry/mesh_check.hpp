#pragma once
// What every mesh must be before any geometry runs on it, whichever reader
// made it (assimp, the panel formats, the lofting of an offset table): at
// least one triangle, every vertex index in range, every coordinate finite
// and within 100 km of the origin (beyond that a number is a wrong unit, and
// squared extents would overflow). repair() checks it first; the readers
// check it too, to name the file.

#include "seastrip/geometry/mesh.hpp"

namespace seastrip {

// Throws GeometryError naming the first triangle or vertex that is not so.
void check_mesh(const TriangleMesh& mesh);

}  // namespace seastrip
