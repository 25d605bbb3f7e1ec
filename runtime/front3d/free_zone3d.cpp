#include "front3d/free_zone3d.h"

#include <algorithm>
#include <cstdio>

#include "geom/predicates.h"
#include "rules/rule_table.h"

namespace mg::front3d {
namespace {
constexpr int rules_max_corners = rules::kMaxZoneCorners;
}

std::optional<geom::ConvexHull> convex_hull_3d(std::span<const double> xyz) {
  const int n = static_cast<int>(xyz.size() / 3);
  auto P = [&](int i) { return &xyz[3 * static_cast<size_t>(i)]; };
  std::vector<int> facets;
  std::vector<char> used(n, 0);
  // O(n^4) with n <= kMaxZoneCorners (rules have ~4-10 corners per part).
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j)
      for (int k = j + 1; k < n; ++k) {
        bool pos = false, neg = false;
        for (int l = 0; l < n && !(pos && neg); ++l) {
          if (l == i || l == j || l == k) continue;
          const int o = pred::orient3d(P(i), P(j), P(k), P(l));
          pos |= o > 0;
          neg |= o < 0;
        }
        if (pos == neg) continue;  // both: not supporting; neither: degenerate
        // Outward orientation: the other points lie on the negative side.
        if (neg) facets.insert(facets.end(), {i, j, k});
        else facets.insert(facets.end(), {i, k, j});
        used[i] = used[j] = used[k] = 1;
      }
  if (facets.empty()) return std::nullopt;
  // Drop points no facet uses (ConvexHull's precondition), renumbering.
  std::vector<int> renum(n, -1);
  std::vector<double> pts;
  for (int i = 0; i < n; ++i)
    if (used[i]) {
      renum[i] = static_cast<int>(pts.size() / 3);
      pts.insert(pts.end(), P(i), P(i) + 3);
    }
  for (int& f : facets) f = renum[f];
  return geom::ConvexHull(pts, facets);
}

namespace {
// Fills out from the corners and raw facet triples (indices into xyz):
// unused corners dropped and renumbered, edges unique and sorted, as
// geom::ConvexHull's constructor makes them.
void assign_hull(std::span<const double> xyz, const int* facets, int nf3, geom::ConvexHull& out) {
  const int n = static_cast<int>(xyz.size() / 3);
  int renum[rules_max_corners];
  for (int i = 0; i < n; ++i) renum[i] = -1;
  for (int t = 0; t < nf3; ++t) renum[facets[t]] = 0;
  out.xyz.clear();
  int m = 0;
  for (int i = 0; i < n; ++i)
    if (renum[i] == 0) {
      renum[i] = m++;
      out.xyz.insert(out.xyz.end(), &xyz[3 * static_cast<size_t>(i)], &xyz[3 * static_cast<size_t>(i)] + 3);
    }
  out.facets.resize(static_cast<size_t>(nf3));
  out.edges.clear();
  for (int t = 0; t < nf3; ++t) out.facets[t] = renum[facets[t]];
  for (int t = 0; t < nf3; t += 3)
    for (int k = 0; k < 3; ++k) {
      const int i = out.facets[t + k], j = out.facets[t + (k + 1) % 3];
      out.edges.emplace_back(std::min(i, j), std::max(i, j));
    }
  std::sort(out.edges.begin(), out.edges.end());
  out.edges.erase(std::unique(out.edges.begin(), out.edges.end()), out.edges.end());
  for (int k = 0; k < 3; ++k) {
    out.lo[k] = out.hi[k] = out.xyz[k];
    for (int i = 1; i < m; ++i) {
      out.lo[k] = std::min(out.lo[k], out.xyz[3 * i + k]);
      out.hi[k] = std::max(out.hi[k], out.xyz[3 * i + k]);
    }
  }
  out.prepare_planes();
}
}  // namespace

