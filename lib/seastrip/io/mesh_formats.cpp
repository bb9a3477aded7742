// WAMIT .gdf and Nemoh .dat meshes; formats in mesh_formats.hpp.
#include "seastrip/io/mesh_formats.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <fmt/format.h>
#include <map>
#include <sstream>
#include <vector>

#include "seastrip/core/error.hpp"
#include "seastrip/io/staged_files.hpp"
#include "seastrip/io/text_input.hpp"

namespace seastrip::io {
namespace {

using Vec3 = Eigen::Vector3d;

std::string lower_extension(const std::filesystem::path& p) {
  std::string ext = p.extension().string();
  for (auto& ch : ext) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  return ext;
}

// Numbers of a text with the line each came from (Fortran 'D' exponents read as 'E').
struct Number {
  double value;
  int line;
};

std::vector<std::vector<std::string>> lines_of(const std::string& text) {
  std::vector<std::vector<std::string>> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    std::istringstream words(line);
    std::vector<std::string> w;
    for (std::string s; words >> s;) w.push_back(s);
    out.push_back(std::move(w));
  }
  return out;
}

// Builds the mesh from polygons of 3 or 4 vertices, dropping a repeated
// vertex (WAMIT's and Nemoh's triangles) and splitting quadrilaterals along
// the 0-2 diagonal.
struct MeshBuilder {
  std::vector<Vec3> vertices;
  std::vector<std::array<int, 3>> triangles;

  void polygon(std::vector<Vec3> p) {
    std::vector<Vec3> q;
    for (const Vec3& v : p)
      if (q.empty() || (v - q.back()).norm() > 0.0) q.push_back(v);
    while (q.size() > 1 && (q.front() - q.back()).norm() == 0.0) q.pop_back();
    if (q.size() < 3) return;  // a degenerate panel carries no surface
    const int base = static_cast<int>(vertices.size());
    for (const Vec3& v : q) vertices.push_back(v);
    for (std::size_t k = 1; k + 1 < q.size(); ++k)
      triangles.push_back({base, base + static_cast<int>(k), base + static_cast<int>(k) + 1});
  }

  TriangleMesh mesh(const std::string& source) const {
    if (triangles.empty()) throw InputError(source, "", "the mesh has no panels");
    TriangleMesh m;
    m.vertices.resize(static_cast<Eigen::Index>(vertices.size()), 3);
    for (std::size_t i = 0; i < vertices.size(); ++i) m.vertices.row(static_cast<Eigen::Index>(i)) = vertices[i].transpose();
    m.triangles.resize(static_cast<Eigen::Index>(triangles.size()), 3);
    for (std::size_t i = 0; i < triangles.size(); ++i)
      for (int k = 0; k < 3; ++k) m.triangles(static_cast<Eigen::Index>(i), k) = triangles[i][static_cast<std::size_t>(k)];
    return m;
  }
};

// Mirror images of every polygon for a file that holds part of a symmetric
// body: x -> -x and/or y -> -y, vertex order reversed so the normals still
// point out of the body.
std::vector<std::vector<Vec3>> with_mirrors(std::vector<std::vector<Vec3>> polys, bool about_x0, bool about_y0) {
  auto mirrored = [](const std::vector<std::vector<Vec3>>& in, int axis) {
    std::vector<std::vector<Vec3>> out = in;
    for (auto& p : out) {
      for (auto& v : p) v(axis) = -v(axis);
      std::reverse(p.begin(), p.end());
    }
    return out;
  };
  if (about_x0) {
    auto m = mirrored(polys, 0);
    polys.insert(polys.end(), m.begin(), m.end());
  }
  if (about_y0) {
    auto m = mirrored(polys, 1);
    polys.insert(polys.end(), m.begin(), m.end());
  }
  return polys;
}

TriangleMesh build(const std::vector<std::vector<Vec3>>& polys, const std::string& source) {
  MeshBuilder b;
  for (const auto& p : polys) b.polygon(p);
  return b.mesh(source);
}

std::string coordinate(double v) { return fmt::format(" {: .10g}", v); }

}  // namespace

