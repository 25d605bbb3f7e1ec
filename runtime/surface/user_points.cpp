#include "surface/user_points.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <set>
#include <utility>

#include "csg/parse_error.h"
#include "edges/find_edges.h"
#include "surface/faces.h"

namespace mg::surface {
namespace {

using csg::Vec3;

Vec3 at(const Mesh& m, Index i) {
  const mg::Vec3& p = m.point(i);
  return Vec3(p[0], p[1], p[2]);
}

Vec3 normal(const Mesh& m, const std::array<Index, 3>& v) {
  return (at(m, v[1]) - at(m, v[0])).cross(at(m, v[2]) - at(m, v[0]));
}

// Barycentric coordinates of p projected onto the plane of triangle v.
std::array<double, 3> barycentric(const Mesh& m, const std::array<Index, 3>& v, const Vec3& p) {
  const Vec3 n = normal(m, v);
  const double a2 = n.squaredNorm();
  std::array<double, 3> l{};
  for (int k = 0; k < 3; ++k) {
    const Vec3 b = at(m, v[(k + 1) % 3]), c = at(m, v[(k + 2) % 3]);
    l[k] = (c - b).cross(p - b).dot(n) / a2;
  }
  return l;
}

// Whether every triangle is positive against the normal n (of the one they
// replace): the split keeps the surface an oriented, embedded fan.
bool positive(const Mesh& m, const std::vector<std::array<Index, 3>>& ts, const Vec3& n) {
  for (const auto& t : ts)
    if (!(normal(m, t).dot(n) > 1e-12 * n.squaredNorm())) return false;
  return true;
}

}  // namespace

std::string insert_user_points(const csg::Geometry& g, Mesh& m, std::vector<char>& point_kind) {
  const double scale = edges::geometry_scale(g);
  const double tol = 1e-9 * scale;
  std::set<std::pair<Index, Index>> segment_edges;
  for (const Segment& s : m.segments()) segment_edges.insert(std::minmax(s.v[0], s.v[1]));
  for (const csg::UserPoint& up : g.points) {
    if (up.tlo >= 0) continue;
    const Vec3 p = up.p;
    // Already a vertex (a special point, or an edge point: edge_sizes.h).
    bool done = false;
    for (Index i = 0; i < m.num_points() && !done; ++i)
      if ((at(m, i) - p).norm() <= tol) {
        point_kind[size_t(i)] = kVertexPoint;
        done = true;
      }
    if (done) continue;
    // The triangle holding p: on its face's surface, p projected inside it
    // (best by its smallest barycentric coordinate), near its plane.
    Index best = -1;
    double best_l = -1e-9;
    std::array<double, 3> bl{};
    for (Index t = 0; t < m.num_triangles(); ++t) {
      const Triangle& tr = m.triangle(t);
      const csg::Surface& s = g.surface(m.face_descriptor(tr.face).surface);
      const double gn = s.gradient(p).norm();
      if (!(gn > 0) || std::abs(s.value(p)) / gn > tol) continue;
      const Vec3 n = normal(m, tr.v);
      const double diam = std::max({(at(m, tr.v[0]) - at(m, tr.v[1])).norm(), (at(m, tr.v[1]) - at(m, tr.v[2])).norm(),
                                    (at(m, tr.v[2]) - at(m, tr.v[0])).norm()});
      if (std::abs((p - at(m, tr.v[0])).dot(n.normalized())) > 0.5 * diam) continue;
      const std::array<double, 3> l = barycentric(m, tr.v, p);
      const double lmin = std::min({l[0], l[1], l[2]});
      if (lmin > best_l) {
        best_l = lmin;
        best = t;
        bl = l;
      }
    }
    if (best < 0) {
      char msg[160];
      std::snprintf(msg, sizeof msg, "point (%g, %g, %g) is on no face of the surface mesh", p[0], p[1], p[2]);
      return csg::format_error(g.file, up.loc, msg);
    }
    const Triangle tr = m.triangle(best);
    const Vec3 n = normal(m, tr.v);
    // Near a corner that is a face point: that point moves onto p (the
    // improvement then evens its star out).
    const int kmax = static_cast<int>(std::max_element(bl.begin(), bl.end()) - bl.begin());
    const Index corner = tr.v[size_t(kmax)];
    if (bl[size_t(kmax)] > 0.8 && point_kind[size_t(corner)] == kFacePoint) {
      std::vector<std::pair<std::array<Index, 3>, Vec3>> star;  // with their normals before
      for (const Triangle& t : m.triangles())
        if (std::find(t.v.begin(), t.v.end(), corner) != t.v.end()) star.push_back({t.v, normal(m, t.v)});
      const mg::Vec3 old = m.point(corner);
      m.point(corner) = {p[0], p[1], p[2]};
      bool ok = true;
      for (const auto& [v, n0] : star) ok = ok && positive(m, {v}, n0);
      if (ok) {
        point_kind[size_t(corner)] = kVertexPoint;
        continue;
      }
      m.point(corner) = old;
    }
    const Index np = m.add_point({p[0], p[1], p[2]});
    point_kind.push_back(kVertexPoint);
    // Near the edge opposite corner k (not a segment): split it and the
    // neighbour across it, so that no sliver is made.
    const int kmin = static_cast<int>(std::min_element(bl.begin(), bl.end()) - bl.begin());
    const Index a = tr.v[size_t(kmin)], b = tr.v[size_t(kmin + 1) % 3], c = tr.v[size_t(kmin + 2) % 3];
    if (bl[size_t(kmin)] < 0.15 && !segment_edges.count(std::minmax(b, c))) {
      Index other = -1;
      Index d = -1;
      for (Index t = 0; t < m.num_triangles() && other < 0; ++t) {
        const Triangle& o = m.triangle(t);
        for (int k = 0; k < 3; ++k)
          if (o.v[size_t(k)] == c && o.v[size_t(k + 1) % 3] == b && o.face == tr.face) {
            other = t;
            d = o.v[size_t(k + 2) % 3];
          }
      }
      if (other >= 0) {
        const std::vector<std::array<Index, 3>> ts = {{a, b, np}, {a, np, c}, {c, np, d}, {np, b, d}};
        if (positive(m, {ts[0], ts[1]}, n) && positive(m, {ts[2], ts[3]}, normal(m, m.triangle(other).v))) {
          m.triangle(best).v = ts[0];
          m.triangle(other).v = ts[2];
          Triangle t1 = tr, t2 = tr;
          t1.v = ts[1];
          t2.v = ts[3];
          m.add_triangle(t1);
          m.add_triangle(t2);
          continue;
        }
      }
    }
    // Into three.
    const std::vector<std::array<Index, 3>> ts = {{tr.v[0], tr.v[1], np}, {tr.v[1], tr.v[2], np}, {tr.v[2], tr.v[0], np}};
    m.triangle(best).v = ts[0];
    for (int k = 1; k < 3; ++k) {
      Triangle t = tr;
      t.v = ts[size_t(k)];
      m.add_triangle(t);
    }
  }
  return {};
}

}  // namespace mg::surface
