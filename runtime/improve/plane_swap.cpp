#include "improve/plane_swap.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_set>

#include "geom/predicates.h"
#include "improve/edge_swap.h"

namespace mg::improve {
namespace {

std::uint64_t edge_key(Index a, Index b) {
  if (a > b) std::swap(a, b);
  return (std::uint64_t(std::uint32_t(a)) << 32) | std::uint32_t(b);
}

double corner(const double* a, const double* b, const double* c) {
  const double ux = b[0] - a[0], uy = b[1] - a[1], vx = c[0] - a[0], vy = c[1] - a[1];
  return std::atan2(std::abs(ux * vy - uy * vx), ux * vx + uy * vy);
}

// Sine of the smallest angle: it lies opposite the shortest side, is at
// most 60 degrees, and sin is increasing there, so comparing sines compares
// the angles: sin = 2 area / (product of the two longer sides).
double min_angle_sine(const double* a, const double* b, const double* c) {
  const double lab = std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]));
  const double lbc = std::sqrt((b[0] - c[0]) * (b[0] - c[0]) + (b[1] - c[1]) * (b[1] - c[1]));
  const double lca = std::sqrt((c[0] - a[0]) * (c[0] - a[0]) + (c[1] - a[1]) * (c[1] - a[1]));
  const double twice_area = (b[0] - a[0]) * (c[1] - a[1]) - (c[0] - a[0]) * (b[1] - a[1]);
  const double denom = lab * lbc * lca / std::min({lab, lbc, lca});
  return denom > 0 ? twice_area / denom : -1.0;
}

using swap::Quad;
using swap::quad_of;

double pair_before(const PlaneData& d, const Quad& q) { return swap::pair_before(d, q, min_angle_sine); }
double pair_after(const PlaneData& d, const Quad& q) { return swap::pair_after(d, q, min_angle_sine); }
void do_swap(PlaneData& d, PlaneTopology& topo, const Quad& q) { swap::swap_diagonal(d, topo, q); }

bool swap_keeps_orientation(const PlaneData& d, const Quad& q) {
  return pred::orient2d(d.p(q.c), d.p(q.a), d.p(q.e)) > 0 && pred::orient2d(d.p(q.e), d.p(q.b), d.p(q.c)) > 0;
}

// Per pass: the constrained edges, looked up by key.
struct Constraints {
  std::unordered_set<std::uint64_t> edges;
  explicit Constraints(const PlaneData& d) {
    edges.reserve(d.segments.size() * 2);
    for (const auto& s : d.segments) edges.insert(edge_key(s[0], s[1]));
  }
  bool allows(const PlaneData& d, const Quad& q) const {
    return d.domain[size_t(q.t)] == d.domain[size_t(q.u)] && !edges.count(edge_key(q.a, q.b));
  }
};

// Triangle count of every point.
std::vector<int> valences(const PlaneData& d) {
  std::vector<int> n(size_t(d.num_points()), 0);
  for (Index v : d.tri) n[size_t(v)]++;
  return n;
}

}  // namespace

bool swappable(const PlaneData& d, const PlaneTopology& topo, Index t, int k) {
  Quad q;
  return quad_of(d, topo, t, k, q) && Constraints(d).allows(d, q);
}

std::vector<int> ideal_valence(const PlaneData& d, const PlaneTopology& topo) {
  std::vector<double> angle(size_t(d.num_points()), 0.0);
  for (Index t = 0; t < d.num_triangles(); ++t)
    for (int k = 0; k < 3; ++k)
      angle[size_t(d.v(t, k))] += corner(d.p(d.v(t, k)), d.p(d.v(t, (k + 1) % 3)), d.p(d.v(t, (k + 2) % 3)));
  // A point is inside iff all its star's edges are shared.
  std::vector<char> boundary(size_t(d.num_points()), 0);
  for (Index t = 0; t < d.num_triangles(); ++t)
    for (int k = 0; k < 3; ++k)
      if (topo.nbr[3 * size_t(t) + size_t(k)] < 0) boundary[size_t(d.v(t, k))] = boundary[size_t(d.v(t, (k + 1) % 3))] = 1;
  std::vector<int> ideal(size_t(d.num_points()), 6);
  for (size_t p = 0; p < ideal.size(); ++p)
    if (boundary[p]) ideal[p] = std::max(1, int(std::lround(angle[p] * 3.0 / M_PI)));
  return ideal;
}

