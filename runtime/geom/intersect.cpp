// Exact intersection tests on top of the predicates (contracts in intersect.h).
#include "geom/intersect.h"

#include <algorithm>
#include <cassert>
#include <utility>
#include <vector>

#include "geom/predicates.h"

namespace mg::geom {
namespace {

using pred::orient2d;
using pred::orient3d;

bool equal2(const double* a, const double* b) { return a[0] == b[0] && a[1] == b[1]; }
bool equal3(const double* a, const double* b) {
  return a[0] == b[0] && a[1] == b[1] && a[2] == b[2];
}

// p on the closed segment [a,b] (a == b allowed).
bool on_segment_2d(const double* p, const double* a, const double* b) {
  if (equal2(a, b)) return equal2(p, a);
  if (orient2d(a, b, p) != 0) return false;
  for (int i = 0; i < 2; ++i)
    if (p[i] < std::min(a[i], b[i]) || p[i] > std::max(a[i], b[i])) return false;
  return true;
}

// Coplanar problems are solved in a coordinate plane onto which the reference
// triangle projects nondegenerately: that projection is an affine bijection
// of the triangle's plane, so it preserves all incidences exactly.
struct Projection {
  int i = 0, j = 1;
  void operator()(const double* p, double* out) const {
    out[0] = p[i];
    out[1] = p[j];
  }
};

// A projection keeping abc nondegenerate; false if abc is collinear.
bool find_projection(const double* a, const double* b, const double* c, Projection& pr) {
  static constexpr int kPairs[3][2] = {{0, 1}, {1, 2}, {2, 0}};
  for (const auto& ij : kPairs) {
    pr.i = ij[0];
    pr.j = ij[1];
    double pa[2], pb[2], pc[2];
    pr(a, pa);
    pr(b, pb);
    pr(c, pc);
    if (orient2d(pa, pb, pc) != 0) return true;
  }
  return false;
}

Location combine(const int* o, int n, int s) {
  bool zero = false;
  for (int k = 0; k < n; ++k) {
    int v = o[k] * s;
    if (v < 0) return Location::Outside;
    if (v == 0) zero = true;
  }
  return zero ? Location::Boundary : Location::Inside;
}

bool segment_meets_triangle(const double* p, const double* q, const double* a,
                            const double* b, const double* c) {
  return segment_triangle(p, q, a, b, c) != SegTri::None;
}

}  // namespace

// ---- 2D --------------------------------------------------------------------

SegSeg segment_segment_2d(const double* p, const double* q, const double* a,
                          const double* b) {
  const bool pq_point = equal2(p, q), ab_point = equal2(a, b);
  if (pq_point && ab_point) return equal2(p, a) ? SegSeg::Touch : SegSeg::Disjoint;
  if (pq_point) return on_segment_2d(p, a, b) ? SegSeg::Touch : SegSeg::Disjoint;
  if (ab_point) return on_segment_2d(a, p, q) ? SegSeg::Touch : SegSeg::Disjoint;
  const int o1 = orient2d(p, q, a), o2 = orient2d(p, q, b);
  if (o1 == 0 && o2 == 0) {
    // Collinear: compare along an axis on which the common line projects
    // injectively (p != q, so one of the two is such an axis).
    const int i = p[0] != q[0] ? 0 : 1;
    const double lo = std::max(std::min(p[i], q[i]), std::min(a[i], b[i]));
    const double hi = std::min(std::max(p[i], q[i]), std::max(a[i], b[i]));
    if (lo < hi) return SegSeg::Overlap;
    return lo == hi ? SegSeg::Touch : SegSeg::Disjoint;
  }
  const int o3 = orient2d(a, b, p), o4 = orient2d(a, b, q);
  if (o1 * o2 > 0 || o3 * o4 > 0) return SegSeg::Disjoint;
  if (o1 * o2 < 0 && o3 * o4 < 0) return SegSeg::Cross;
  // Not collinear and one orientation is 0: the supporting lines meet in one
  // point, which is an endpoint lying on the other segment.
  return SegSeg::Touch;
}

Location point_in_triangle_2d(const double* p, const double* a, const double* b,
                              const double* c) {
  const int s = orient2d(a, b, c);
  if (s == 0) {
    bool on = on_segment_2d(p, a, b) || on_segment_2d(p, b, c) || on_segment_2d(p, c, a);
    return on ? Location::Boundary : Location::Outside;
  }
  const int o[3] = {orient2d(a, b, p), orient2d(b, c, p), orient2d(c, a, p)};
  return combine(o, 3, s);
}

Location point_in_convex_polygon(const double* p, std::span<const double> xy) {
  const std::size_t n = xy.size() / 2;
  assert(n >= 3 && xy.size() % 2 == 0);
  bool zero = false;
  for (std::size_t i = 0; i < n; ++i) {
    const double* a = &xy[2 * i];
    const double* b = &xy[2 * ((i + 1) % n)];
    if (equal2(a, b)) continue;  // repeated vertex: no edge
    const int o = orient2d(a, b, p);
    if (o < 0) return Location::Outside;
    if (o == 0) zero = true;
  }
  return zero ? Location::Boundary : Location::Inside;
}

// Separating-axis argument: the closed segment A misses the open interior of
// the convex polygon B iff 0 is not interior to the Minkowski difference B - A,
// iff some edge of B - A has 0 on its closed outer side. The outward edge
// normals of B - A are those of B's edges and +-normal(A), giving exactly the
// two kinds of weak separation tested below.
bool segment_meets_convex_polygon(const double* p, const double* q,
                                  std::span<const double> xy) {
  if (equal2(p, q)) return false;
  const std::size_t n = xy.size() / 2;
  assert(n >= 3 && xy.size() % 2 == 0);
  bool pos = false, neg = false;
  for (std::size_t i = 0; i < n; ++i) {
    const double* a = &xy[2 * i];
    const double* b = &xy[2 * ((i + 1) % n)];
    const int s = orient2d(p, q, a);
    pos |= s > 0;
    neg |= s < 0;
    if (equal2(a, b)) continue;
    if (orient2d(a, b, p) <= 0 && orient2d(a, b, q) <= 0) return false;
  }
  return pos && neg;
}

// ---- 3D --------------------------------------------------------------------

Location point_in_tetrahedron(const double* p, const double* a, const double* b,
                              const double* c, const double* d) {
  const int s = orient3d(a, b, c, d);
  assert(s != 0 && "flat tetrahedron");
  if (s == 0) return Location::Outside;
  // Replacing one vertex by p gives the signs of p's barycentric coordinates.
  const int o[4] = {orient3d(p, b, c, d), orient3d(a, p, c, d), orient3d(a, b, p, d),
                    orient3d(a, b, c, p)};
  return combine(o, 4, s);
}

Location point_in_triangle_3d(const double* p, const double* a, const double* b,
                              const double* c) {
  if (orient3d(a, b, c, p) != 0) return Location::Outside;
  Projection pr;
  bool ok = find_projection(a, b, c, pr);
  assert(ok && "degenerate triangle");
  if (!ok) return Location::Outside;
  double p2[2], a2[2], b2[2], c2[2];
  pr(p, p2);
  pr(a, a2);
  pr(b, b2);
  pr(c, c2);
  return point_in_triangle_2d(p2, a2, b2, c2);
}

namespace {
// segment_triangle with op = orient3d(a, b, c, p) and oq = orient3d(a, b,
// c, q) given (triangles_intersect has them from its plane tests).
SegTri segment_triangle_o(const double* p, const double* q, const double* a, const double* b,
                          const double* c, int op, int oq) {
  if (op * oq > 0) return SegTri::None;
  if (op == 0 && oq == 0) {
    // Coplanar (or a point in the plane): any contact is a Touch.
    Projection pr;
    bool ok = find_projection(a, b, c, pr);
    assert(ok && "degenerate triangle");
    if (!ok) return SegTri::None;
    double p2[2], q2[2], t2[3][2];
    pr(p, p2);
    pr(q, q2);
    pr(a, t2[0]);
    pr(b, t2[1]);
    pr(c, t2[2]);
    if (point_in_triangle_2d(p2, t2[0], t2[1], t2[2]) != Location::Outside)
      return SegTri::Touch;
    for (int k = 0; k < 3; ++k)
      if (segment_segment_2d(p2, q2, t2[k], t2[(k + 1) % 3]) != SegSeg::Disjoint)
        return SegTri::Touch;
    return SegTri::None;
  }
  // The line pq is not in the plane and pierces it at a point of [p,q]. It
  // passes through the closed triangle iff the three orientations of pq
  // against the edges do not have strictly opposite signs.
  const int s1 = orient3d(p, q, a, b), s2 = orient3d(p, q, b, c), s3 = orient3d(p, q, c, a);
  const bool pos = s1 > 0 || s2 > 0 || s3 > 0, neg = s1 < 0 || s2 < 0 || s3 < 0;
  if (pos && neg) return SegTri::None;
  if (op == 0 || oq == 0 || s1 == 0 || s2 == 0 || s3 == 0) return SegTri::Touch;
  return SegTri::Cross;
}
}  // namespace

SegTri segment_triangle(const double* p, const double* q, const double* a,
                        const double* b, const double* c) {
  return segment_triangle_o(p, q, a, b, c, orient3d(a, b, c, p), orient3d(a, b, c, q));
}

// Closed triangles T, S: if they meet, some edge of one meets the other (the
// intersection's extreme points lie on edges).
// One shared vertex v: T n S is convex and contains v; if it has another
// point, the segment from v along T's boundary (or S's) ends at a point z != v
// where it leaves the other triangle. Following the cases (z is a vertex, on
// the opposite edge, or the two edges at v overlap), some point other than v
// of an edge opposite v lies in the other triangle. So it suffices to test the
// two edges opposite v, which cannot contain v.
bool triangles_intersect(const double* const t[3], const double* const s[3],
                         const long it[3], const long is[3]) {
  int ti[3], sj[3], shared = 0;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      if (it[i] == is[j]) {
        assert(equal3(t[i], s[j]) && "shared vertices must have equal coordinates");
        ti[shared] = i;
        sj[shared] = j;
        ++shared;
      }
    }
  }
  if (shared >= 3) return true;
  if (shared == 0) {
    // Each corner's side of the other's plane, once (the edge tests below
    // need each twice): a triangle strictly on one side of the other's
    // plane misses it, which settles most pairs in three orientations.
    int ot[3], os[3];
    for (int i = 0; i < 3; ++i) ot[i] = orient3d(s[0], s[1], s[2], t[i]);
    if ((ot[0] > 0 && ot[1] > 0 && ot[2] > 0) || (ot[0] < 0 && ot[1] < 0 && ot[2] < 0)) return false;
    for (int i = 0; i < 3; ++i) os[i] = orient3d(t[0], t[1], t[2], s[i]);
    if ((os[0] > 0 && os[1] > 0 && os[2] > 0) || (os[0] < 0 && os[1] < 0 && os[2] < 0)) return false;
    for (int k = 0; k < 3; ++k) {
      const int k1 = (k + 1) % 3;
      if (segment_triangle_o(t[k], t[k1], s[0], s[1], s[2], ot[k], ot[k1]) != SegTri::None) return true;
      if (segment_triangle_o(s[k], s[k1], t[0], t[1], t[2], os[k], os[k1]) != SegTri::None) return true;
    }
    return false;
  }
  if (shared == 1) {
    const double* ta = t[(ti[0] + 1) % 3];
    const double* tb = t[(ti[0] + 2) % 3];
    const double* sc = s[(sj[0] + 1) % 3];
    const double* sd = s[(sj[0] + 2) % 3];
    return segment_meets_triangle(ta, tb, s[0], s[1], s[2]) ||
           segment_meets_triangle(sc, sd, t[0], t[1], t[2]);
  }
  // Shared edge uv: planes differ -> the intersection is exactly uv; same
  // plane -> overlap iff the third vertices are on the same side of uv.
  const double* u = t[ti[0]];
  const double* v = t[ti[1]];
  const double* ta = t[3 - ti[0] - ti[1]];
  const double* sb = s[3 - sj[0] - sj[1]];
  if (orient3d(u, v, sb, ta) != 0) return false;
  Projection pr;
  bool ok = find_projection(u, v, sb, pr);
  assert(ok && "degenerate triangle");
  if (!ok) return false;
  double u2[2], v2[2], a2[2], b2[2];
  pr(u, u2);
  pr(v, v2);
  pr(ta, a2);
  pr(sb, b2);
  return orient2d(u2, v2, a2) * orient2d(u2, v2, b2) > 0;
}

