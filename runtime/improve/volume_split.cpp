#include "improve/volume_split.h"

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "geom/predicates.h"

namespace mg::improve {
namespace {

// The live tets around edge (a, b).
std::vector<Index> ring_of(const VolumeData& d, Index a, Index b) {
  std::vector<Index> r;
  for (Index t : d.star[size_t(a)]) {
    const TetV& v = d.t(t);
    if (std::find(v.begin(), v.end(), b) != v.end()) r.push_back(t);
  }
  return r;
}

// Is some face of the ring through a and b a surface triangle?
bool on_surface(const VolumeData& d, const std::vector<Index>& ring, Index a, Index b) {
  for (Index t : ring)
    for (Index c : d.t(t))
      if (c != a && c != b && d.is_protected(a, b, c)) return true;
  return false;
}

// Worst measure of the split ring with the new point at q; -1 if a new tet
// is not positive (exact).
double split_quality(const VolumeData& d, const std::vector<Index>& ring, Index a, Index b, const double* q,
                     TetMeasure m) {
  double worst = 2;
  for (Index t : ring) {
    const TetV& v = d.t(t);
    for (Index gone : {a, b}) {
      const double* c[4];
      for (int k = 0; k < 4; ++k) c[k] = v[size_t(k)] == gone ? q : d.p(v[size_t(k)]);
      if (pred::orient3d(c[0], c[1], c[2], c[3]) <= 0) return -1;
      worst = std::min(worst, tet_measure(c[0], c[1], c[2], c[3], m));
    }
  }
  return worst;
}

// Tries to split the interior edges of tet t, longest first.
bool split_tet(VolumeData& d, Index t, const VolumeSplitOptions& o) {
  const TetV v = d.t(t);
  std::vector<std::pair<double, std::pair<Index, Index>>> edges;
  for (int i = 0; i < 4; ++i)
    for (int j = i + 1; j < 4; ++j) {
      const double* p = d.p(v[size_t(i)]);
      const double* q = d.p(v[size_t(j)]);
      const double l2 = (p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) + (p[2] - q[2]) * (p[2] - q[2]);
      edges.push_back({-l2, {v[size_t(i)], v[size_t(j)]}});
    }
  std::sort(edges.begin(), edges.end());
  for (const auto& [neg_l2, e] : edges) {
    const auto [a, b] = e;
    const std::vector<Index> ring = ring_of(d, a, b);
    if (ring.size() < 3 || static_cast<int>(ring.size()) > o.max_ring || on_surface(d, ring, a, b)) continue;
    double old_worst = 2;
    double cen[3] = {0, 0, 0};
    int nc = 0;
    std::vector<Index> seen;
    for (Index r : ring) {
      old_worst = std::min(old_worst, d.measure(r, o.measure));
      for (Index c : d.t(r))
        if (std::find(seen.begin(), seen.end(), c) == seen.end()) {
          seen.push_back(c);
          for (int k = 0; k < 3; ++k) cen[k] += d.p(c)[k];
          ++nc;
        }
    }
    for (double& x : cen) x /= nc;
    const double* A = d.p(a);
    const double* B = d.p(b);
    const double mid[3] = {(A[0] + B[0]) / 2, (A[1] + B[1]) / 2, (A[2] + B[2]) / 2};
    double best_q[3] = {mid[0], mid[1], mid[2]}, best = -1;
    for (double w : {0.0, 0.25, 0.5, 0.75, 1.0}) {
      const double q[3] = {mid[0] + w * (cen[0] - mid[0]), mid[1] + w * (cen[1] - mid[1]),
                           mid[2] + w * (cen[2] - mid[2])};
      const double s = split_quality(d, ring, a, b, q, o.measure);
      if (s > best) best = s, best_q[0] = q[0], best_q[1] = q[1], best_q[2] = q[2];
    }
    if (!(best >= old_worst + o.min_gain)) continue;
    // Apply: the new free point, then the two halves of every ring tet.
    const Index m = d.num_points();
    d.xyz.insert(d.xyz.end(), best_q, best_q + 3);
    d.fixed.push_back(0);
    d.star.emplace_back();
    for (Index r : ring) {
      const TetV rv = d.t(r);
      const int dom = d.domain[size_t(r)];
      d.remove_tet(r);
      for (Index gone : {a, b}) {
        TetV nv = rv;
        for (Index& x : nv)
          if (x == gone) x = m;
        d.add_tet(nv, dom);
      }
    }
    return true;
  }
  return false;
}

}  // namespace

long long split_worst(VolumeData& d, const VolumeSplitOptions& o) {
  std::vector<std::pair<double, Index>> bad;
  for (Index t = 0; t < d.num_slots(); ++t)
    if (d.alive[size_t(t)]) {
      const double q = d.measure(t, o.measure);
      if (q < o.below) bad.push_back({q, t});
    }
  std::sort(bad.begin(), bad.end());
  long long splits = 0;
  for (const auto& [q0, t] : bad) {
    // A split earlier in the pass may have removed or replaced t.
    if (!d.alive[size_t(t)] || d.measure(t, o.measure) >= o.below) continue;
    if (split_tet(d, t, o)) ++splits;
  }
  return splits;
}

}  // namespace mg::improve
