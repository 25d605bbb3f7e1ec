#include "improve/plane_data.h"

#include <algorithm>
#include <cmath>

#include "geom/predicates.h"

namespace mg::improve {

PlaneData plane_data(const Mesh& m) {
  assert(m.dim() == 2);
  PlaneData d;
  const Index np = m.num_points();
  d.xy.resize(2 * size_t(np));
  for (Index i = 0; i < np; ++i) {
    d.xy[2 * size_t(i)] = m.point(i)[0];
    d.xy[2 * size_t(i) + 1] = m.point(i)[1];
  }
  d.tri.reserve(3 * size_t(m.num_triangles()));
  d.domain.reserve(size_t(m.num_triangles()));
  for (const Triangle& t : m.triangles()) {
    d.tri.insert(d.tri.end(), t.v.begin(), t.v.end());
    d.domain.push_back(t.domain);
  }
  d.fixed.assign(size_t(np), 0);
  for (const Segment& s : m.segments()) {
    d.segments.push_back({s.v[0], s.v[1]});
    d.fixed[size_t(s.v[0])] = d.fixed[size_t(s.v[1])] = 1;
  }
  // Points on an unshared edge or between domains, and unused points.
  const PlaneTopology topo = build_topology(d);
  for (Index p = 0; p < np; ++p) {
    if (topo.star_size(p) == 0) d.fixed[size_t(p)] = 1;
    const Index* s = topo.star_of(p);
    for (Index k = 1; k < topo.star_size(p); ++k)
      if (d.domain[size_t(s[k])] != d.domain[size_t(s[0])]) d.fixed[size_t(p)] = 1;
  }
  for (Index t = 0; t < d.num_triangles(); ++t)
    for (int k = 0; k < 3; ++k)
      if (topo.nbr[3 * size_t(t) + size_t(k)] < 0)
        d.fixed[size_t(d.v(t, k))] = d.fixed[size_t(d.v(t, (k + 1) % 3))] = 1;
  return d;
}

void write_back(const PlaneData& d, Mesh& m) {
  assert(d.num_points() == m.num_points() && d.num_triangles() == m.num_triangles());
  for (Index i = 0; i < d.num_points(); ++i) {
    m.point(i)[0] = d.xy[2 * size_t(i)];
    m.point(i)[1] = d.xy[2 * size_t(i) + 1];
  }
  for (Index t = 0; t < d.num_triangles(); ++t) {
    Triangle& tr = m.triangle(t);
    tr.v = {d.v(t, 0), d.v(t, 1), d.v(t, 2)};
    tr.domain = d.domain[size_t(t)];
  }
}

PlaneTopology build_topology(const PlaneData& d) {
  PlaneTopology topo;
  const size_t np = size_t(d.num_points()), nt = size_t(d.num_triangles());
  topo.star_begin.assign(np + 1, 0);
  for (Index v : d.tri) topo.star_begin[size_t(v) + 1]++;
  for (size_t i = 0; i < np; ++i) topo.star_begin[i + 1] += topo.star_begin[i];
  topo.star.resize(d.tri.size());
  std::vector<Index> fill(topo.star_begin.begin(), topo.star_begin.end() - 1);
  for (size_t t = 0; t < nt; ++t)
    for (int k = 0; k < 3; ++k) topo.star[size_t(fill[size_t(d.tri[3 * t + size_t(k)])]++)] = Index(t);
  // Neighbour across edge a->b: the triangle of b's star with edge b->a.
  topo.nbr.assign(3 * nt, -1);
  for (size_t t = 0; t < nt; ++t) {
    for (int k = 0; k < 3; ++k) {
      const Index a = d.tri[3 * t + size_t(k)], b = d.tri[3 * t + size_t((k + 1) % 3)];
      const Index* s = topo.star_of(b);
      // b's corner of u is at m, so u has edge b->a iff its next vertex is a.
      for (Index j = 0; j < topo.star_size(b); ++j) {
        const Index u = s[j];
        const Index* uv = &d.tri[3 * size_t(u)];
        const int m = uv[0] == b ? 0 : uv[1] == b ? 1 : 2;
        if (size_t(u) != t && uv[(m + 1) % 3] == a) {
          topo.nbr[3 * t + size_t(k)] = u;
          break;
        }
      }
    }
  }
  return topo;
}

bool positive(const PlaneData& d, Index t) {
  return pred::orient2d(d.p(d.v(t, 0)), d.p(d.v(t, 1)), d.p(d.v(t, 2))) > 0;
}

bool positive_with(const PlaneData& d, Index t, Index moved, const double* q) {
  const double* c[3];
  for (int k = 0; k < 3; ++k) c[k] = d.v(t, k) == moved ? q : d.p(d.v(t, k));
  return pred::orient2d(c[0], c[1], c[2]) > 0;
}

bool star_valid_with(const PlaneData& d, const PlaneTopology& topo, Index p, const double* q) {
  const Index* s = topo.star_of(p);
  for (Index j = 0; j < topo.star_size(p); ++j)
    if (!positive_with(d, s[j], p, q)) return false;
  return true;
}

namespace {

// Angle at a between b and c, in radians (atan2 of cross and dot is
// accurate also for tiny angles).
double corner_angle(const double* a, const double* b, const double* c) {
  const double ux = b[0] - a[0], uy = b[1] - a[1], vx = c[0] - a[0], vy = c[1] - a[1];
  return std::atan2(std::abs(ux * vy - uy * vx), ux * vx + uy * vy);
}

}  // namespace

double triangle_min_angle(const PlaneData& d, Index t) {
  const double *a = d.p(d.v(t, 0)), *b = d.p(d.v(t, 1)), *c = d.p(d.v(t, 2));
  const double m = std::min({corner_angle(a, b, c), corner_angle(b, c, a), corner_angle(c, a, b)});
  return m * 180.0 / M_PI;
}

double min_angle(const PlaneData& d) {
  double m = 180;
  for (Index t = 0; t < d.num_triangles(); ++t) m = std::min(m, triangle_min_angle(d, t));
  return d.num_triangles() ? m : 0.0;
}

}  // namespace mg::improve
