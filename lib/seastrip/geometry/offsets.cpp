#include "seastrip/geometry/offsets.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <fmt/format.h>

#include "seastrip/core/error.hpp"

namespace seastrip {
namespace {

using Polyline = std::vector<Point2>;

// Normalised arc-length parameter of each point, in [0, 1].
std::vector<double> arc_parameters(const Polyline& p, bool closed) {
  const std::size_t n = p.size();
  std::vector<double> s(closed ? n + 1 : n, 0.0);
  for (std::size_t i = 1; i < s.size(); ++i) s[i] = s[i - 1] + (p[i % n] - p[i - 1]).norm();
  const double total = s.back();
  for (std::size_t i = 0; i < s.size(); ++i)
    s[i] = total > 0.0 ? s[i] / total : static_cast<double>(i) / static_cast<double>(s.size() - 1);
  return s;
}

// Joins two stations' polylines by a strip of triangles that uses every given
// point of both and no others (Christiansen's "zipper": advance along the
// station whose next point has the smaller normalised arc length). Each station
// keeps exactly its own points, so the strips on its two sides meet without
// T-junctions, and knuckles stay where they were given. Emits triangles in the
// cyclic order (a_i, a_i+1, b_j) / (a_i, b_j+1, b_j).
template <typename Emit>
void zip(const Polyline& a, const Polyline& b, bool closed, Emit&& emit) {
  const auto sa = arc_parameters(a, closed), sb = arc_parameters(b, closed);
  const std::size_t na = sa.size(), nb = sb.size();  // closed: the first point again at s = 1
  std::size_t i = 0, j = 0;
  while (i + 1 < na || j + 1 < nb) {
    const bool advance_a = j + 1 >= nb || (i + 1 < na && sa[i + 1] <= sb[j + 1]);
    if (advance_a) {
      emit(a[i % a.size()], a[(i + 1) % a.size()], b[j % b.size()], true);
      ++i;
    } else {
      emit(a[i % a.size()], b[(j + 1) % b.size()], b[j % b.size()], false);
      ++j;
    }
  }
}

// Ear clipping of a simple polygon (counter-clockwise), written here because no
// Debian-packaged C++ library does it without pulling in CGAL. Collinear
// corners are never clipped, so points on straight edges (shared with the
// neighbouring surface) stay vertices and no T-junction forms. O(n^2), for
// end caps of a few hundred points.
std::vector<std::array<std::size_t, 3>> triangulate(const Polyline& poly) {
  std::vector<std::size_t> idx(poly.size());
  for (std::size_t i = 0; i < idx.size(); ++i) idx[i] = i;
  std::vector<std::array<std::size_t, 3>> out;
  auto cross = [&](std::size_t a, std::size_t b, std::size_t c) {
    const Point2 u = poly[b] - poly[a], v = poly[c] - poly[a];
    return u.x() * v.y() - u.y() * v.x();
  };
  double scale = 0.0;
  for (const Point2& p : poly) scale = std::max(scale, p.cwiseAbs().maxCoeff());
  const double eps = 1e-14 * scale * scale;
  std::size_t guard = 0;
  while (idx.size() > 3 && guard < 4 * poly.size() * poly.size()) {
    ++guard;
    bool clipped = false;
    for (std::size_t k = 0; k < idx.size(); ++k) {
      const std::size_t a = idx[(k + idx.size() - 1) % idx.size()], b = idx[k], c = idx[(k + 1) % idx.size()];
      if (cross(a, b, c) <= eps) continue;  // reflex or straight: not an ear
      bool inside = false;
      for (std::size_t m : idx) {
        if (m == a || m == b || m == c) continue;
        if (cross(a, b, m) >= -eps && cross(b, c, m) >= -eps && cross(c, a, m) >= -eps) {
          inside = true;
          break;
        }
      }
      if (inside) continue;
      out.push_back({a, b, c});
      idx.erase(idx.begin() + static_cast<std::ptrdiff_t>(k));
      clipped = true;
      break;
    }
    if (!clipped) break;  // only straight corners left: the rest has no area
  }
  if (idx.size() == 3 && cross(idx[0], idx[1], idx[2]) > eps) out.push_back({idx[0], idx[1], idx[2]});
  return out;
}

struct MeshBuilder {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<Eigen::Vector3i> triangles;
  int add(double x, const Point2& p) {
    vertices.emplace_back(x, p.x(), p.y());
    return static_cast<int>(vertices.size()) - 1;
  }
  // The quad a-b-c-d (in this order round its outward normal), as two triangles.
  void quad(int a, int b, int c, int d) {
    triangles.emplace_back(a, b, c);
    triangles.emplace_back(a, c, d);
  }
  TriangleMesh mesh() const {
    TriangleMesh m;
    m.vertices.resize(static_cast<Eigen::Index>(vertices.size()), 3);
    for (std::size_t i = 0; i < vertices.size(); ++i) m.vertices.row(static_cast<Eigen::Index>(i)) = vertices[i].transpose();
    m.triangles.resize(static_cast<Eigen::Index>(triangles.size()), 3);
    for (std::size_t i = 0; i < triangles.size(); ++i) m.triangles.row(static_cast<Eigen::Index>(i)) = triangles[i].transpose();
    return m;
  }
};

Point2 mirror(const Point2& p) { return Point2(-p.x(), p.y()); }

void check_station(const OffsetStation& st, std::size_t index) {
  auto where = [&] { return fmt::format("station {} (x = {} m)", index + 1, st.x); };
  if (!std::isfinite(st.x)) throw GeometryError(fmt::format("{}: x is not finite", where()));
  if (st.half_pieces.empty() && st.full_pieces.empty()) throw GeometryError(fmt::format("{}: no points", where()));
  for (const auto& piece : st.half_pieces) {
    if (piece.size() < 2) throw GeometryError(fmt::format("{}: a piece needs at least two points", where()));
    for (const Point2& p : piece) {
      if (!p.allFinite()) throw GeometryError(fmt::format("{}: a point is not finite", where()));
      if (p.x() < 0.0)
        throw GeometryError(fmt::format("{}: half-breadth {} m is negative (give the port half, y >= 0)", where(), p.x()));
    }
  }
  for (const auto& piece : st.full_pieces) {
    if (piece.size() < 3) throw GeometryError(fmt::format("{}: a full contour needs at least three points", where()));
    for (const Point2& p : piece)
      if (!p.allFinite()) throw GeometryError(fmt::format("{}: a point is not finite", where()));
  }
}

// Signed area of a closed polygon (positive counter-clockwise).
double signed_area(const Polyline& p) {
  double a = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Point2& u = p[i];
    const Point2& v = p[(i + 1) % p.size()];
    a += 0.5 * (u.x() * v.y() - v.x() * u.y());
  }
  return a;
}

}  // namespace

