// Mesh import through assimp: the same closed box written by hand
// as ASCII STL, OBJ, PLY and OFF, and as binary STL by io::write_mesh, must
// read back (after repair) as one closed surface enclosing L*B*D; hull.scale
// turns a mesh in millimetres into metres; an opening below the waterline is
// an error that says where, one along or above it (a wetted-surface mesh) is not.
#include <gtest/gtest.h>

#include <array>
#include <fmt/format.h>
#include <regex>
#include <string>

#include "seastrip/core/error.hpp"
#include "seastrip/geometry/parametric.hpp"
#include "seastrip/workflow/case_file.hpp"
#include "seastrip/workflow/prepared_case.hpp"
#include "seastrip/io/mesh_files.hpp"
#include "seastrip/io/offset_files.hpp"
#include "seastrip/io/text_input.hpp"
#include "temp_dir.hpp"

namespace seastrip::io {
namespace {
using namespace seastrip::workflow;  // NOLINT: the tests read the case layer's names unqualified

using testing::TempDir;

// A box in the hull frame (keel at z = 0, x from 0 to L, y from -B/2 to B/2);
// not a power of two in any dimension, so a wrong scale or a lost face shows.
constexpr double L = 6.0, B = 3.0, D = 2.0;
constexpr double box_volume = L * B * D;

// Corner (i, j, k) in {0,1}^3 has index i + 2j + 4k.
std::array<double, 3> corner(int index, double scale = 1.0) {
  const int i = index & 1, j = (index >> 1) & 1, k = (index >> 2) & 1;
  return {scale * i * L, scale * (j - 0.5) * B, scale * k * D};
}

// The six faces as quads, counter-clockwise seen from outside.
constexpr std::array<std::array<int, 4>, 6> box_quads{{
    {0, 2, 3, 1},  // bottom, z = 0
    {4, 5, 7, 6},  // deck, z = D
    {0, 4, 6, 2},  // aft, x = 0
    {1, 3, 7, 5},  // fore, x = L
    {0, 1, 5, 4},  // starboard, y = -B/2
    {2, 6, 7, 3},  // port, y = B/2
}};

std::string ascii_stl(double scale = 1.0) {
  std::string s = "solid box\n";
  for (const auto& q : box_quads)
    for (const std::array<int, 3> tri : {std::array<int, 3>{q[0], q[1], q[2]}, std::array<int, 3>{q[0], q[2], q[3]}}) {
      s += "  facet normal 0 0 0\n    outer loop\n";
      for (int v : tri) {
        const auto p = corner(v, scale);
        s += fmt::format("      vertex {} {} {}\n", p[0], p[1], p[2]);
      }
      s += "    endloop\n  endfacet\n";
    }
  return s + "endsolid box\n";
}

std::string obj(double scale = 1.0) {
  std::string s = "# box\no box\n";
  for (int v = 0; v < 8; ++v) {
    const auto p = corner(v, scale);
    s += fmt::format("v {} {} {}\n", p[0], p[1], p[2]);
  }
  // Quads: assimp must triangulate them.
  for (const auto& q : box_quads) s += fmt::format("f {} {} {} {}\n", q[0] + 1, q[1] + 1, q[2] + 1, q[3] + 1);
  return s;
}

std::string ply() {
  std::string s =
      "ply\nformat ascii 1.0\nelement vertex 8\nproperty float x\nproperty float y\nproperty float z\n"
      "element face 6\nproperty list uchar int vertex_indices\nend_header\n";
  for (int v = 0; v < 8; ++v) {
    const auto p = corner(v);
    s += fmt::format("{} {} {}\n", p[0], p[1], p[2]);
  }
  for (const auto& q : box_quads) s += fmt::format("4 {} {} {} {}\n", q[0], q[1], q[2], q[3]);
  return s;
}

std::string off() {
  std::string s = "OFF\n8 6 0\n";
  for (int v = 0; v < 8; ++v) {
    const auto p = corner(v);
    s += fmt::format("{} {} {}\n", p[0], p[1], p[2]);
  }
  for (const auto& q : box_quads) s += fmt::format("4 {} {} {} {}\n", q[0], q[1], q[2], q[3]);
  return s;
}

// Reads, repairs and checks one file: closed, 12 triangles over 8 corners
// (coincident STL corners merged), the box's volume and extent.
void expect_closed_box(const std::filesystem::path& path, double scale = 1.0) {
  SCOPED_TRACE(path.filename().string());
  TriangleMesh mesh = read_mesh(path, scale);
  const MeshReport report = repair(mesh);
  EXPECT_TRUE(report.closed()) << report.open_boundaries.size() << " open boundaries";
  EXPECT_EQ(report.non_manifold_edges, 0);
  EXPECT_EQ(mesh.triangle_count(), 12);
  EXPECT_EQ(mesh.vertex_count(), 8);
  // The corners are exact in binary floating point except 1.5 (exact too):
  // the volume is exact to rounding of a dozen products.
  EXPECT_NEAR(enclosed_volume(mesh), box_volume, 1e-12 * box_volume);
  const Eigen::AlignedBox3d box = mesh.bounding_box();
  EXPECT_NEAR(box.sizes().x(), L, 1e-12);
  EXPECT_NEAR(box.sizes().y(), B, 1e-12);
  EXPECT_NEAR(box.sizes().z(), D, 1e-12);
}

TEST(MeshImport, AsciiStl) {
  TempDir dir;
  expect_closed_box(dir.write("box.stl", ascii_stl()));
}

TEST(MeshImport, BinaryStlFromWriteMesh) {
  TempDir dir;
  const auto path = dir / "box.stl";
  write_mesh(path, box_barge(L, B, D, 3, 2, 2));
  // Binary STL: an 80-byte header, a count, 50 bytes per triangle; not text
  // starting with "solid" (which readers would take for ASCII).
  const std::string bytes = testing::slurp(path);
  ASSERT_GT(bytes.size(), 84u);
  EXPECT_NE(bytes.substr(0, 5), "solid");
  TriangleMesh mesh = read_mesh(path);
  EXPECT_EQ(bytes.size(), 84u + 50u * static_cast<std::size_t>(mesh.triangle_count()));
  const MeshReport report = repair(mesh);
  EXPECT_TRUE(report.closed());
  EXPECT_GT(report.merged_vertices, 0) << "STL stores every corner per triangle; repair must merge them";
  EXPECT_NEAR(enclosed_volume(mesh), box_volume, 1e-12 * box_volume);

  // Many CAD exporters start a binary STL's header with "solid" too; the size
  // (84 + 50 n bytes) still says it is binary.
  std::string solid_header = bytes;
  solid_header.replace(0, 5, "solid");
  TriangleMesh again = read_mesh(dir.write("solid_header.stl", solid_header));
  EXPECT_EQ(again.triangle_count(), mesh.triangle_count());
  repair(again);
  EXPECT_NEAR(enclosed_volume(again), box_volume, 1e-12 * box_volume);
}

TEST(MeshImport, Obj) {
  TempDir dir;
  expect_closed_box(dir.write("box.obj", obj()));
}

TEST(MeshImport, Ply) {
  TempDir dir;
  expect_closed_box(dir.write("box.ply", ply()));
}

TEST(MeshImport, Off) {
  TempDir dir;
  expect_closed_box(dir.write("box.off", off()));
}

TEST(MeshImport, WriteMeshObjAndPlyReadBack) {
  TempDir dir;
  for (const char* name : {"box.obj", "box.ply"}) {
    const auto path = dir / name;
    write_mesh(path, box_barge(L, B, D, 2, 2, 2));
    TriangleMesh mesh = read_mesh(path);
    EXPECT_TRUE(repair(mesh).closed()) << name;
    EXPECT_NEAR(enclosed_volume(mesh), box_volume, 1e-9 * box_volume) << name;
  }
  EXPECT_THROW(write_mesh(dir / "box.xyz", box_barge(L, B, D)), InputError);
}

TEST(MeshImport, InwardFacingTrianglesAreTurnedOutward) {
  // The same OBJ with every face wound the other way: repair must flip the
  // whole surface, not report a negative volume.
  std::string text = "o box\n";
  for (int v = 0; v < 8; ++v) {
    const auto p = corner(v);
    text += fmt::format("v {} {} {}\n", p[0], p[1], p[2]);
  }
  for (const auto& q : box_quads) text += fmt::format("f {} {} {} {}\n", q[3] + 1, q[2] + 1, q[1] + 1, q[0] + 1);
  TempDir dir;
  TriangleMesh mesh = read_mesh(dir.write("inward.obj", text));
  EXPECT_LT(enclosed_volume(mesh), 0.0) << "the file is wound inward";
  const MeshReport report = repair(mesh);
  EXPECT_TRUE(report.closed());
  EXPECT_EQ(report.flipped_triangles, 12);
  EXPECT_NEAR(enclosed_volume(mesh), box_volume, 1e-12 * box_volume);
}

TEST(MeshImport, SeveralObjectsInOneFileAreAllRead) {
  // Two boxes side by side (a catamaran's demi-hulls), as two OBJ objects.
  std::string text;
  for (int hull = 0; hull < 2; ++hull) {
    text += fmt::format("o demi_hull_{}\n", hull);
    for (int v = 0; v < 8; ++v) {
      const auto p = corner(v);
      text += fmt::format("v {} {} {}\n", p[0], p[1] + (hull == 0 ? -2.0 : 2.0) * B, p[2]);
    }
    for (const auto& q : box_quads)
      text += fmt::format("f {} {} {} {}\n", q[0] + 1 + 8 * hull, q[1] + 1 + 8 * hull, q[2] + 1 + 8 * hull,
                          q[3] + 1 + 8 * hull);
  }
  TempDir dir;
  TriangleMesh mesh = read_mesh(dir.write("twin.obj", text));
  EXPECT_EQ(mesh.triangle_count(), 24);
  EXPECT_TRUE(repair(mesh).closed());
  EXPECT_NEAR(enclosed_volume(mesh), 2 * box_volume, 1e-12 * box_volume);
}

TEST(MeshImport, ScaleTurnsMillimetresIntoMetres) {
  TempDir dir;
  expect_closed_box(dir.write("box_mm.obj", obj(1000.0)), 0.001);
  expect_closed_box(dir.write("box_mm.stl", ascii_stl(1000.0)), 0.001);
}

TEST(MeshImport, HullScaleInACaseFile) {
  TempDir dir;
  dir.write("box_mm.obj", obj(1000.0));
  const auto case_path = dir.write("case.yaml",
                                   "hull: {mesh: box_mm.obj, scale: 0.001}\n"
                                   "loading: {draft: 1.0, kg: 1.0}\n"
                                   "analysis: {strips: 10}\n");
  const PreparedCase pc = prepare_case(read_case_file(case_path));
  EXPECT_NEAR(pc.from_mesh.volume, L * B * 1.0, 1e-9);
  EXPECT_NEAR(pc.floating.length_overall, L, 1e-12);
  EXPECT_NEAR(pc.floating.depth, D, 1e-12);
}

TEST(MeshImport, UnreadableMeshesAreInputErrorsNamingTheFile) {
  TempDir dir;
  const auto missing = dir / "missing.stl";
  const auto empty = dir.write("empty.stl", "");
  const auto junk = dir.write("junk.stl", "this is not a mesh\n");
  for (const auto& [path, words] : {std::pair{missing, "no such mesh file"}, std::pair{empty, "empty"},
                                    std::pair{junk, "cannot read the mesh"}}) {
    try {
      read_mesh(path);
      ADD_FAILURE() << path << " was read";
    } catch (const InputError& e) {
      EXPECT_EQ(e.source(), path.string());
      EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
    }
  }
  try {
    read_mesh(dir.path());
    ADD_FAILURE() << "a directory was read as a mesh";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("directory"), std::string::npos) << e.what();
  }
}

// A case file beside `mesh_name` at the given draft.
std::filesystem::path write_case(const TempDir& dir, const std::string& mesh_name, double draft) {
  return dir.write("case.yaml", fmt::format("hull: {{mesh: {}}}\nloading: {{draft: {}, kg: 1.0}}\n"
                                            "analysis: {{strips: 12}}\n",
                                            mesh_name, draft));
}

// box_barge(L, B, D, nx, ny, nz) without the triangles for which `drop` is true.
template <class Drop>
TriangleMesh box_without(int nx, int ny, int nz, Drop drop) {
  const TriangleMesh box = box_barge(L, B, D, nx, ny, nz);
  std::vector<int> keep;
  for (Eigen::Index t = 0; t < box.triangle_count(); ++t) {
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    for (int k = 0; k < 3; ++k) c += box.vertex(box.triangles(t, k)) / 3.0;
    if (!drop(c)) keep.push_back(static_cast<int>(t));
  }
  TriangleMesh out;
  out.vertices = box.vertices;
  out.triangles.resize(static_cast<Eigen::Index>(keep.size()), 3);
  for (std::size_t i = 0; i < keep.size(); ++i) out.triangles.row(static_cast<Eigen::Index>(i)) = box.triangles.row(keep[i]);
  EXPECT_LT(out.triangle_count(), box.triangle_count()) << "nothing was dropped";
  return out;
}

TEST(OpenMesh, HoleInTheBottomSaysWhere) {
  TempDir dir;
  // Bottom panels are L/6 = 1 m by B/2 = 1.5 m; drop the panel(s) over
  // 3 < x < 4 on the port side: a hole of 1 x 1.5 m, far above the gap
  // tolerance (1e-3 of the diagonal), centred at hull-frame x = 3.5, y = 0.75.
  write_mesh(dir / "holed.stl", box_without(6, 2, 2, [](const Eigen::Vector3d& c) {
               return c.z() < 1e-9 && c.x() > 3.0 && c.x() < 4.0 && c.y() > 0.0;
             }));
  const auto case_path = write_case(dir, "holed.stl", 1.0);
  try {
    prepare_case(read_case_file(case_path));
    FAIL() << "a hull with a hole in the bottom was accepted";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_EQ(e.source(), (dir / "holed.stl").string());
    EXPECT_NE(what.find("open below the waterline"), std::string::npos) << what;
    // Where: the edge count and the perimeter 2 (1 + 1.5) = 5 m of the hole,
    // centred at body-frame x = 3.5 - L/2, y = 0.75, z = -draft. (The count
    // depends on how box_barge splits its panels; a rectangle needs 4 at least.)
    std::smatch m;
    ASSERT_TRUE(std::regex_search(what, m, std::regex("([0-9]+) open edges"))) << what;
    EXPECT_GE(std::stoi(m[1].str()), 4) << what;
    EXPECT_NE(what.find("length 5 m"), std::string::npos) << what;
    EXPECT_NE(what.find("x = 0.5,"), std::string::npos) << what;
    EXPECT_NE(what.find("y = 0.75,"), std::string::npos) << what;
    EXPECT_NE(what.find("z = -1 m"), std::string::npos) << what;
  }
}

TEST(OpenMesh, WettedSurfaceMeshWithoutDeckIsAccepted) {
  TempDir dir;
  write_mesh(dir / "no_deck.stl", box_without(6, 2, 2, [](const Eigen::Vector3d& c) { return c.z() > D - 1e-9; }));
  // Floating up to the opening (draft = depth) and below it.
  for (const double draft : {D, 0.5 * D}) {
    SCOPED_TRACE(draft);
    const PreparedCase pc = prepare_case(read_case_file(write_case(dir, "no_deck.stl", draft)));
    EXPECT_FALSE(pc.hull.report.closed()) << "the deck opening must be reported, not silently filled";
    EXPECT_NEAR(pc.from_mesh.volume, L * B * draft, 1e-9 * L * B * D);
    EXPECT_NEAR(pc.from_mesh.waterplane_area, L * B, 1e-9 * L * B);
    EXPECT_NEAR(pc.from_mesh.kb, 0.5 * draft, 1e-9);
    EXPECT_NEAR(pc.from_strips.volume, L * B * draft, 1e-9 * L * B * D);
  }
}

TEST(OpenMesh, OpenSideBelowTheWaterlineIsAnError) {
  // The same deck-less box floated by only half its depth is fine; a box open at
  // its fore end from keel to deck is open below any waterline.
  TempDir dir;
  write_mesh(dir / "no_bow.stl", box_without(6, 2, 2, [](const Eigen::Vector3d& c) { return c.x() > L - 1e-9; }));
  EXPECT_THROW(prepare_case(read_case_file(write_case(dir, "no_bow.stl", 0.5 * D))), InputError);
}

TEST(BadMesh, NanAndInfCoordinatesNameTheFileAndVertex) {
  TempDir dir;
  for (const char* bad : {"nan", "inf", "-inf"}) {
    SCOPED_TRACE(bad);
    std::string stl = ascii_stl();
    // Replace the first coordinate of the 5th vertex line.
    std::size_t pos = 0;
    for (int i = 0; i < 5; ++i) pos = stl.find("vertex ", pos) + 7;
    stl.replace(pos, stl.find(' ', pos) - pos, bad);
    dir.write("bad.stl", stl);
    try {
      prepare_case(read_case_file(write_case(dir, "bad.stl", 1.0)));
      FAIL() << "a mesh with " << bad << " was accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(e.source(), (dir / "bad.stl").string());
      EXPECT_NE(std::string(e.what()).find("non-finite coordinate"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("vertex 4"), std::string::npos) << e.what();
    }
  }
}

TEST(BadMesh, NanInObjOffAndPly) {
  // Every text reader must pass the NaN through (not read it as 0) for repair
  // to refuse it. The vertex number in the message is assimp's, which for OBJ
  // is not the file's, so only the words are checked here.
  TempDir dir;
  const std::pair<const char*, std::string> files[] = {{"bad.obj", obj()}, {"bad.off", off()}, {"bad.ply", ply()}};
  for (const auto& [name, good] : files) {
    SCOPED_TRACE(name);
    std::string text = good;
    // The x of corner 1 is L = 6, the only "6 " at the start of a coordinate triple.
    const auto pos = text.find("\n6 ");
    const auto vpos = text.find("v 6 ");
    ASSERT_TRUE(pos != std::string::npos || vpos != std::string::npos);
    if (vpos != std::string::npos)
      text.replace(vpos, 3, "v nan");
    else
      text.replace(pos + 1, 1, "nan");
    dir.write(name, text);
    try {
      prepare_case(read_case_file(write_case(dir, name, 1.0)));
      FAIL() << "NaN accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(e.source(), (dir / name).string());
      EXPECT_NE(std::string(e.what()).find("non-finite coordinate (nan"), std::string::npos) << e.what();
    }
  }
}

TEST(BadMesh, EmptyMeshFileThroughACase) {
  TempDir dir;
  dir.write("empty.obj", "");
  EXPECT_THROW(prepare_case(read_case_file(write_case(dir, "empty.obj", 1.0))), InputError);
  // A file with vertices but no faces has no surface either.
  dir.write("points.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n");
  EXPECT_THROW(prepare_case(read_case_file(write_case(dir, "points.obj", 1.0))), InputError);
}

}  // namespace
}  // namespace seastrip::io