bool triangles_intersect(const double* const t[3], const double* const s[3]) {
  const long it[3] = {-1, -2, -3}, is[3] = {-4, -5, -6};
  return triangles_intersect(t, s, it, is);
}

ConvexHull::ConvexHull(std::span<const double> xyz_in, std::span<const int> facets_in)
    : xyz(xyz_in.begin(), xyz_in.end()), facets(facets_in.begin(), facets_in.end()) {
  assert(facets.size() % 3 == 0 && !facets.empty() && xyz.size() % 3 == 0 && !xyz.empty());
  edges.reserve(facets.size());
  for (std::size_t f = 0; f < facets.size(); f += 3) {
    for (int k = 0; k < 3; ++k) {
      int i = facets[f + k], j = facets[f + (k + 1) % 3];
      assert(i >= 0 && 3 * static_cast<std::size_t>(std::max(i, j)) < xyz.size());
      edges.emplace_back(std::min(i, j), std::max(i, j));
    }
  }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  for (int k = 0; k < 3; ++k) {
    lo[k] = hi[k] = xyz[k];
    for (std::size_t i = 1; i < xyz.size() / 3; ++i) {
      lo[k] = std::min(lo[k], xyz[3 * i + k]);
      hi[k] = std::max(hi[k], xyz[3 * i + k]);
    }
  }
  prepare_planes();
}