TriangleMesh parse_gdf(const std::string& text, const std::string& source, double scale) {
  const auto lines = lines_of(text);
  if (lines.size() < 4) throw InputError(source, "", "a .gdf file needs a title, ULEN GRAV, ISX ISY and NPAN lines");
  auto field = [&](std::size_t line, std::size_t k, const char* what) {
    if (lines[line].size() <= k)
      throw InputError(source, fmt::format("line {}", line + 1), fmt::format("expected {}", what));
    return parse_number(lines[line][k], source, static_cast<int>(line + 1), what);
  };
  field(1, 0, "ULEN");
  const double isx = field(2, 0, "ISX"), isy = field(2, 1, "ISY");
  const double npan = field(3, 0, "NPAN");
  if (npan < 1 || npan != std::floor(npan) || npan > 1e8)
    throw InputError(source, "line 4", fmt::format("expected the panel count NPAN >= 1, got {}", lines[3][0]));
  std::vector<Number> numbers;
  for (std::size_t l = 4; l < lines.size(); ++l)
    for (const auto& w : lines[l]) numbers.push_back({parse_number(w, source, static_cast<int>(l + 1), "vertex coordinate"), static_cast<int>(l + 1)});
  const auto n = static_cast<std::size_t>(npan);
  if (numbers.size() != 12 * n)
    throw InputError(source, "",
                     fmt::format("NPAN = {} panels need {} coordinates after line 4, found {}", n, 12 * n, numbers.size()));
  std::vector<std::vector<Vec3>> polys(n);
  for (std::size_t p = 0; p < n; ++p)
    for (std::size_t v = 0; v < 4; ++v) {
      const std::size_t k = 12 * p + 3 * v;
      polys[p].emplace_back(scale * numbers[k].value, scale * numbers[k + 1].value, scale * numbers[k + 2].value);
    }
  return build(with_mirrors(std::move(polys), isx == 1.0, isy == 1.0), source);
}

TriangleMesh parse_nemoh_mesh(const std::string& text, const std::string& source, double scale) {
  const auto lines = lines_of(text);
  std::size_t l = 0;
  while (l < lines.size() && lines[l].empty()) ++l;
  if (l >= lines.size() || lines[l].size() < 2)
    throw InputError(source, "", "a Nemoh mesh starts with the line '2 ISYM'");
  const double isym = parse_number(lines[l][1], source, static_cast<int>(l + 1), "ISYM");
  std::map<long, Vec3> vertices;
  bool ended = false;
  for (++l; l < lines.size(); ++l) {
    if (lines[l].empty()) continue;
    const int line = static_cast<int>(l + 1);
    if (lines[l].size() < 4) throw InputError(source, fmt::format("line {}", line), "expected 'id x y z'");
    const double id = parse_number(lines[l][0], source, line, "vertex id");
    if (id == 0) {
      ended = true;
      ++l;
      break;
    }
    vertices[std::lround(id)] = scale * Vec3(parse_number(lines[l][1], source, line, "x"), parse_number(lines[l][2], source, line, "y"),
                                             parse_number(lines[l][3], source, line, "z"));
  }
  if (!ended) throw InputError(source, "", "the vertex list has no end line '0 0. 0. 0.'");
  std::vector<std::vector<Vec3>> polys;
  ended = false;
  for (; l < lines.size(); ++l) {
    if (lines[l].empty()) continue;
    const int line = static_cast<int>(l + 1);
    if (lines[l].size() < 4) throw InputError(source, fmt::format("line {}", line), "expected a panel 'i j k l'");
    std::vector<Vec3> p;
    bool zero = true;
    for (std::size_t k = 0; k < 4; ++k) {
      const long id = std::lround(parse_number(lines[l][k], source, line, "vertex id"));
      zero &= id == 0;
      const auto it = vertices.find(id);
      if (id != 0 && it == vertices.end())
        throw InputError(source, fmt::format("line {}", line), fmt::format("panel refers to vertex {}, which is not listed", id));
      if (it != vertices.end()) p.push_back(it->second);
    }
    if (zero) {
      ended = true;
      break;
    }
    polys.push_back(std::move(p));
  }
  if (!ended) throw InputError(source, "", "the panel list has no end line '0 0 0 0'");
  return build(with_mirrors(std::move(polys), false, isym == 1.0), source);
}

