#include "improve/surface_data.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>

namespace mg::improve {
namespace surf {

Vec3 sub(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
double norm(const Vec3& a) { return std::sqrt(dot(a, a)); }

void tangent_frame(const Vec3& n, Vec3& e1, Vec3& e2) {
  // Cross with the axis least aligned with n: never near-parallel.
  int axis = 0;
  for (int i = 1; i < 3; ++i)
    if (std::abs(n[size_t(i)]) < std::abs(n[size_t(axis)])) axis = i;
  Vec3 a{0, 0, 0};
  a[size_t(axis)] = 1;
  e1 = cross(n, a);
  const double l = norm(e1);
  e1 = {e1[0] / l, e1[1] / l, e1[2] / l};
  e2 = cross(n, e1);  // e1 x (n x e1) = n
}

double min_angle_sine(const Vec3& a, const Vec3& b, const Vec3& c) {
  const double lab = norm(sub(a, b)), lbc = norm(sub(b, c)), lca = norm(sub(c, a));
  const double twice_area = norm(cross(sub(b, a), sub(c, a)));
  const double denom = lab * lbc * lca / std::min({lab, lbc, lca});
  return denom > 0 ? twice_area / denom : 0.0;
}

double min_angle_deg(const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3* q[3] = {&a, &b, &c};
  double m = 180;
  for (int k = 0; k < 3; ++k) {
    const Vec3 u = sub(*q[(k + 1) % 3], *q[k]), w = sub(*q[(k + 2) % 3], *q[k]);
    m = std::min(m, std::atan2(norm(cross(u, w)), dot(u, w)) * 180.0 / M_PI);
  }
  return m;
}

double normal_alignment(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3* n) {
  const Vec3 nt = cross(sub(b, a), sub(c, a));
  const double l = norm(nt);
  if (!(l > 0)) return -1;
  double m = 1;
  for (int k = 0; k < 3; ++k) m = std::min(m, dot(nt, n[k]) / l);
  return m;
}

}  // namespace surf

using namespace surf;

void rebuild_stars(const SurfaceData& d, SurfaceTopology& topo) {
  const size_t np = size_t(d.num_points()), nt = size_t(d.num_triangles());
  topo.star_begin.assign(np + 1, 0);
  for (Index v : d.tri) topo.star_begin[size_t(v) + 1]++;
  for (size_t p = 0; p < np; ++p) topo.star_begin[p + 1] += topo.star_begin[p];
  topo.star.resize(d.tri.size());
  std::vector<Index> fill(topo.star_begin.begin(), topo.star_begin.end() - 1);
  for (size_t t = 0; t < nt; ++t)
    for (int k = 0; k < 3; ++k) topo.star[size_t(fill[size_t(d.tri[3 * t + size_t(k)])]++)] = Index(t);
}

SurfaceTopology build_surface_topology(const SurfaceData& d) {
  SurfaceTopology topo;
  rebuild_stars(d, topo);
  // Neighbours from the stars (a handful of triangles each, no sorting):
  // edge a->b of t has neighbour u iff u is the only other triangle of a's
  // star with both a and b, and runs b->a.
  topo.nbr.assign(d.tri.size(), -1);
  for (Index t = 0; t < d.num_triangles(); ++t)
    for (int k = 0; k < 3; ++k) {
      const Index a = d.v(t, k), b = d.v(t, (k + 1) % 3);
      Index other = -1;
      int count = 0;
      bool opposite = false;
      const Index* s = topo.star_of(a);
      for (Index j = 0; j < topo.star_size(a); ++j) {
        const Index u = s[j];
        if (u == t) continue;
        for (int m = 0; m < 3; ++m)
          if (d.v(u, m) == b) {
            ++count;
            other = u;
            opposite = d.v(u, (m + 1) % 3) == a;
          }
      }
      if (count == 1 && opposite) topo.nbr[3 * size_t(t) + size_t(k)] = other;
    }
  return topo;
}

bool fan_has_edge(const SurfaceData& d, const SurfaceTopology& topo, Index t, Index c, Index e) {
  // Around c across the edges ending at c (edge (k+2)%3 of a triangle
  // whose corner k is c), then, if the fan is open, the other way.
  for (int dir = 0; dir < 2; ++dir) {
    Index u = t;
    for (int steps = 0; steps < 1000; ++steps) {
      int k = 0;
      while (d.v(u, k) != c) ++k;
      if (d.v(u, (k + 1) % 3) == e || d.v(u, (k + 2) % 3) == e) return true;
      u = topo.nbr[3 * size_t(u) + size_t(dir == 0 ? (k + 2) % 3 : k)];
      if (u == t) return false;  // closed fan, all seen
      if (u < 0) break;
    }
  }
  return false;
}

namespace {

// p's star is one fan: closed, or open with both ends on unshared edges,
// every triangle reached by walking across the shared edges at p.
bool one_fan(const SurfaceData& d, const SurfaceTopology& topo, Index p) {
  const Index n = topo.star_size(p);
  const Index t0 = topo.star_of(p)[0];
  Index seen = 1;
  for (int dir = 0; dir < 2; ++dir) {
    Index u = t0;
    while (seen <= n) {
      int k = 0;
      while (d.v(u, k) != p) ++k;
      u = topo.nbr[3 * size_t(u) + size_t(dir == 0 ? (k + 2) % 3 : k)];
      if (u == t0) return seen == n;  // closed
      if (u < 0) break;
      ++seen;
    }
  }
  return seen == n;
}

}  // namespace

SurfaceData surface_data(const Mesh& m, const std::vector<char>& fixed, const FaceProjector& project,
                         SurfaceTopology* topo_out) {
  SurfaceData d;
  d.x = m.points();
  d.tri.reserve(3 * size_t(m.num_triangles()));
  d.face.reserve(size_t(m.num_triangles()));
  for (const Triangle& t : m.triangles()) {
    for (Index v : t.v) d.tri.push_back(v);
    d.face.push_back(t.face);
  }
  for (const Segment& s : m.segments()) d.segments.insert(surface_edge_key(s.v[0], s.v[1]));
  SurfaceTopology topo = build_surface_topology(d);
  const size_t np = size_t(d.num_points());
  d.movable.assign(np, 0);
  d.one_fan.assign(np, 0);
  for (size_t p = 0; p < np; ++p) {
    const Index n = topo.star_size(Index(p));
    if (n == 0) continue;
    d.one_fan[p] = one_fan(d, topo, Index(p));
    if (n < 3 || (p < fixed.size() && fixed[p])) continue;
    const Index* s = topo.star_of(Index(p));
    bool ok = true;
    for (Index j = 0; j < n && ok; ++j) {
      ok = d.face[size_t(s[j])] == d.face[size_t(s[0])];
      for (int k = 0; k < 3 && ok; ++k) {
        // The two edges of s[j] at p must have neighbours.
        const Index a = d.v(s[j], k), b = d.v(s[j], (k + 1) % 3);
        if (a == Index(p) || b == Index(p)) ok = topo.nbr[3 * size_t(s[j]) + size_t(k)] >= 0;
      }
    }
    // One fan (not two cones meeting at p): walk around p across the edges
    // ending at p.
    Index t = s[0], steps = 0;
    while (ok) {
      int k = 0;
      while (d.v(t, k) != Index(p)) ++k;
      t = topo.nbr[3 * size_t(t) + size_t((k + 2) % 3)];
      ++steps;
      if (t == s[0] || steps > n) break;
    }
    d.movable[p] = ok && steps == n && t == s[0];
  }
  // Corner normals: one projection per (point, face) pair met, on a copy.
  d.cn.resize(d.tri.size());
  for (size_t p = 0; p < np; ++p) {
    const Index* s = topo.star_of(Index(p));
    for (Index j = 0; j < topo.star_size(Index(p)); ++j) {
      const Index t = s[j];
      Vec3 n{0, 0, 0};
      bool found = false;
      for (Index i = 0; i < j && !found; ++i)
        if (d.face[size_t(s[i])] == d.face[size_t(t)])
          for (int k = 0; k < 3; ++k)
            if (d.v(s[i], k) == Index(p)) n = d.cn[3 * size_t(s[i]) + size_t(k)], found = true;
      if (!found) {
        Vec3 q = d.x[p];
        n = project(d.face[size_t(t)], q);
      }
      for (int k = 0; k < 3; ++k)
        if (d.v(t, k) == Index(p)) d.cn[3 * size_t(t) + size_t(k)] = n;
    }
  }
  if (topo_out) *topo_out = std::move(topo);
  return d;
}

void write_back(const SurfaceData& d, Mesh& m) {
  assert(d.num_points() == m.num_points() && d.num_triangles() == m.num_triangles());
  for (Index p = 0; p < d.num_points(); ++p) m.point(p) = d.x[size_t(p)];
  for (Index t = 0; t < d.num_triangles(); ++t) {
    Triangle& tr = m.triangle(t);
    for (int k = 0; k < 3; ++k) tr.v[size_t(k)] = d.v(t, k);
    tr.face = d.face[size_t(t)];
  }
}

double surface_min_angle(const SurfaceData& d) {
  // The smallest angle of a triangle is at most 60 degrees, where the sine
  // is increasing: the smallest sine gives the smallest angle.
  double m = 1;
  for (Index t = 0; t < d.num_triangles(); ++t) m = std::min(m, min_angle_sine(d.p(d.v(t, 0)), d.p(d.v(t, 1)), d.p(d.v(t, 2))));
  return d.num_triangles() ? std::asin(std::clamp(m, 0.0, 1.0)) * 180.0 / M_PI : 0.0;
}

double surface_min_normal_cos(const SurfaceData& d) {
  double m = 1;
  for (Index t = 0; t < d.num_triangles(); ++t)
    m = std::min(m, normal_alignment(d.p(d.v(t, 0)), d.p(d.v(t, 1)), d.p(d.v(t, 2)), &d.cn[3 * size_t(t)]));
  return m;
}

std::vector<double> surface_node_sizes(const SurfaceData& d, const SizeAt& h) {
  std::vector<double> node_h(size_t(d.num_points()), 0.0);
  std::vector<char> used(node_h.size(), 0);
  for (Index v : d.tri) used[size_t(v)] = 1;
  for (size_t p = 0; p < node_h.size(); ++p)
    if (used[p]) node_h[p] = h(d.x[p]);
  return node_h;
}

double surface_functional(const SurfaceData& d, const SurfaceTopology& topo, const std::vector<double>& node_h,
                          const FunctionalOptions& o) {
  const double kScaleFree = 1.0 / (12.0 * std::sqrt(3.0));
  double err = 0;
  for (Index t = 0; t < d.num_triangles(); ++t) {
    const Vec3 &a = d.p(d.v(t, 0)), &b = d.p(d.v(t, 1)), &c = d.p(d.v(t, 2));
    const double area = 0.5 * norm(cross(sub(b, a), sub(c, a)));
    if (!(area > 0)) return std::numeric_limits<double>::infinity();
    const double perim = norm(sub(a, b)) + norm(sub(b, c)) + norm(sub(c, a));
    double s = o.shape == ShapeTerm::Paper ? perim / area : kScaleFree * perim * perim / area;
    if (o.shape_power != 1.0) s = std::pow(s, o.shape_power);
    err += s;
  }
  if (o.edge_weight == 0) return err;
  for (Index t = 0; t < d.num_triangles(); ++t)
    for (int k = 0; k < 3; ++k) {
    // Each shared edge once (from its lower triangle), unshared ones too.
    const Index nb = topo.nbr[3 * size_t(t) + size_t(k)];
    if (nb >= 0 && nb < t) continue;
    const Index u = d.v(t, k), w = d.v(t, (k + 1) % 3);
    const double he = 0.5 * (node_h[size_t(u)] + node_h[size_t(w)]);
    const double l = norm(sub(d.p(u), d.p(w)));
    if (l > 0 && he > 0) err += o.edge_weight * (he / l + l / he);
  }
  return err;
}

}  // namespace mg::improve
