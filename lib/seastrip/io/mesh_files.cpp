#include "seastrip/io/mesh_files.hpp"

#include <assimp/Exporter.hpp>
#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <cctype>
#include <fmt/format.h>

#include "seastrip/core/error.hpp"
#include "seastrip/io/mesh_formats.hpp"
#include "seastrip/io/staged_files.hpp"

namespace seastrip::io {

TriangleMesh read_mesh(const std::filesystem::path& path, double scale) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw InputError(path.string(), "", "no such mesh file");
  if (std::filesystem::is_directory(path, ec)) throw InputError(path.string(), "", "is a directory, expected a mesh file");
  if (std::filesystem::file_size(path, ec) == 0) throw InputError(path.string(), "", "the mesh file is empty");
  if (is_panel_mesh_path(path)) return read_panel_mesh(path, scale);  // WAMIT .gdf, Nemoh .dat
  Assimp::Importer importer;
  // Triangulate polygons and bake node transforms into the vertices; vertex
  // merging and orientation are done by repair(), with our own tolerances.
  const aiScene* scene = importer.ReadFile(path.string(), aiProcess_Triangulate | aiProcess_PreTransformVertices);
  if (scene == nullptr)
    throw InputError(path.string(), "", fmt::format("cannot read the mesh: {}", importer.GetErrorString()));
  Eigen::Index nv = 0, nt = 0;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    nv += scene->mMeshes[m]->mNumVertices;
    for (unsigned f = 0; f < scene->mMeshes[m]->mNumFaces; ++f) nt += scene->mMeshes[m]->mFaces[f].mNumIndices == 3;
  }
  if (nt == 0) throw InputError(path.string(), "", "the mesh has no triangles");
  TriangleMesh mesh;
  mesh.vertices.resize(nv, 3);
  mesh.triangles.resize(nt, 3);
  Eigen::Index v0 = 0, t = 0;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* am = scene->mMeshes[m];
    for (unsigned v = 0; v < am->mNumVertices; ++v) {
      const aiVector3D& p = am->mVertices[v];
      mesh.vertices.row(v0 + v) << scale * static_cast<double>(p.x), scale * static_cast<double>(p.y),
          scale * static_cast<double>(p.z);
    }
    for (unsigned f = 0; f < am->mNumFaces; ++f) {
      const aiFace& face = am->mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines carry no surface
      for (int k = 0; k < 3; ++k) mesh.triangles(t, k) = static_cast<int>(v0 + face.mIndices[k]);
      ++t;
    }
    v0 += am->mNumVertices;
  }
  return mesh;
}

void write_mesh(const std::filesystem::path& path, const TriangleMesh& mesh) {
  std::string ext = path.extension().string();
  for (auto& ch : ext) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  const char* format = ext == ".stl" ? "stlb" : ext == ".obj" ? "objnomtl" : ext == ".ply" ? "plyb" : nullptr;
  if (format == nullptr) throw InputError(path.string(), "", "unknown mesh extension: use .stl, .obj or .ply");
  // A one-mesh scene; the scene owns (and frees) what is attached to it.
  aiScene scene;
  scene.mRootNode = new aiNode();
  scene.mMaterials = new aiMaterial*[1]{new aiMaterial()};
  scene.mNumMaterials = 1;
  scene.mMeshes = new aiMesh*[1]{new aiMesh()};
  scene.mNumMeshes = 1;
  scene.mRootNode->mMeshes = new unsigned[1]{0};
  scene.mRootNode->mNumMeshes = 1;
  aiMesh* m = scene.mMeshes[0];
  m->mPrimitiveTypes = aiPrimitiveType_TRIANGLE;
  m->mNumVertices = static_cast<unsigned>(mesh.vertex_count());
  m->mVertices = new aiVector3D[m->mNumVertices];
  for (unsigned v = 0; v < m->mNumVertices; ++v)
    m->mVertices[v] = aiVector3D(static_cast<ai_real>(mesh.vertices(v, 0)), static_cast<ai_real>(mesh.vertices(v, 1)),
                                 static_cast<ai_real>(mesh.vertices(v, 2)));
  m->mNumFaces = static_cast<unsigned>(mesh.triangle_count());
  m->mFaces = new aiFace[m->mNumFaces];
  for (unsigned f = 0; f < m->mNumFaces; ++f) {
    m->mFaces[f].mNumIndices = 3;
    m->mFaces[f].mIndices = new unsigned[3];
    for (int k = 0; k < 3; ++k) m->mFaces[f].mIndices[k] = static_cast<unsigned>(mesh.triangles(f, k));
  }
  Assimp::Exporter exporter;
  const aiExportDataBlob* blob = exporter.ExportToBlob(&scene, format);
  if (blob == nullptr) throw InputError(path.string(), "", fmt::format("cannot export the mesh: {}", exporter.GetErrorString()));
  write_file_atomically(path, std::string_view(static_cast<const char*>(blob->data), blob->size));
}

}  // namespace seastrip::io