std::string format_gdf(const TriangleMesh& mesh, const std::string& title, double ulen, double g) {
  std::string t = title;
  for (auto& ch : t)
    if (ch == '\n' || ch == '\r') ch = ' ';
  std::string out = t + "\n";
  out += fmt::format(" {:.10g} {:.10g}   ULEN GRAV\n 0 0   ISX ISY\n {}   NPAN\n", ulen, g, mesh.triangle_count());
  for (Eigen::Index f = 0; f < mesh.triangle_count(); ++f)
    for (int k : {0, 1, 2, 2}) {
      const Vec3 v = mesh.vertex(mesh.triangles(f, k));
      out += coordinate(v.x()) + coordinate(v.y()) + coordinate(v.z()) + "\n";
    }
  return out;
}

std::string format_nemoh_mesh(const TriangleMesh& mesh) {
  std::string out = "2 0\n";
  for (Eigen::Index v = 0; v < mesh.vertex_count(); ++v)
    out += fmt::format("{}", v + 1) + coordinate(mesh.vertices(v, 0)) + coordinate(mesh.vertices(v, 1)) +
           coordinate(mesh.vertices(v, 2)) + "\n";
  out += "0 0. 0. 0.\n";
  for (Eigen::Index f = 0; f < mesh.triangle_count(); ++f)
    out += fmt::format("{} {} {} {}\n", mesh.triangles(f, 0) + 1, mesh.triangles(f, 1) + 1, mesh.triangles(f, 2) + 1,
                       mesh.triangles(f, 2) + 1);
  out += "0 0 0 0\n";
  return out;
}

TriangleMesh wetted_surface(const TriangleMesh& body_mesh) {
  // Sutherland-Hodgman against the half-space z <= 0, one triangle at a time.
  MeshBuilder b;
  for (Eigen::Index f = 0; f < body_mesh.triangle_count(); ++f) {
    std::array<Vec3, 3> t;
    for (int k = 0; k < 3; ++k) t[static_cast<std::size_t>(k)] = body_mesh.vertex(body_mesh.triangles(f, k));
    std::vector<Vec3> kept;
    for (std::size_t k = 0; k < 3; ++k) {
      const Vec3& a = t[k];
      const Vec3& c = t[(k + 1) % 3];
      const bool a_in = a.z() <= 0.0, c_in = c.z() <= 0.0;
      if (a_in) kept.push_back(a);
      if (a_in != c_in) {
        const double s = a.z() / (a.z() - c.z());
        Vec3 x = a + s * (c - a);
        x.z() = 0.0;
        kept.push_back(x);
      }
    }
    b.polygon(kept);
  }
  if (b.triangles.empty()) throw GeometryError("nothing of the hull is below the waterline");
  TriangleMesh m;
  m.vertices.resize(static_cast<Eigen::Index>(b.vertices.size()), 3);
  for (std::size_t i = 0; i < b.vertices.size(); ++i) m.vertices.row(static_cast<Eigen::Index>(i)) = b.vertices[i].transpose();
  m.triangles.resize(static_cast<Eigen::Index>(b.triangles.size()), 3);
  for (std::size_t i = 0; i < b.triangles.size(); ++i)
    for (int k = 0; k < 3; ++k) m.triangles(static_cast<Eigen::Index>(i), k) = b.triangles[i][static_cast<std::size_t>(k)];
  return m;
}

bool is_panel_mesh_path(const std::filesystem::path& path) {
  const std::string ext = lower_extension(path);
  return ext == ".gdf" || ext == ".dat";
}

TriangleMesh read_panel_mesh(const std::filesystem::path& path, double scale) {
  const std::string text = read_text_file(path, "mesh");
  if (text.empty()) throw InputError(path.string(), "", "the mesh file is empty");
  return lower_extension(path) == ".gdf" ? parse_gdf(text, path.string(), scale)
                                          : parse_nemoh_mesh(text, path.string(), scale);
}

void write_panel_mesh(const std::filesystem::path& path, const TriangleMesh& mesh, const std::string& title) {
  const std::string ext = lower_extension(path);
  if (ext == ".gdf")
    write_file_atomically(path, format_gdf(mesh, title));
  else if (ext == ".dat")
    write_file_atomically(path, format_nemoh_mesh(mesh));
  else
    throw InputError(path.string(), "", "unknown panel-mesh extension: use .gdf (WAMIT) or .dat (Nemoh)");
}

}  // namespace seastrip::io
