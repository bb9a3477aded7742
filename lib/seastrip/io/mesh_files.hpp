#pragma once
// Triangle meshes from and to files: any format assimp reads or writes, and
// the panel-code formats of mesh_formats.hpp, chosen by the file's extension.

#include <filesystem>
#include <string>

#include "seastrip/geometry/mesh.hpp"

namespace seastrip::io {

// Any format assimp reads (STL ascii/binary, OBJ, PLY, OFF, ...), or WAMIT
// .gdf / Nemoh .dat (mesh_formats.hpp); coordinates multiplied by `scale`.
// Not yet repaired, but checked (check_mesh: indices in range, finite
// coordinates). Throws InputError naming the file.
TriangleMesh read_mesh(const std::filesystem::path& path, double scale = 1.0);

// The same from a file's bytes: `extension` (".stl", ".ply", ".gdf", ...)
// chooses the format as the file name would, `source` names it in errors.
TriangleMesh parse_mesh(const std::string& bytes, const std::string& extension, const std::string& source,
                        double scale = 1.0);

// Writes a mesh through assimp's exporters; the format follows the extension:
// .stl (binary), .obj, .ply. Atomic (staged_files.hpp).
void write_mesh(const std::filesystem::path& path, const TriangleMesh& mesh);

}  // namespace seastrip::io
