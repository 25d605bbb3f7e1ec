#include "csg/polyhedron.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

namespace mg::csg {
namespace {

using Polygon = std::vector<Vec3>;

// A face piece of the polyhedron (clipped to the current cell) and the
// index of its plane.
struct Piece {
  Polygon poly;
  int plane;
};

// The part of polygon P with side * (n.x - d) <= 0 (Sutherland-Hodgman).
Polygon clip(const Polygon& P, const Vec3& n, double d, double side) {
  Polygon out;
  const size_t m = P.size();
  for (size_t i = 0; i < m; ++i) {
    const Vec3 &a = P[i], &b = P[(i + 1) % m];
    const double da = side * (n.dot(a) - d), db = side * (n.dot(b) - d);
    if (da <= 0) out.push_back(a);
    if ((da < 0 && db > 0) || (da > 0 && db < 0)) out.push_back(a + (da / (da - db)) * (b - a));
  }
  return out;
}

double area(const Polygon& P) {
  Vec3 s = Vec3::Zero();
  for (size_t i = 1; i + 1 < P.size(); ++i) s += (P[i] - P[0]).cross(P[i + 1] - P[0]);
  return 0.5 * s.norm();
}

// A convex cell as its face polygons.
using Cell = std::vector<Polygon>;

Cell box_cell(const Vec3& lo, const Vec3& hi) {
  auto v = [&](int i) { return Vec3(i & 1 ? hi.x() : lo.x(), i & 2 ? hi.y() : lo.y(), i & 4 ? hi.z() : lo.z()); };
  const int f[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  Cell c;
  for (const auto& q : f) c.push_back({v(q[0]), v(q[1]), v(q[2]), v(q[3])});
  return c;
}

// The cell cut to side * (n.x - d) <= 0, with the cap on the plane.
Cell clip_cell(const Cell& c, const Vec3& n, double d, double side, double tol) {
  Cell out;
  Polygon on;
  for (const Polygon& f : c) {
    Polygon g = clip(f, n, d, side);
    for (const Vec3& x : g)
      if (std::abs(n.dot(x) - d) <= tol) on.push_back(x);
    if (g.size() >= 3 && area(g) > tol * tol) out.push_back(std::move(g));
  }
  if (on.size() >= 3) {
    Vec3 ctr = Vec3::Zero();
    for (const Vec3& x : on) ctr += x;
    ctr /= static_cast<double>(on.size());
    const Vec3 a = (std::abs(n.x()) < 0.6 ? Vec3::UnitX() : Vec3::UnitY()).cross(n).normalized(), b = n.cross(a);
    std::sort(on.begin(), on.end(), [&](const Vec3& p, const Vec3& q) {
      return std::atan2((p - ctr).dot(b), (p - ctr).dot(a)) < std::atan2((q - ctr).dot(b), (q - ctr).dot(a));
    });
    if (area(on) > tol * tol) out.push_back(std::move(on));
  }
  return out;
}

Vec3 centroid(const Cell& c) {
  Vec3 s = Vec3::Zero();
  double n = 0;
  for (const Polygon& f : c)
    for (const Vec3& x : f) {
      s += x;
      n += 1;
    }
  return s / n;
}

constexpr int kEmpty = -1, kFull = -2;

class Bsp {
 public:
  Bsp(const std::vector<PolyPlane>& planes, const std::vector<Vec3>& pts, const std::vector<std::array<int, 3>>& tris,
      PolyFormula& f, double tol)
      : planes_(planes), pts_(pts), tris_(tris), f_(f), tol_(tol) {}

  int build(const Cell& cell, const std::vector<Piece>& pieces, int depth) {
    if (cell.size() < 4) return kEmpty;  // no volume left
    if (pieces.empty() || depth > 200) return winding_number(pts_, tris_, centroid(cell)) > 0.5 ? kFull : kEmpty;
    const int k = pieces[0].plane;
    const Vec3 n = planes_[k].n;
    const double d = n.dot(planes_[k].p);
    std::vector<Piece> behind, front;
    for (const Piece& pc : pieces) {
      if (pc.plane == k) continue;  // on the splitting plane: a boundary of both sides
      for (double side : {-1.0, 1.0}) {
        Polygon g = clip(pc.poly, n, d, -side);  // side -1: behind (n.x - d <= 0)
        if (g.size() >= 3 && area(g) > tol_ * tol_) (side < 0 ? behind : front).push_back({std::move(g), pc.plane});
      }
    }
    const int l = build(clip_cell(cell, n, d, 1, tol_), behind, depth + 1);
    const int r = build(clip_cell(cell, n, d, -1, tol_), front, depth + 1);
    if (l == kFull && r == kFull) return kFull;
    // Each side: its half space and what lies inside there (kFull: all).
    auto side = [&](PolyFormula::Item::Kind kind, int sub) {
      if (sub == kEmpty) return kEmpty;
      const int half = lit(kind, k);
      return sub == kFull ? half : op(true, half, sub);
    };
    const int left = side(PolyFormula::Item::Kind::Behind, l);
    const int right = side(PolyFormula::Item::Kind::Front, r);
    if (left == kEmpty) return right;
    if (right == kEmpty) return left;
    return op(false, left, right);
  }

 private:
  int lit(PolyFormula::Item::Kind kind, int plane) {
    f_.items.push_back({kind, plane, -1, -1});
    return static_cast<int>(f_.items.size()) - 1;
  }
  int op(bool conj, int a, int b) {
    f_.items.push_back({conj ? PolyFormula::Item::Kind::And : PolyFormula::Item::Kind::Or, -1, a, b});
    return static_cast<int>(f_.items.size()) - 1;
  }
  const std::vector<PolyPlane>& planes_;
  const std::vector<Vec3>& pts_;
  const std::vector<std::array<int, 3>>& tris_;
  PolyFormula& f_;
  double tol_;
};

}  // namespace

double winding_number(const std::vector<Vec3>& points, const std::vector<std::array<int, 3>>& triangles, const Vec3& x) {
  double sum = 0;
  for (const auto& t : triangles) {
    const Vec3 a = points[t[0]] - x, b = points[t[1]] - x, c = points[t[2]] - x;
    const double la = a.norm(), lb = b.norm(), lc = c.norm();
    const double num = a.dot(b.cross(c));
    const double den = la * lb * lc + a.dot(b) * lc + b.dot(c) * la + c.dot(a) * lb;
    sum += 2 * std::atan2(num, den);
  }
  return sum / (4 * M_PI);
}

PolyhedronSolid make_polyhedron(const std::vector<Vec3>& points, const std::vector<std::array<int, 3>>& triangles) {
  PolyhedronSolid out;
  Vec3 lo = points[0], hi = points[0];
  for (const Vec3& p : points) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const double diam = (hi - lo).norm();
  const double tol = 1e-10 * (diam + lo.cwiseAbs().maxCoeff() + hi.cwiseAbs().maxCoeff());
  // Closed and consistently oriented: every directed edge has its opposite once.
  std::map<std::pair<int, int>, int> edges;
  for (const auto& t : triangles)
    for (int k = 0; k < 3; ++k) ++edges[{t[k], t[(k + 1) % 3]}];
  for (const auto& [e, n] : edges) {
    auto it = edges.find({e.second, e.first});
    if (n != 1 || it == edges.end() || it->second != 1) {
      out.error = "the triangles do not form a closed, consistently oriented surface (edge p" +
                  std::to_string(e.first + 1) + "-p" + std::to_string(e.second + 1) + ")";
      return out;
    }
  }
  // Planes: coplanar triangles (normal and offset within tolerance) share one.
  std::vector<int> plane_of(triangles.size());
  double volume = 0;
  for (size_t i = 0; i < triangles.size(); ++i) {
    const auto& t = triangles[i];
    const Vec3 a = points[t[0]], b = points[t[1]], c = points[t[2]];
    const Vec3 cr = (b - a).cross(c - a);
    if (!(cr.norm() > tol * diam)) {
      out.error = "triangle " + std::to_string(i + 1) + " is degenerate (its corners are collinear)";
      return out;
    }
    volume += a.dot(b.cross(c)) / 6;
    const Vec3 n = cr.normalized();
    int found = -1;
    for (size_t k = 0; k < out.planes.size() && found < 0; ++k) {
      const PolyPlane& pl = out.planes[k];
      if ((pl.n - n).norm() <= 1e-9 && std::abs(n.dot(a - pl.p)) <= tol && std::abs(n.dot(b - pl.p)) <= tol &&
          std::abs(n.dot(c - pl.p)) <= tol)
        found = static_cast<int>(k);
    }
    if (found < 0) {
      out.planes.push_back({a, n});
      found = static_cast<int>(out.planes.size()) - 1;
    }
    plane_of[i] = found;
  }
  if (!(volume > 0)) {
    out.error = "the triangles enclose no volume or are oriented inwards (their normals must point outwards)";
    return out;
  }
  // Convex: every corner behind or on every plane.
  bool convex = true;
  for (const PolyPlane& pl : out.planes)
    for (const Vec3& p : points) convex = convex && pl.n.dot(p - pl.p) <= tol;
  PolyFormula& f = out.formula;
  if (convex) {
    for (int k = 0; k < static_cast<int>(out.planes.size()); ++k) {
      f.items.push_back({PolyFormula::Item::Kind::Behind, k, -1, -1});
      const int lit = static_cast<int>(f.items.size()) - 1;
      if (f.root < 0) {
        f.root = lit;
      } else {
        f.items.push_back({PolyFormula::Item::Kind::And, -1, f.root, lit});
        f.root = static_cast<int>(f.items.size()) - 1;
      }
    }
    return out;
  }
  std::vector<Piece> pieces;
  for (size_t i = 0; i < triangles.size(); ++i)
    pieces.push_back({{points[triangles[i][0]], points[triangles[i][1]], points[triangles[i][2]]}, plane_of[i]});
  const Vec3 pad = Vec3::Constant(0.1 * diam);
  Bsp bsp(out.planes, points, triangles, f, tol);
  f.root = bsp.build(box_cell(lo - pad, hi + pad), pieces, 0);
  if (f.root < 0) out.error = "the polyhedron has no inside";
  return out;
}

}  // namespace mg::csg