long long valence_defect(const PlaneData& d, const std::vector<int>& ideal) {
  const std::vector<int> n = valences(d);
  long long s = 0;
  for (size_t p = 0; p < n.size(); ++p)
    if (n[p] > 0) s += (long long)(n[p] - ideal[p]) * (n[p] - ideal[p]);
  return s;
}

long long swap_valence_pass(PlaneData& d, PlaneTopology& topo, const std::vector<int>& ideal,
                            const SwapOptions& o) {
  const Constraints cons(d);
  const double floor_sine = std::sin(std::min(o.angle_floor, 60.0) * M_PI / 180.0);
  std::vector<int> n = valences(d);
  auto sq = [&](Index p, int delta) {
    const int x = n[size_t(p)] + delta - ideal[size_t(p)];
    return x * x;
  };
  long long swaps = 0;
  for (Index t = 0; t < d.num_triangles(); ++t)
    for (int k = 0; k < 3; ++k) {
      Quad q;
      if (!quad_of(d, topo, t, k, q)) continue;
      // a, b lose a triangle, c, e gain one.
      const int before = sq(q.a, 0) + sq(q.b, 0) + sq(q.c, 0) + sq(q.e, 0);
      const int after = sq(q.a, -1) + sq(q.b, -1) + sq(q.c, 1) + sq(q.e, 1);
      // The valence test first: the constraint lookup hashes the edge.
      if (after >= before || !cons.allows(d, q) || !swap_keeps_orientation(d, q)) continue;
      if (pair_after(d, q) < std::min(pair_before(d, q), floor_sine)) continue;
      do_swap(d, topo, q);
      n[size_t(q.a)]--, n[size_t(q.b)]--, n[size_t(q.c)]++, n[size_t(q.e)]++;
      ++swaps;
    }
  return swaps;
}

long long swap_angle_pass(PlaneData& d, PlaneTopology& topo) {
  const Constraints cons(d);
  // Each triangle's min-angle sine, updated for the two triangles of a swap.
  std::vector<double> sine(size_t(d.num_triangles()));
  for (Index t = 0; t < d.num_triangles(); ++t) sine[size_t(t)] = min_angle_sine(d.p(d.v(t, 0)), d.p(d.v(t, 1)), d.p(d.v(t, 2)));
  long long swaps = 0;
  for (Index t = 0; t < d.num_triangles(); ++t)
    for (int k = 0; k < 3; ++k) {
      Quad q;
      // Each edge once, from its lower triangle; cheap tests first.
      if (!quad_of(d, topo, t, k, q) || q.u < t || d.domain[size_t(q.t)] != d.domain[size_t(q.u)]) continue;
      const double s_t = min_angle_sine(d.p(q.c), d.p(q.a), d.p(q.e));
      const double s_u = min_angle_sine(d.p(q.e), d.p(q.b), d.p(q.c));
      // A margin, so that (nearly) cocircular quadrilaterals do not flip
      // back and forth on rounding.
      if (!(std::min(s_t, s_u) > std::min(sine[size_t(q.t)], sine[size_t(q.u)]) + 1e-12)) continue;
      if (!cons.allows(d, q) || !swap_keeps_orientation(d, q)) continue;
      do_swap(d, topo, q);
      sine[size_t(q.t)] = s_t;
      sine[size_t(q.u)] = s_u;
      ++swaps;
    }
  return swaps;
}

}  // namespace mg::improve
