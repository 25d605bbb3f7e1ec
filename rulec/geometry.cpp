#include "rulec/geometry.h"

#include <cmath>

namespace rulec::geo {

P3 make(const double* c, int dim) { return {c[0], c[1], dim == 3 ? c[2] : 0.0}; }
P3 sub(P3 a, P3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
double dot(P3 a, P3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
P3 cross(P3 a, P3 b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }

double area2(P3 a, P3 b, P3 c) { return cross(sub(b, a), sub(c, a)).z; }

double volume6(P3 a, P3 b, P3 c, P3 d) { return dot(cross(sub(b, a), sub(c, a)), sub(d, a)); }

static double len2(P3 a, P3 b) { return dot(sub(a, b), sub(a, b)); }

double triangle_quality(P3 a, P3 b, P3 c) {
  const double l2 = len2(a, b) + len2(b, c) + len2(c, a);
  return l2 > 0 ? 2.0 * std::sqrt(3.0) * area2(a, b, c) / l2 : 0.0;
}

double tet_quality(P3 a, P3 b, P3 c, P3 d) {
  const double l2 = len2(a, b) + len2(a, c) + len2(a, d) + len2(b, c) + len2(b, d) + len2(c, d);
  const double v6 = volume6(a, b, c, d);
  if (v6 <= 0 || l2 <= 0) return v6 < 0 ? -1.0 : 0.0;
  return 12.0 * std::cbrt((v6 / 2.0) * (v6 / 2.0)) / l2;
}

namespace {

void project(const std::vector<P3>& s, P3 axis, double& lo, double& hi) {
  lo = hi = dot(s[0], axis);
  for (const P3& p : s) {
    const double v = dot(p, axis);
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
}

// Candidate separating axes of a simplex: face normals (2D: edge normals)
// and, in 3D, its edge directions for the edge-edge cross products.
void axes_of(const std::vector<P3>& s, int dim, std::vector<P3>& normals, std::vector<P3>& edges) {
  const int n = static_cast<int>(s.size());
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) {
      P3 e = sub(s[j], s[i]);
      if (dim == 2)
        normals.push_back({-e.y, e.x, 0});
      else
        edges.push_back(e);
    }
  if (dim == 3)
    for (int i = 0; i < n; ++i)
      for (int j = i + 1; j < n; ++j)
        for (int k = j + 1; k < n; ++k) normals.push_back(cross(sub(s[j], s[i]), sub(s[k], s[i])));
}

}  // namespace

bool simplices_overlap(const std::vector<P3>& s, const std::vector<P3>& t, int dim) {
  std::vector<P3> axes, es, et;
  axes_of(s, dim, axes, es);
  axes_of(t, dim, axes, et);
  for (const P3& a : es)
    for (const P3& b : et) axes.push_back(cross(a, b));
  for (P3 a : axes) {
    const double n = std::sqrt(dot(a, a));
    if (n < kEps) continue;
    a = {a.x / n, a.y / n, a.z / n};
    double slo, shi, tlo, thi;
    project(s, a, slo, shi);
    project(t, a, tlo, thi);
    if (shi <= tlo + kEps || thi <= slo + kEps) return false;  // separated (touching is fine)
  }
  return true;
}

int polygon_problem(const std::vector<P3>& poly, bool* clockwise) {
  const int n = static_cast<int>(poly.size());
  *clockwise = false;
  if (n < 3) return 0;
  double total = 0;
  for (int i = 0; i < n; ++i) total += area2(poly[0], poly[i], poly[(i + 1) % n]);
  if (total < 0) {
    *clockwise = true;
    return 0;
  }
  for (int i = 0; i < n; ++i) {
    const P3 a = poly[(i + n - 1) % n], b = poly[i], c = poly[(i + 1) % n];
    const P3 u = sub(b, a), v = sub(c, b);
    if (std::sqrt(dot(u, u)) < kEps) return i;  // repeated corner
    const double turn = cross(u, v).z / (std::sqrt(dot(u, u) * dot(v, v)) + 1e-300);
    if (turn < -kEps) return i;  // reflex corner
  }
  // Convex at every corner but winding more than once around?
  double angle = 0;
  for (int i = 0; i < n; ++i) {
    const P3 u = sub(poly[i], poly[(i + n - 1) % n]), v = sub(poly[(i + 1) % n], poly[i]);
    angle += std::atan2(cross(u, v).z, dot(u, v));
  }
  if (angle > 2 * M_PI + 1e-6) return 0;
  return -1;
}

std::vector<HalfSpace> polygon_halfspaces(const std::vector<P3>& poly) {
  std::vector<HalfSpace> hs;
  const int n = static_cast<int>(poly.size());
  for (int i = 0; i < n; ++i) {
    const P3 e = sub(poly[(i + 1) % n], poly[i]);
    const double l = std::sqrt(dot(e, e));
    if (l < kEps) continue;
    const P3 nrm = {e.y / l, -e.x / l, 0};  // outward for a ccw polygon
    hs.push_back({nrm, dot(nrm, poly[i])});
  }
  return hs;
}

std::vector<HalfSpace> hull_halfspaces(const std::vector<P3>& pts, std::vector<bool>* vertex) {
  // Brute force over point triples: a rule's zone has a few dozen corners.
  std::vector<HalfSpace> hs;
  const int n = static_cast<int>(pts.size());
  vertex->assign(n, false);
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j)
      for (int k = j + 1; k < n; ++k) {
        P3 nrm = cross(sub(pts[j], pts[i]), sub(pts[k], pts[i]));
        const double l = std::sqrt(dot(nrm, nrm));
        if (l < kEps) continue;
        nrm = {nrm.x / l, nrm.y / l, nrm.z / l};
        const double c = dot(nrm, pts[i]);
        int above = 0, below = 0;
        for (int m = 0; m < n; ++m) {
          const double s = dot(nrm, pts[m]) - c;
          above += s > kEps;
          below += s < -kEps;
        }
        if (above && below) continue;
        if (!above && !below) continue;  // all coplanar
        if (above) nrm = {-nrm.x, -nrm.y, -nrm.z};
        const double cc = above ? -c : c;
        bool dup = false;
        for (const HalfSpace& h : hs)
          dup |= std::fabs(h.c - cc) < kEps && dot(h.n, nrm) > 1 - kEps;
        if (!dup) hs.push_back({nrm, cc});
      }
  // Hull vertices: points on at least three independent supporting planes.
  for (int m = 0; m < n; ++m) {
    std::vector<P3> on;
    for (const HalfSpace& h : hs)
      if (std::fabs(dot(h.n, pts[m]) - h.c) < kEps) on.push_back(h.n);
    bool corner = false;
    for (size_t a = 0; a < on.size() && !corner; ++a)
      for (size_t b = a + 1; b < on.size() && !corner; ++b)
        for (size_t c = b + 1; c < on.size() && !corner; ++c)
          corner = std::fabs(dot(cross(on[a], on[b]), on[c])) > 1e-6;
    (*vertex)[m] = corner;
  }
  return hs;
}

bool inside(const std::vector<HalfSpace>& hs, P3 p) {
  for (const HalfSpace& h : hs)
    if (dot(h.n, p) > h.c + kEps) return false;
  return true;
}

}  // namespace rulec::geo