TriangleMesh loft(const OffsetTable& table) {
  const auto& st = table.stations;
  if (st.size() < 2) throw GeometryError(fmt::format("an offset table needs at least two stations, got {}", st.size()));
  for (std::size_t i = 0; i < st.size(); ++i) {
    check_station(st[i], i);
    if (i > 0 && !(st[i].x > st[i - 1].x))
      throw GeometryError(fmt::format("station {} (x = {} m) does not lie forward of station {} (x = {} m)", i + 1,
                                      st[i].x, i, st[i - 1].x));
    if (i > 0 && (st[i].half_pieces.size() != st[i - 1].half_pieces.size() ||
                  st[i].full_pieces.size() != st[i - 1].full_pieces.size()))
      throw GeometryError(fmt::format("stations {} and {} have different numbers of pieces ({} and {}); lofting needs "
                                      "them equal",
                                      i, i + 1, st[i - 1].half_pieces.size() + st[i - 1].full_pieces.size(),
                                      st[i].half_pieces.size() + st[i].full_pieces.size()));
  }
  MeshBuilder mb;
  for (std::size_t i = 0; i + 1 < st.size(); ++i) {
    const double xa = st[i].x, xb = st[i + 1].x;
    // Port half pieces, keel to deck, mirrored to starboard. Quads run
    // counter-clockwise seen from outside: on the port side up the station,
    // then forward ((z) x (x) = +y), mirrored on starboard.
    for (std::size_t k = 0; k < st[i].half_pieces.size(); ++k) {
      const Polyline& a = st[i].half_pieces[k];
      const Polyline& b = st[i + 1].half_pieces[k];
      zip(a, b, false, [&](const Point2& p, const Point2& q, const Point2& r, bool q_on_a) {
        // (p, q, r) runs a_i -> (a_i+1 | b_j+1) -> b_j: up the station, then aft,
        // which seen from port is counter-clockwise. Mirrored, it reverses.
        // A triangle lying in the centreplane (a pointed end or keel meeting
        // y = 0 over several points) would appear twice, once per side, with
        // opposite normals: the two cancel, so neither is made.
        if (p.x() == 0.0 && q.x() == 0.0 && r.x() == 0.0) return;
        const double xq = q_on_a ? xa : xb;
        const double xr = xb;
        mb.triangles.emplace_back(mb.add(xa, p), mb.add(xq, q), mb.add(xr, r));
        mb.triangles.emplace_back(mb.add(xa, mirror(p)), mb.add(xr, mirror(r)), mb.add(xq, mirror(q)));
      });
      // Deck (top points joined across the centreplane) and flat bottom (if the
      // piece starts off the centreplane).
      const Point2 ta = a.back(), tb = b.back();
      mb.quad(mb.add(xa, ta), mb.add(xa, mirror(ta)), mb.add(xb, mirror(tb)), mb.add(xb, tb));
      const Point2 ka = a.front(), kb = b.front();
      mb.quad(mb.add(xa, ka), mb.add(xb, kb), mb.add(xb, mirror(kb)), mb.add(xa, mirror(ka)));
    }
    for (std::size_t k = 0; k < st[i].full_pieces.size(); ++k) {
      Polyline a = st[i].full_pieces[k], b = st[i + 1].full_pieces[k];
      if (signed_area(a) < 0.0) std::reverse(a.begin(), a.end());
      if (signed_area(b) < 0.0) std::reverse(b.begin(), b.end());
      zip(a, b, true, [&](const Point2& p, const Point2& q, const Point2& r, bool q_on_a) {
        // Counter-clockwise in (y, z) runs like the port half going up.
        mb.triangles.emplace_back(mb.add(xa, p), mb.add(q_on_a ? xa : xb, q), mb.add(xb, r));
      });
    }
  }
  // End caps, facing aft at the first station and forward at the last: each
  // piece closed through its mirror (or as given) and ear-clipped.
  for (const bool aft : {true, false}) {
    const OffsetStation& s = aft ? st.front() : st.back();
    std::vector<Polyline> loops;
    for (const auto& piece : s.half_pieces) {
      Polyline loop;  // counter-clockwise: starboard deck, down to the keel, up the port side
      for (auto it = piece.rbegin(); it != piece.rend(); ++it)
        if (it->x() > 0.0) loop.push_back(mirror(*it));
      loop.insert(loop.end(), piece.begin(), piece.end());
      loops.push_back(std::move(loop));
    }
    for (Polyline piece : s.full_pieces) {
      if (signed_area(piece) < 0.0) std::reverse(piece.begin(), piece.end());
      loops.push_back(std::move(piece));
    }
    for (const Polyline& loop : loops) {
      if (std::abs(signed_area(loop)) == 0.0) continue;  // a pointed end: nothing to close
      for (const auto& t : triangulate(loop)) {
        const int p0 = mb.add(s.x, loop[t[0]]), p1 = mb.add(s.x, loop[t[1]]), p2 = mb.add(s.x, loop[t[2]]);
        if (aft)
          mb.triangles.emplace_back(p0, p2, p1);
        else
          mb.triangles.emplace_back(p0, p1, p2);
      }
    }
  }
  TriangleMesh mesh = mb.mesh();
  RepairOptions options;
  options.merge_tolerance = 1e-10;
  options.gap_tolerance = 0.0;
  repair(mesh, options);
  return mesh;
}

}  // namespace seastrip