bool build_hull_3d(std::span<const double> xyz, geom::ConvexHull& out, HullHint* hint) {
  const int n = static_cast<int>(xyz.size() / 3);
  if (n < 4 || n > rules_max_corners) {
    auto h = convex_hull_3d(xyz);
    if (!h) return false;
    out = std::move(*h);
    return true;
  }
  auto P = [&](int i) { return &xyz[3 * static_cast<size_t>(i)]; };
  if (hint && hint->n == n && !hint->facets.empty()) {
    bool ok = true;
    const auto& f = hint->facets;
    // The facet planes, kept for the hull (the same corners in the same
    // order as prepare_planes would take them from the renumbered facets).
    out.planes.resize(f.size() / 3);
    for (size_t t = 0; t < f.size() && ok; t += 3) {
      pred::PreparedPlane& pl = out.planes[t / 3];  // one facet against the other corners
      pred::prepare_plane(P(f[t]), P(f[t + 1]), P(f[t + 2]), pl);
      for (int l = 0; l < n && ok; ++l) {
        if (l == f[t] || l == f[t + 1] || l == f[t + 2]) continue;
        ok = pred::orient3d(pl, P(l)) < 0;
      }
    }
    if (ok) {
      out.xyz.clear();
      for (int i : hint->used)
        out.xyz.insert(out.xyz.end(), P(i), P(i) + 3);
      out.facets = hint->hull_facets;
      out.edges = hint->edges;
      for (int k = 0; k < 3; ++k) {
        out.lo[k] = out.hi[k] = out.xyz[k];
        for (size_t i = 1; i < hint->used.size(); ++i) {
          out.lo[k] = std::min(out.lo[k], out.xyz[3 * i + k]);
          out.hi[k] = std::max(out.hi[k], out.xyz[3 * i + k]);
        }
      }
      return true;
    }
  }
  // The brute force of convex_hull_3d, noting whether every facet is strict.
  thread_local std::vector<int> facets;
  facets.clear();
  bool general = true;
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j)
      for (int k = j + 1; k < n; ++k) {
        bool pos = false, neg = false, zero = false;
        pred::PreparedPlane pl;
        pred::prepare_plane(P(i), P(j), P(k), pl);
        for (int l = 0; l < n && !(pos && neg); ++l) {
          if (l == i || l == j || l == k) continue;
          const int o = pred::orient3d(pl, P(l));
          pos |= o > 0;
          neg |= o < 0;
          zero |= o == 0;
        }
        if (pos == neg) continue;
        if (neg) facets.insert(facets.end(), {i, j, k});
        else facets.insert(facets.end(), {i, k, j});
        general &= !zero;
      }
  if (facets.empty()) return false;
  assign_hull(xyz, facets.data(), static_cast<int>(facets.size()), out);
  if (hint && general) {
    hint->n = n;
    hint->facets = facets;
    hint->used.clear();
    for (int i = 0; i < n; ++i)
      if (std::find(facets.begin(), facets.end(), i) != facets.end()) hint->used.push_back(i);
    hint->hull_facets = out.facets;
    hint->edges = out.edges;
  }
  return true;
}

void tet_hull(const double* a, const double* b, const double* c, const double* d,
              geom::ConvexHull& out) {
  static constexpr int kFacets[12] = {0, 2, 1, 0, 3, 2, 0, 1, 3, 1, 2, 3};  // outward
  out.xyz.resize(12);
  const double* x[4] = {a, b, c, d};
  for (int i = 0; i < 4; ++i)
    for (int k = 0; k < 3; ++k) out.xyz[3 * i + k] = x[i][k];
  out.facets.assign(kFacets, kFacets + 12);
  out.edges.assign({{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}});
  for (int k = 0; k < 3; ++k) {
    out.lo[k] = std::min({a[k], b[k], c[k], d[k]});
    out.hi[k] = std::max({a[k], b[k], c[k], d[k]});
  }
  out.prepare_planes();
}

geom::ConvexHull unit_tet_hull() {
  static constexpr double kX[12] = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1};
  static constexpr int kFacets[12] = {0, 2, 1, 0, 3, 2, 0, 1, 3, 1, 2, 3};
  return geom::ConvexHull(kX, kFacets);
}

bool point_blocks(const double* p, const geom::ConvexHull& hull) {
  for (int k = 0; k < 3; ++k)
    if (p[k] < hull.lo[k] || p[k] > hull.hi[k]) return false;
  return geom::point_in_convex_hull(p, hull) != geom::Location::Outside;
}

namespace {
bool same(const double* p, const double* q) { return p[0] == q[0] && p[1] == q[1] && p[2] == q[2]; }
// orient3d(f0, f1, f2, p), exactly 0 without arithmetic when p is one of the
// facet's points (a front face sharing a corner with the zone: the common
// case, which would otherwise go to the slow exact stage).
int side(const double* f0, const double* f1, const double* f2, const double* p) {
  if (same(p, f0) || same(p, f1) || same(p, f2)) return 0;
  return pred::orient3d(f0, f1, f2, p);
}
}  // namespace

