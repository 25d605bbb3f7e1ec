#include "improve/surface_swap.h"

#include <algorithm>
#include <cmath>

#include "geom/predicates.h"
#include "improve/edge_swap.h"

namespace mg::improve {

using namespace surf;

namespace {

using swap::Quad;
using swap::quad_of;

const Vec3& cn(const SurfaceData& d, Index t, int k) { return d.cn[3 * size_t(t) + size_t(k % 3)]; }

double pair_before(const SurfaceData& d, const Quad& q) { return swap::pair_before(d, q, min_angle_sine); }
double pair_after(const SurfaceData& d, const Quad& q) { return swap::pair_after(d, q, min_angle_sine); }

// Structural conditions: one face, not a segment, all four points with a
// single fan (so the walk below sees all of c's edges), c-e not an edge yet.
bool allowed(const SurfaceData& d, const SurfaceTopology& topo, const Quad& q) {
  return q.c != q.e && d.face[size_t(q.t)] == d.face[size_t(q.u)] && d.one_fan[size_t(q.a)] &&
         d.one_fan[size_t(q.b)] && d.one_fan[size_t(q.c)] && d.one_fan[size_t(q.e)] &&
         !d.segments.count(surface_edge_key(q.a, q.b)) && !fan_has_edge(d, topo, q.t, q.c, q.e);
}

// The geometric conditions of a swap (see surface_swap.h).
bool geometry_ok(const SurfaceData& d, const Quad& q, const SurfaceSwapRules& r) {
  const Vec3 &A = d.p(q.a), &B = d.p(q.b), &C = d.p(q.c), &E = d.p(q.e);
  const Vec3 &nA = cn(d, q.t, q.k), &nB = cn(d, q.t, q.k + 1), &nC = cn(d, q.t, q.k + 2), &nE = cn(d, q.u, q.m + 2);
  // Exact orientation in the tangent plane of the pair (mean corner normal).
  Vec3 n{nA[0] + nB[0] + nC[0] + nE[0], nA[1] + nB[1] + nC[1] + nE[1], nA[2] + nB[2] + nC[2] + nE[2]};
  const double ln = norm(n);
  if (!(ln > 0)) return false;
  n = {n[0] / ln, n[1] / ln, n[2] / ln};
  Vec3 e1, e2;
  tangent_frame(n, e1, e2);
  auto map = [&](const Vec3& x, double* out) {
    const Vec3 u = sub(x, A);
    out[0] = dot(u, e1), out[1] = dot(u, e2);
  };
  double a2[2], b2[2], c2[2], e2d[2];
  map(A, a2), map(B, b2), map(C, c2), map(E, e2d);
  if (pred::orient2d(c2, a2, e2d) <= 0 || pred::orient2d(e2d, b2, c2) <= 0) return false;
  // Normals along the surface, not worse than min(before, floor).
  const Vec3 nt[3] = {nA, nB, nC}, nu[3] = {nB, nA, nE};
  const double before = std::min(normal_alignment(A, B, C, nt), normal_alignment(B, A, E, nu));
  const Vec3 n1[3] = {nC, nA, nE}, n2[3] = {nE, nB, nC};
  const double after = std::min(normal_alignment(C, A, E, n1), normal_alignment(E, B, C, n2));
  if (!(after >= std::min(before, r.min_normal_cos))) return false;
  // Nearly coplanar relative to its size: the swap replaces one half of
  // the boundary of the tet (a, b, c, e) by the other, so it moves the
  // surface by about the tet's height. With l = max(|ab|, |ce|) and d the
  // distance of the lines ab and ce, 6 vol = |ab| |ce| d sin(angle), so
  // 6 vol / (|ab| |ce| l) <= d / l bounds the move relative to the size.
  // (Unlike the dihedral angle of a pair, this stays meaningful for a
  // sliver, whose normal is ill-conditioned.)
  const double lab = norm(sub(B, A)), lce = norm(sub(E, C));
  const double six_vol = std::abs(dot(cross(sub(B, A), sub(C, A)), sub(E, A)));
  return six_vol <= r.max_gap * lab * lce * std::max(lab, lce);
}

// (a, b) -> (c, e) (edge_swap.h); corner normals travel with their points
// (same face).
void do_swap(SurfaceData& d, SurfaceTopology& topo, const Quad& q) {
  const size_t t3 = 3 * size_t(q.t), u3 = 3 * size_t(q.u);
  const Vec3 nA = cn(d, q.t, q.k), nB = cn(d, q.t, q.k + 1), nC = cn(d, q.t, q.k + 2), nE = cn(d, q.u, q.m + 2);
  swap::swap_diagonal(d, topo, q);
  d.cn[t3] = nC, d.cn[t3 + 1] = nA, d.cn[t3 + 2] = nE;
  d.cn[u3] = nE, d.cn[u3 + 1] = nB, d.cn[u3 + 2] = nC;
}

}  // namespace

int& SurfaceValence::count_of(Index p, Index f) {
  for (Index i = begin[size_t(p)]; i < begin[size_t(p) + 1]; ++i)
    if (face[size_t(i)] == f) return count[size_t(i)];
  assert(false && "point not in a triangle of that face");
  return count[0];
}

int SurfaceValence::ideal_of(Index p, Index f) const {
  for (Index i = begin[size_t(p)]; i < begin[size_t(p) + 1]; ++i)
    if (face[size_t(i)] == f) return ideal[size_t(i)];
  assert(false && "point not in a triangle of that face");
  return 6;
}

SurfaceValence surface_valence(const SurfaceData& d) {
  const SurfaceTopology topo = build_surface_topology(d);
  return surface_valence(d, topo);
}

SurfaceValence surface_valence(const SurfaceData& d, const SurfaceTopology& topo) {
  SurfaceValence val;
  val.begin.assign(size_t(d.num_points()) + 1, 0);
  std::vector<double> angle;
  for (Index p = 0; p < d.num_points(); ++p) {
    const Index* s = topo.star_of(p);
    const Index first = Index(val.face.size());
    for (Index j = 0; j < topo.star_size(p); ++j) {
      const Index f = d.face[size_t(s[j])];
      Index i = first;
      while (i < Index(val.face.size()) && val.face[size_t(i)] != f) ++i;
      if (i == Index(val.face.size())) {
        val.face.push_back(f);
        val.count.push_back(0);
        angle.push_back(0);
      }
      val.count[size_t(i)]++;
      int k = 0;
      while (d.v(s[j], k) != p) ++k;
      const Vec3 u = sub(d.p(d.v(s[j], (k + 1) % 3)), d.p(p)), w = sub(d.p(d.v(s[j], (k + 2) % 3)), d.p(p));
      angle[size_t(i)] += std::atan2(norm(cross(u, w)), dot(u, w));
    }
    val.begin[size_t(p) + 1] = Index(val.face.size());
    for (Index i = first; i < Index(val.face.size()); ++i)
      val.ideal.push_back(d.movable[size_t(p)] ? 6 : std::max(1, int(std::lround(angle[size_t(i)] * 3.0 / M_PI))));
  }
  return val;
}

long long valence_defect(const SurfaceValence& val) {
  long long s = 0;
  for (size_t i = 0; i < val.count.size(); ++i) s += (long long)(val.count[i] - val.ideal[i]) * (val.count[i] - val.ideal[i]);
  return s;
}

long long surface_swap_valence_pass(SurfaceData& d, SurfaceTopology& topo, SurfaceValence& val,
                                    const SurfaceSwapRules& r) {
  long long swaps = 0;
  for (Index t = 0; t < d.num_triangles(); ++t)
    for (int k = 0; k < 3; ++k) {
      Quad q;
      if (!quad_of(d, topo, t, k, q) || q.c == q.e || d.face[size_t(q.t)] != d.face[size_t(q.u)]) continue;
      const Index f = d.face[size_t(t)];
      int &na = val.count_of(q.a, f), &nb = val.count_of(q.b, f), &nc = val.count_of(q.c, f), &ne = val.count_of(q.e, f);
      auto sq = [](int x) { return x * x; };
      // a, b lose a triangle, c, e gain one.
      const int ia = val.ideal_of(q.a, f), ib = val.ideal_of(q.b, f), ic = val.ideal_of(q.c, f), ie = val.ideal_of(q.e, f);
      const int before = sq(na - ia) + sq(nb - ib) + sq(nc - ic) + sq(ne - ie);
      const int after = sq(na - 1 - ia) + sq(nb - 1 - ib) + sq(nc + 1 - ic) + sq(ne + 1 - ie);
      if (after >= before) continue;
      if (pair_after(d, q) < std::min(pair_before(d, q), r.valence_floor_sine)) continue;
      if (!allowed(d, topo, q) || !geometry_ok(d, q, r)) continue;
      do_swap(d, topo, q);
      na--, nb--, nc++, ne++;
      ++swaps;
    }
  return swaps;
}

long long surface_swap_angle_pass(SurfaceData& d, SurfaceTopology& topo, SurfaceValence& val,
                                  const SurfaceSwapRules& r) {
  std::vector<double> sine(size_t(d.num_triangles()));
  for (Index t = 0; t < d.num_triangles(); ++t) sine[size_t(t)] = min_angle_sine(d.p(d.v(t, 0)), d.p(d.v(t, 1)), d.p(d.v(t, 2)));
  long long swaps = 0;
  for (Index t = 0; t < d.num_triangles(); ++t)
    for (int k = 0; k < 3; ++k) {
      Quad q;
      if (!quad_of(d, topo, t, k, q) || q.u < t || d.face[size_t(q.t)] != d.face[size_t(q.u)]) continue;
      const double s_t = min_angle_sine(d.p(q.c), d.p(q.a), d.p(q.e));
      const double s_u = min_angle_sine(d.p(q.e), d.p(q.b), d.p(q.c));
      // A margin so nearly cocircular pairs do not flip back and forth.
      if (!(std::min(s_t, s_u) > std::min(sine[size_t(q.t)], sine[size_t(q.u)]) + 1e-12)) continue;
      if (!allowed(d, topo, q)) continue;
      const Index f = d.face[size_t(t)];
      int &na = val.count_of(q.a, f), &nb = val.count_of(q.b, f), &nc = val.count_of(q.c, f), &ne = val.count_of(q.e, f);
      if (std::min(sine[size_t(q.t)], sine[size_t(q.u)]) >= r.angle_valence_guard_sine) {
        const int ia = val.ideal_of(q.a, f), ib = val.ideal_of(q.b, f), ic = val.ideal_of(q.c, f), ie = val.ideal_of(q.e, f);
        auto sq = [](int x) { return x * x; };
        const int before = sq(na - ia) + sq(nb - ib) + sq(nc - ic) + sq(ne - ie);
        const int after = sq(na - 1 - ia) + sq(nb - 1 - ib) + sq(nc + 1 - ic) + sq(ne + 1 - ie);
        if (after > before) continue;
      }
      if (!geometry_ok(d, q, r)) continue;
      do_swap(d, topo, q);
      na--, nb--, nc++, ne++;
      sine[size_t(q.t)] = s_t;
      sine[size_t(q.u)] = s_u;
      ++swaps;
    }
  return swaps;
}

}  // namespace mg::improve