void ConvexHull::prepare_planes() {
  planes.resize(facets.size() / 3);
  for (std::size_t f = 0; f < planes.size(); ++f)
    pred::prepare_plane(&xyz[3 * facets[3 * f]], &xyz[3 * facets[3 * f + 1]],
                        &xyz[3 * facets[3 * f + 2]], planes[f]);
}

Location point_in_convex_hull(const double* p, const ConvexHull& hull) {
  bool zero = false;
  for (std::size_t i = 0; i < hull.planes.size(); ++i) {
    const int o = hull.side(i, p);
    if (o > 0) return Location::Outside;  // beyond an outward facet
    if (o == 0) zero = true;
  }
  return zero ? Location::Boundary : Location::Inside;
}

Location point_in_convex_hull(const double* p, std::span<const double> xyz,
                              std::span<const int> facets) {
  assert(facets.size() % 3 == 0 && !facets.empty());
  bool zero = false;
  for (std::size_t f = 0; f < facets.size(); f += 3) {
    const int o = orient3d(&xyz[3 * facets[f]], &xyz[3 * facets[f + 1]],
                           &xyz[3 * facets[f + 2]], p);
    if (o > 0) return Location::Outside;
    if (o == 0) zero = true;
  }
  return zero ? Location::Boundary : Location::Inside;
}