bool triangle_blocks(const double* a, const double* b, const double* c,
                     const geom::ConvexHull& hull) {
  for (int k = 0; k < 3; ++k) {
    const double lo = std::min({a[k], b[k], c[k]}), hi = std::max({a[k], b[k], c[k]});
    if (hi <= hull.lo[k] || hull.hi[k] <= lo) return false;
  }
  // The triangle on the closed outer side of a facet plane misses the open
  // interior (the first test of the separating-axis test, done here with
  // the shared-corner shortcut).
  const auto& f = hull.facets;
  for (size_t i = 0; i < f.size(); i += 3) {
    const double *f0 = &hull.xyz[3 * f[i]], *f1 = &hull.xyz[3 * f[i + 1]],
                 *f2 = &hull.xyz[3 * f[i + 2]];
    auto facet_side = [&](const double* p) {
      return same(p, f0) || same(p, f1) || same(p, f2) ? 0 : hull.side(i / 3, p);
    };
    if (facet_side(a) >= 0 && facet_side(b) >= 0 && facet_side(c) >= 0) return false;
  }
  // The hull on one closed side of the triangle's plane (skipped for a
  // degenerate triangle, whose "plane" would give all zeros).
  bool pos = false, neg = false;
  const size_t nv = hull.xyz.size() / 3;
  pred::PreparedPlane plane;  // abc against every hull corner
  pred::prepare_plane(a, b, c, plane);
  for (size_t i = 0; i < nv && !(pos && neg); ++i) {
    const double* x = &hull.xyz[3 * i];
    const int o = same(x, a) || same(x, b) || same(x, c) ? 0 : pred::orient3d(plane, x);
    pos |= o > 0;
    neg |= o < 0;
  }
  if (pos != neg) return false;
  // (Here the hull has corners strictly on both sides of the plane: the
  // triangle is not degenerate.) A triangle corner v at a hull corner: by
  // convexity T meets int(P) iff it does arbitrarily close to v (the open
  // segment from v to an inner point is inner), i.e. iff T's wedge at v
  // meets the interior of P's tangent cone there. Two such cones with one
  // apex are apart iff a plane through v separates them, and the normals to
  // try are those of the extreme rays of the dual cones' intersection: P's
  // facet normals and T's normal (both tried above) and (r - v) x (w - v)
  // for r a T corner and w a hull neighbour of v (the edges at v generate
  // P's tangent cone). So these planes decide, and the edge-pair search of
  // the full test over all edges is not needed.
  const double* t[3] = {a, b, c};
  int sv = -1, st = -1;
  for (size_t i = 0; i < nv && sv < 0; ++i)
    for (int k = 0; k < 3; ++k)
      if (same(t[k], &hull.xyz[3 * i])) {
        sv = static_cast<int>(i);
        st = k;
        break;
      }
  if (sv >= 0) {
    const double* v = t[st];
    const double* r[2] = {t[(st + 1) % 3], t[(st + 2) % 3]};
    for (const auto& [i, j] : hull.edges) {
      if (i != sv && j != sv) continue;
      const double* w = &hull.xyz[3 * (i == sv ? j : i)];
      for (int k = 0; k < 2; ++k) {
        // T's third corner on one side; 0: T's own plane, tried above.
        const int so = side(v, r[k], w, r[1 - k]);
        if (so == 0) continue;
        bool apart = true;
        for (size_t x = 0; x < nv && apart; ++x) apart = side(v, r[k], w, &hull.xyz[3 * x]) * so <= 0;
        if (apart) return false;
      }
    }
    return true;
  }
  // Certain hits, cheaper than the full test: a corner strictly inside; a
  // triangle edge crossing a facet properly (it passes from the outer to
  // the inner side there); a hull edge crossing the triangle properly (a
  // plane cutting an edge of a convex body transversally meets its interior).
  for (const double* p : {a, b, c})
    if (geom::point_in_convex_hull(p, hull) == geom::Location::Inside) return true;
  for (int e = 0; e < 3; ++e) {
    if (same(t[e], t[(e + 1) % 3])) continue;
    for (size_t i = 0; i < f.size(); i += 3)
      if (geom::segment_triangle(t[e], t[(e + 1) % 3], &hull.xyz[3 * f[i]],
                                 &hull.xyz[3 * f[i + 1]], &hull.xyz[3 * f[i + 2]]) ==
          geom::SegTri::Cross)
        return true;
  }
  if (!same(a, b) && !same(b, c) && !same(a, c))
    for (const auto& [i, j] : hull.edges)
      if (geom::segment_triangle(&hull.xyz[3 * i], &hull.xyz[3 * j], a, b, c) == geom::SegTri::Cross)
        return true;
  return geom::triangle_meets_convex_hull(a, b, c, hull);
}

}  // namespace mg::front3d
