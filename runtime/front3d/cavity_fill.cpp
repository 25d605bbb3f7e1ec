#include "front3d/cavity_fill.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "front3d/free_zone3d.h"
#include "geom/predicates.h"
#include "mesh/element_quality.h"

namespace mg::front3d {
namespace {

struct Apex {
  bool is_new;
  Index v;
  Vec3 x;
  double q;
};

// Smallest radius ratio of the cone, or -1 if a cone tet is not positive.
double cone_quality(const Mesh& m, const std::vector<std::array<Index, 3>>& faces, const Apex& a) {
  double q = 1e300;
  for (const auto& f : faces) {
    if (!a.is_new && (f[0] == a.v || f[1] == a.v || f[2] == a.v)) continue;
    if (pred::orient3d(m.point(f[0]).data(), m.point(f[1]).data(), m.point(f[2]).data(),
                       a.x.data()) <= 0)
      return -1;
    q = std::min(q, tet_radius_ratio(m.point(f[0]), m.point(f[1]), m.point(f[2]), a.x));
  }
  return q;
}

bool clear_of_others(const Mesh& m, const std::vector<std::array<Index, 3>>& faces,
                     const std::vector<std::array<Index, 3>>& others, const Apex& a) {
  if (others.empty()) return true;
  std::set<Index> others_pts;
  for (const auto& f : others) others_pts.insert(f.begin(), f.end());
  for (const auto& f : faces) {
    if (!a.is_new && (f[0] == a.v || f[1] == a.v || f[2] == a.v)) continue;
    std::vector<double> xyz;
    for (Index v : f) xyz.insert(xyz.end(), m.point(v).begin(), m.point(v).end());
    xyz.insert(xyz.end(), a.x.begin(), a.x.end());
    const int facets[12] = {0, 2, 1, 0, 3, 2, 0, 1, 3, 1, 2, 3};  // outward
    const geom::ConvexHull tet(xyz, facets);
    for (Index p : others_pts) {
      if (p == f[0] || p == f[1] || p == f[2] || (!a.is_new && p == a.v)) continue;
      if (point_blocks(m.point(p).data(), tet)) return false;
    }
    for (const auto& o : others)
      if (triangle_blocks(m.point(o[0]).data(), m.point(o[1]).data(), m.point(o[2]).data(), tet))
        return false;
  }
  return true;
}

}  // namespace

CavityFill star_fill(const Mesh& m, const std::vector<std::array<Index, 3>>& faces,
                     const std::vector<std::array<Index, 3>>& others, double min_quality) {
  CavityFill out;
  if (faces.size() < 4) return out;
  std::set<Index> verts;
  for (const auto& f : faces) verts.insert(f.begin(), f.end());
  std::vector<Apex> cand;
  Vec3 c{0, 0, 0};
  for (Index v : verts) {
    cand.push_back({false, v, m.point(v), 0});
    for (int k = 0; k < 3; ++k) c[k] += m.point(v)[k] / static_cast<double>(verts.size());
  }
  cand.push_back({true, -1, c, 0});
  // More new apexes: half way from the centroid to each vertex, and over
  // each face's centroid along its (inward) normal at 0.3 and 0.6 of its
  // size.
  for (Index v : verts) {
    Vec3 x;
    for (int k = 0; k < 3; ++k) x[k] = 0.5 * (c[k] + m.point(v)[k]);
    cand.push_back({true, -1, x, 0});
  }
  for (const auto& f : faces) {
    const Vec3 &a = m.point(f[0]), &b = m.point(f[1]), &d = m.point(f[2]);
    const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
    const double w[3] = {d[0] - a[0], d[1] - a[1], d[2] - a[2]};
    const double n[3] = {u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2],
                         u[0] * w[1] - u[1] * w[0]};
    const double nl = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    if (!(nl > 0)) continue;
    const double size = std::sqrt(nl);  // ~ edge length
    for (double t : {0.3, 0.6}) {
      Vec3 x;
      for (int k = 0; k < 3; ++k) x[k] = (a[k] + b[k] + d[k]) / 3 + t * size * n[k] / nl;
      cand.push_back({true, -1, x, 0});
    }
  }
  std::vector<Apex> good;
  for (Apex& a : cand) {
    a.q = cone_quality(m, faces, a);
    if (a.q >= min_quality && a.q > 0) good.push_back(a);
  }
  std::sort(good.begin(), good.end(), [](const Apex& x, const Apex& y) { return x.q > y.q; });
  for (const Apex& a : good)
    if (clear_of_others(m, faces, others, a)) {
      out.ok = true;
      out.new_point = a.is_new;
      out.apex = a.v;
      out.x = a.x;
      out.min_quality = a.q;
      return out;
    }
  return out;
}

}  // namespace mg::front3d
