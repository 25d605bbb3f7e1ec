#include "improve/volume_swap.h"

#include <algorithm>
#include <array>
#include <limits>
#include <vector>

#include "improve/volume_functional.h"

namespace mg::improve {
namespace {

constexpr double kNone = -std::numeric_limits<double>::infinity();

// Whether tet v contains point x.
inline bool has(const TetV& v, Index x) { return v[0] == x || v[1] == x || v[2] == x || v[3] == x; }

// (u, v): the two vertices of tet t other than a and b, ordered so that
// (a, b, u, v) is an even permutation of t's vertices (hence positive).
void other_two(const TetV& t, Index a, Index b, Index& u, Index& w) {
  // By the positions of a and b (pa != pb), the other two positions in the
  // order that makes (pa, pb, u, w) an even permutation, tabled once (a
  // ring's gather asks for it per tet, ~10^6 times a pass).
  struct Table {
    signed char uw[4][4][2];
    Table() {
      for (int pa = 0; pa < 4; ++pa)
        for (int pb = 0; pb < 4; ++pb) {
          int rest[2] = {0, 0}, n = 0;
          for (int k = 0; k < 4; ++k)
            if (k != pa && k != pb && n < 2) rest[n++] = k;
          const int perm[4] = {pa, pb, rest[0], rest[1]};
          int inv = 0;
          for (int i = 0; i < 4; ++i)
            for (int j = i + 1; j < 4; ++j) inv += perm[i] > perm[j];
          uw[pa][pb][0] = static_cast<signed char>(inv % 2 ? rest[1] : rest[0]);
          uw[pa][pb][1] = static_cast<signed char>(inv % 2 ? rest[0] : rest[1]);
        }
    }
  };
  static const Table table;
  int pa = 0, pb = 0;
  for (int k = 0; k < 4; ++k) {
    if (t[size_t(k)] == a) pa = k;
    if (t[size_t(k)] == b) pb = k;
  }
  u = t[size_t(table.uw[pa][pb][0])];
  w = t[size_t(table.uw[pa][pb][1])];
}

// A change is taken only if its new tets' worst measure is at least this
// (better() and its callers): a candidate tet below it rejects whatever it
// is part of, so its exact value (and orientation) need not be known.
double floor_of(double old_q, const VolumeSwapOptions& o) { return std::min(old_q, old_q + o.min_gain); }

// Measure of the candidate tet if it is positive (exact) and its measure at
// least lo; kNone otherwise (the measure first: most candidates fail it).
double candidate(const VolumeData& d, const TetV& v, TetMeasure m, double lo) {
  const double q = tet_measure(d, v, m);
  if (!(q >= lo) || !positive(d, v)) return kNone;
  return q;
}

// shape - 1 of tet v (0 for the regular tet; +inf if flat in floating point).
double excess(const VolumeData& d, const TetV& v) {
  return tet_shape(d.p(v[0]), d.p(v[1]), d.p(v[2]), d.p(v[3]), 1.0) - 1.0;
}

// The acceptance rule of the header.
bool better(double new_min, double new_sum, double old_min, double old_sum, const VolumeSwapOptions& o) {
  if (new_min > old_min + o.min_gain) return true;
  return o.sum_criterion && new_min >= old_min && new_sum < (1.0 - o.sum_gain) * old_sum;
}

// Measures of the live tets during one pass, by slot (NaN = not known);
// slots that add_tet fills are dropped. While d tracks the measure, d's own
// cache (kept across passes) is used instead.
struct MeasureCache {
  std::vector<double> q;
  double get(VolumeData& d, Index t, TetMeasure m) {
    if (d.tracking && d.tracked_measure == m) return d.measure(t, m);
    if (size_t(t) >= q.size()) q.resize(size_t(d.num_slots()) + 64, std::numeric_limits<double>::quiet_NaN());
    double& v = q[size_t(t)];
    if (!(v == v)) v = tet_measure(d, d.t(t), m);
    return v;
  }
  void drop(Index t) {
    if (size_t(t) < q.size()) q[size_t(t)] = std::numeric_limits<double>::quiet_NaN();
  }
};

double measure_of(VolumeData& d, Index t, TetMeasure m, MeasureCache* cache) {
  return cache ? cache->get(d, t, m) : d.measure(t, m);
}

void add(VolumeData& d, const TetV& v, int dom, MeasureCache* cache) {
  const Index t = d.add_tet(v, dom);
  if (cache) cache->drop(t);
}

bool face_swap(VolumeData& d, Index t, int opposite, const VolumeSwapOptions& o, VolumeSwapCounts& c,
               MeasureCache* cache);
bool edge_removal(VolumeData& d, Index a, Index b, const VolumeSwapOptions& o, VolumeSwapCounts& c,
                  MeasureCache* cache);

}  // namespace

bool try_face_swap(VolumeData& d, Index t, int opposite, const VolumeSwapOptions& o, VolumeSwapCounts& c) {
  return face_swap(d, t, opposite, o, c, nullptr);
}

bool try_edge_removal(VolumeData& d, Index a, Index b, const VolumeSwapOptions& o, VolumeSwapCounts& c) {
  return edge_removal(d, a, b, o, c, nullptr);
}

namespace {

bool face_swap(VolumeData& d, Index t, int opposite, const VolumeSwapOptions& o, VolumeSwapCounts& c,
               MeasureCache* cache) {
  if (!d.alive[size_t(t)]) return false;
  const TetV T = d.t(t);
  // Face (a, b, c) with T = (a, b, c, apex) as an even permutation.
  static const int face[4][3] = {{1, 3, 2}, {0, 2, 3}, {0, 3, 1}, {0, 1, 2}};
  const Index a = T[size_t(face[opposite][0])], b = T[size_t(face[opposite][1])], cc = T[size_t(face[opposite][2])];
  const Index dtop = T[size_t(opposite)];
  if (d.is_protected(a, b, cc)) return false;
  // The tet on the other side of the face.
  Index s = -1;
  for (Index x : d.star[size_t(a)])
    if (x != t && has(d.t(x), b) && has(d.t(x), cc)) { s = x; break; }
  if (s < 0 || d.domain[size_t(s)] != d.domain[size_t(t)]) return false;
  Index e = -1;
  for (Index x : d.t(s))
    if (x != a && x != b && x != cc) e = x;
  if (e < 0) return false;  // a duplicate tet: not a valid mesh, leave it
  // The new edge e-d must not exist already.
  for (Index x : d.star[size_t(e)])
    if (has(d.t(x), dtop)) return false;
  const double old_q = std::min(measure_of(d, t, o.measure, cache), measure_of(d, s, o.measure, cache));

  // (a, b, c, d) positive with e across: the tets (e, d, x, y) for the
  // directed edges (x, y) of (a, b, c) are positive when e-d crosses abc.
  const TetV n[3] = {{e, dtop, a, b}, {e, dtop, b, cc}, {e, dtop, cc, a}};
  // Below floor_of(old_q) is a rejection whatever the rest: the measures
  // first, the exact orientations only if all of them pass.
  const double lo = floor_of(old_q, o);
  double new_q = 1e300;
  for (const TetV& v : n) {
    new_q = std::min(new_q, tet_measure(d, v, o.measure));
    if (!(new_q >= lo)) return false;
  }
  for (const TetV& v : n)
    if (!positive(d, v)) return false;
  if (!(new_q > old_q + o.min_gain)) {
    // The sums only where the worst measure alone does not decide.
    if (!o.sum_criterion || !(new_q >= old_q)) return false;
    double new_sum = 0;
    for (const TetV& v : n) new_sum += excess(d, v);
    if (!better(new_q, new_sum, old_q, excess(d, T) + excess(d, d.t(s)), o)) return false;
  }
  const int dom = d.domain[size_t(t)];
  d.remove_tet(t);
  d.remove_tet(s);
  for (const TetV& v : n) add(d, v, dom, cache);
  ++c.swaps23;
  return true;
}

bool edge_removal(VolumeData& d, Index a, Index b, const VolumeSwapOptions& o, VolumeSwapCounts& c,
                  MeasureCache* cache) {
  // The tets around a-b.
  Index ring_t[16], us[16], ws[16];
  int n = 0;
  for (Index x : d.star[size_t(a)])
    if (has(d.t(x), b)) {
      if (n == o.max_ring || n == 16) return false;
      ring_t[n] = x;
      other_two(d.t(x), a, b, us[n], ws[n]);
      ++n;
    }
  if (n < 3) return false;
  const int dom = d.domain[size_t(ring_t[0])];
  for (int i = 0; i < n; ++i)
    if (d.domain[size_t(ring_t[i])] != dom) return false;
  // Order the ring: w of one tet is u of the next; it must close.
  Index r[16];
  {
    int order[16];
    bool used[16] = {};
    order[0] = 0;
    used[0] = true;
    for (int i = 1; i < n; ++i) {
      int nx = -1;
      for (int j = 0; j < n; ++j)
        if (!used[j] && us[j] == ws[order[i - 1]]) { nx = j; break; }
      if (nx < 0) return false;  // open ring: a-b is on the boundary
      order[i] = nx;
      used[nx] = true;
    }
    if (ws[order[n - 1]] != us[order[0]]) return false;
    for (int i = 0; i < n; ++i) r[i] = us[order[i]];
  }
  // The faces (a, b, r_i) go away: none may be protected.
  for (int i = 0; i < n; ++i)
    if (d.is_protected(a, b, r[i])) return false;
  double old_q = 1e300;
  for (int i = 0; i < n; ++i) old_q = std::min(old_q, measure_of(d, ring_t[i], o.measure, cache));
  // q(i, j, k), i < j < k: the tets (r_i, r_j, r_k, b) and (r_k, r_j, r_i, a)
  // (the ring runs counterclockwise seen from b).
  // q is evaluated
  // lazily (NaN = not yet): every triangulation has one triangle on each
  // ring edge (i, i+1), so if no triangle on some ring edge reaches old_q
  // the removal cannot be accepted and most of the triangles are never
  // evaluated. A triangle below lo = floor_of(old_q) is kNone, as if not
  // positive: a triangulation with it is rejected either way, and the
  // dynamic programme's choice among the others is the same, so the
  // result is that of the exact values (issue 18: most triangles of a
  // ring fail the measure, and then neither the second tet nor the exact
  // orientations are computed).
  const double lo = floor_of(old_q, o);
  double q[16][16][16], qs[16][16][16];
  const double kUnset = std::numeric_limits<double>::quiet_NaN();
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j)
      for (int k = j + 1; k < n; ++k) q[i][j][k] = kUnset;
  auto Q = [&](int i, int j, int k) {  // i < j < k
    double& v = q[i][j][k];
    if (v == v) return v;
    const TetV tb{r[i], r[j], r[k], b}, ta{r[k], r[j], r[i], a};
    const double qb = candidate(d, tb, o.measure, lo);
    v = qb == kNone ? kNone : std::min(qb, candidate(d, ta, o.measure, lo));
    qs[i][j][k] = kUnset;
    return v;
  };
  auto QS = [&](int i, int j, int k) {  // sum of (shape - 1) of the pair, after Q
    double& v = qs[i][j][k];
    if (!(v == v)) v = excess(d, {r[i], r[j], r[k], b}) + excess(d, {r[k], r[j], r[i], a});
    return v;
  };
  for (int i = 0; i < n; ++i) {
    // The ring edge (i, i + 1) as (e0, e1), e0 < e1; its triangles with a
    // third corner k sorted without a sort.
    const int e0 = i + 1 < n ? i : 0, e1 = i + 1 < n ? i + 1 : n - 1;
    double best_k = kNone;
    for (int k = 0; k < n; ++k) {
      if (k == e0 || k == e1) continue;
      best_k = std::max(best_k, k < e0 ? Q(k, e0, e1) : k < e1 ? Q(e0, k, e1) : Q(e0, e1, k));
      if (best_k >= old_q) break;  // this ring edge can be served: on to the next
    }
    if (!(best_k >= old_q)) return false;
  }
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j)
      for (int k = j + 1; k < n; ++k) Q(i, j, k);
  // best[i][j]: the best worst measure over triangulations of the polygon
  // r_i .. r_j (closed by the chord i-j); split[i][j] the apex k chosen.
  // With sums, among triangulations of the same worst measure the one of
  // smaller sum of (shape - 1) (sum[i][j]); they are computed only where the
  // worst measure alone does not decide.
  double best[16][16], sum[16][16];
  int split[16][16];
  auto dp = [&](bool sums) {
    for (int len = 1; len < n; ++len)
      for (int i = 0; i + len < n; ++i) {
        const int j = i + len;
        if (len == 1) { best[i][j] = 1e300, sum[i][j] = 0; continue; }
        best[i][j] = kNone;
        sum[i][j] = 0;
        split[i][j] = -1;
        for (int k = i + 1; k < j; ++k) {
          const double v = std::min({q[i][k][j], best[i][k], best[k][j]});
          if (v == kNone || v < best[i][j]) continue;
          const double s = sums ? QS(i, k, j) + sum[i][k] + sum[k][j] : 0.0;
          if (v > best[i][j] || s < sum[i][j]) best[i][j] = v, sum[i][j] = s, split[i][j] = k;
        }
      }
  };
  dp(false);
  if (best[0][n - 1] == kNone) return false;
  if (!(best[0][n - 1] > old_q + o.min_gain)) {
    if (!o.sum_criterion || !(best[0][n - 1] >= old_q)) return false;
    dp(true);
    double old_sum = 0;
    for (int i = 0; i < n; ++i) old_sum += excess(d, d.t(ring_t[i]));
    if (!better(best[0][n - 1], sum[0][n - 1], old_q, old_sum, o)) return false;
  }
  // Collect the triangles of the best triangulation.
  std::vector<std::array<int, 3>> tris;
  std::vector<std::array<int, 2>> todo{{0, n - 1}};
  while (!todo.empty()) {
    auto [i, j] = todo.back();
    todo.pop_back();
    if (j - i < 2) continue;
    const int k = split[i][j];
    tris.push_back({i, k, j});
    todo.push_back({i, k});
    todo.push_back({k, j});
  }
  // No new edge r_i-r_k (a chord) may exist already elsewhere in the mesh.
  for (auto& tr : tris)
    for (int e = 0; e < 3; ++e) {
      const int x = tr[size_t(e)], y = tr[size_t((e + 1) % 3)];
      if ((y - x + n) % n == 1 || (x - y + n) % n == 1) continue;  // a ring edge
      for (Index t : d.star[size_t(r[x])])
        if (has(d.t(t), r[y])) return false;
    }
  for (int i = 0; i < n; ++i) d.remove_tet(ring_t[i]);
  for (auto& tr : tris) {
    add(d, {r[tr[0]], r[tr[1]], r[tr[2]], b}, dom, cache);
    add(d, {r[tr[2]], r[tr[1]], r[tr[0]], a}, dom, cache);
  }
  if (n == 3) ++c.swaps32;
  else ++c.edge_removals;
  return true;
}

}  // namespace

VolumeSwapCounts swap_pass(VolumeData& d, const VolumeSwapOptions& o) {
  VolumeSwapCounts c;
  MeasureCache cache;
  static const int edges[6][2] = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};
  // Slots appended during the pass are visited too (reused ones may be
  // skipped until the next pass).
  for (Index t = 0; t < d.num_slots(); ++t) {
    if (!d.alive[size_t(t)]) continue;
    if (o.work_below < 1 && cache.get(d, t, o.measure) >= o.work_below) continue;
    if (d.swap_still_fails(t)) continue;
    bool done = false;
    if (o.edge_swaps)
      for (int e = 0; e < 6 && !done; ++e) {
        const TetV T = d.t(t);
        done = edge_removal(d, T[size_t(edges[e][0])], T[size_t(edges[e][1])], o, c, &cache);
      }
    if (o.face_swaps)
      for (int f = 0; f < 4 && !done; ++f) done = face_swap(d, t, f, o, c, &cache);
    if (!done) d.swap_failed(t);
  }
  return c;
}

}  // namespace mg::improve