// Separating-axis test, exact. T (closed) misses int(P) iff 0 is not interior
// to the Minkowski difference P - T, iff 0 is on the closed outer side of some
// facet of P - T. Those facets' normals are: P's outward facet normals, +-the
// normal of T, and +-(edge of T) x (edge of P) for non-parallel edge pairs. Any
// weak separation along any direction also proves T n int(P) empty, so the
// axis-aligned box check up front is a valid shortcut.
bool triangle_meets_convex_hull(const double* a, const double* b, const double* c,
                                const ConvexHull& hull) {
  const double* tri[3] = {a, b, c};
  const std::size_t nv = hull.xyz.size() / 3;
  auto vert = [&](std::size_t i) { return &hull.xyz[3 * i]; };

  for (int k = 0; k < 3; ++k) {
    double tlo = std::min({a[k], b[k], c[k]}), thi = std::max({a[k], b[k], c[k]});
    if (thi <= hull.lo[k] || hull.hi[k] <= tlo) return false;
  }

  // P's facet planes: T entirely on the closed outer side.
  const auto& fc = hull.facets;
  for (std::size_t f = 0; f < fc.size() / 3; ++f)
    if (hull.side(f, a) >= 0 && hull.side(f, b) >= 0 && hull.side(f, c) >= 0) return false;

  // T's plane (skipped for a degenerate T, whose normal is 0).
  Projection pr;
  if (find_projection(a, b, c, pr)) {
    bool pos = false, neg = false;
    for (std::size_t i = 0; i < nv && !(pos && neg); ++i) {
      const int s = orient3d(a, b, c, vert(i));
      pos |= s > 0;
      neg |= s < 0;
    }
    if (!(pos && neg)) return false;
  }

  // Edge x edge directions n = (e1-e0) x (f1-f0). n.(x - y) has the sign of
  // det[e1-e0, f1-f0, x-y] = orient3d_vectors(e0, e1, f0, f1, y, x).
  static constexpr double kOrigin[3] = {0, 0, 0};
  static constexpr double kUnit[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  for (int k = 0; k < 3; ++k) {
    const double *e0 = tri[k], *e1 = tri[(k + 1) % 3];
    if (equal3(e0, e1)) continue;
    for (const auto& [i, j] : hull.edges) {
      const double *f0 = vert(i), *f1 = vert(j);
      auto cmp = [&](const double* x, const double* y) {  // sign of n.(x - y)
        return pred::orient3d_vectors(e0, e1, f0, f1, y, x);
      };
      bool parallel = true;  // n = 0 iff all its components vanish
      for (int ax = 0; ax < 3 && parallel; ++ax)
        parallel = pred::orient3d_vectors(e0, e1, f0, f1, kOrigin, kUnit[ax]) == 0;
      if (parallel) continue;
      const double *pmax = vert(0), *pmin = vert(0);
      for (std::size_t v = 1; v < nv; ++v) {
        if (cmp(vert(v), pmax) > 0) pmax = vert(v);
        if (cmp(vert(v), pmin) < 0) pmin = vert(v);
      }
      const double *tmax = a, *tmin = a;
      for (const double* x : {b, c}) {
        if (cmp(x, tmax) > 0) tmax = x;
        if (cmp(x, tmin) < 0) tmin = x;
      }
      if (cmp(tmin, pmax) >= 0 || cmp(pmin, tmax) >= 0) return false;
    }
  }
  return true;
}

bool triangle_meets_convex_hull(const double* a, const double* b, const double* c,
                                std::span<const double> xyz, std::span<const int> facets) {
  return triangle_meets_convex_hull(a, b, c, ConvexHull(xyz, facets));
}

}  // namespace mg::geom
