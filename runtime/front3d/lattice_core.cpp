#include "front3d/lattice_core.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdint>
#include <unordered_map>

#include "geom/predicates.h"

namespace mg::front3d {
namespace {

// Ray (origin o, direction d) against triangle (a, b, c): a crossing at
// t > 0 strictly inside (Moeller-Trumbore). The origins are cube centres at
// least gap * h from every face and the directions generic, so a ray
// through an edge or a vertex is not met in practice; three rays vote.
bool ray_hits(const double* o, const double* d, const double* a, const double* b, const double* c) {
  const double e1[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
  const double e2[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
  const double p[3] = {d[1] * e2[2] - d[2] * e2[1], d[2] * e2[0] - d[0] * e2[2], d[0] * e2[1] - d[1] * e2[0]};
  const double det = e1[0] * p[0] + e1[1] * p[1] + e1[2] * p[2];
  if (det == 0) return false;
  const double s[3] = {o[0] - a[0], o[1] - a[1], o[2] - a[2]};
  const double u = (s[0] * p[0] + s[1] * p[1] + s[2] * p[2]) / det;
  if (!(u > 0 && u < 1)) return false;
  const double q[3] = {s[1] * e1[2] - s[2] * e1[1], s[2] * e1[0] - s[0] * e1[2], s[0] * e1[1] - s[1] * e1[0]};
  const double v = (d[0] * q[0] + d[1] * q[1] + d[2] * q[2]) / det;
  if (!(v > 0 && u + v < 1)) return false;
  const double t = (e2[0] * q[0] + e2[1] * q[1] + e2[2] * q[2]) / det;
  return t > 0;
}

// Whether triangle (a, b, c) meets the cube of centre m and half-side e
// (separating axes: the cube's 3, the triangle's normal, the 9 products of
// an axis and an edge). Rounding errs towards "meets" (a blocked cell costs
// only core, a missed face a tet across the surface).
bool triangle_meets_cube(const double* a, const double* b, const double* c, const double* m, double e) {
  double v[3][3];
  for (int k = 0; k < 3; ++k) v[0][k] = a[k] - m[k], v[1][k] = b[k] - m[k], v[2][k] = c[k] - m[k];
  const double slack = 1e-9 * e;
  for (int k = 0; k < 3; ++k) {
    if (std::min({v[0][k], v[1][k], v[2][k]}) > e + slack) return false;
    if (std::max({v[0][k], v[1][k], v[2][k]}) < -e - slack) return false;
  }
  double ed[3][3];
  for (int k = 0; k < 3; ++k) ed[0][k] = v[1][k] - v[0][k], ed[1][k] = v[2][k] - v[1][k], ed[2][k] = v[0][k] - v[2][k];
  const double n[3] = {ed[0][1] * ed[1][2] - ed[0][2] * ed[1][1], ed[0][2] * ed[1][0] - ed[0][0] * ed[1][2],
                       ed[0][0] * ed[1][1] - ed[0][1] * ed[1][0]};
  auto separated = [&](const double* ax) {
    const double r = e * (std::abs(ax[0]) + std::abs(ax[1]) + std::abs(ax[2]));
    double lo = 1e300, hi = -1e300;
    for (int i = 0; i < 3; ++i) {
      const double p = ax[0] * v[i][0] + ax[1] * v[i][1] + ax[2] * v[i][2];
      lo = std::min(lo, p), hi = std::max(hi, p);
    }
    const double tol = 1e-9 * (r + std::abs(lo) + std::abs(hi));
    return lo > r + tol || hi < -r - tol;
  };
  if (separated(n)) return false;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      double ax[3] = {0, 0, 0};  // unit vector i cross edge j
      const int u = (i + 1) % 3, w = (i + 2) % 3;
      ax[u] = -ed[j][w];
      ax[w] = ed[j][u];
      if (separated(ax)) return false;
    }
  return true;
}

}  // namespace

LatticeCore lattice_core(const Mesh& m, const std::vector<std::array<Index, 3>>& faces,
                         const SizeField3& h, const LatticeOptions& opt) {
  LatticeCore core;
  if (faces.empty()) return core;
  double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
  for (const auto& f : faces)
    for (Index p : f)
      for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], m.point(p)[k]), hi[k] = std::max(hi[k], m.point(p)[k]);
  // The largest size: over the face centroids and a coarse grid of the box
  // (the interior's size is often larger than the surface's, graded up).
  double href = 0;
  for (const auto& f : faces) {
    Vec3 c{0, 0, 0};
    for (Index p : f)
      for (int k = 0; k < 3; ++k) c[k] += m.point(p)[k] / 3;
    href = std::max(href, h(c));
  }
  constexpr int kSample = 16;
  for (int i = 0; i <= kSample; ++i)
    for (int j = 0; j <= kSample; ++j)
      for (int l = 0; l <= kSample; ++l) {
        const Vec3 x{lo[0] + (hi[0] - lo[0]) * i / kSample, lo[1] + (hi[1] - lo[1]) * j / kSample,
                     lo[2] + (hi[2] - lo[2]) * l / kSample};
        href = std::max(href, h(x));
      }
  if (!(href > 0) || !std::isfinite(href)) return core;
  // Cubes of side a (their centres and corners are the lattice's points),
  // and the cells of the test grid, of side a / 2: every lattice tet's box
  // is 2 x 2 x 1 cells, so the core reaches within gap + a / 2 of the
  // surface instead of a staircase of whole cubes (p3: about twice the
  // core).
  const double a = opt.spacing * href, f = a / 2;
  int n[3], N[3];
  double o[3];
  for (int k = 0; k < 3; ++k) {
    const double len = hi[k] - lo[k];
    n[k] = static_cast<int>(std::floor(len / a));
    if (n[k] < 3) return core;
    N[k] = 2 * n[k];
    o[k] = lo[k] + (len - n[k] * a) / 2;  // the grid centred in the box
  }
  if (static_cast<double>(N[0]) * N[1] * N[2] > 2e8) return core;  // a memory bound; no core
  const size_t ncell = static_cast<size_t>(N[0]) * N[1] * N[2];
  auto cell_id = [&](int i, int j, int l) { return (static_cast<size_t>(l) * N[1] + j) * N[0] + i; };
  // 0: free, 1: blocked (near the surface, not flat, outside, or in a set
  // too small), 2: candidate after the size test, 3: in the core, 4: visited.
  std::vector<std::uint8_t> state(ncell, 0);
  const double gap = opt.gap * href;
  for (const auto& t : faces) {
    int c0[3], c1[3];
    for (int k = 0; k < 3; ++k) {
      double flo = 1e300, fhi = -1e300;
      for (Index p : t) flo = std::min(flo, m.point(p)[k]), fhi = std::max(fhi, m.point(p)[k]);
      c0[k] = std::max(0, static_cast<int>(std::floor((flo - gap - o[k]) / f)));
      c1[k] = std::min(N[k] - 1, static_cast<int>(std::floor((fhi + gap - o[k]) / f)));
    }
    for (int l = c0[2]; l <= c1[2]; ++l)
      for (int j = c0[1]; j <= c1[1]; ++j)
        for (int i = c0[0]; i <= c1[0]; ++i) {
          std::uint8_t& st = state[cell_id(i, j, l)];
          if (st == 1) continue;
          const double mc[3] = {o[0] + (i + 0.5) * f, o[1] + (j + 0.5) * f, o[2] + (l + 0.5) * f};
          if (triangle_meets_cube(m.point(t[0]).data(), m.point(t[1]).data(), m.point(t[2]).data(), mc,
                                  f / 2 + gap))
            st = 1;
        }
  }
  // The size test at the cells' corners (cached: -1 unknown, 0 no, 1 flat).
  std::vector<std::int8_t> node_flat(static_cast<size_t>(N[0] + 1) * (N[1] + 1) * (N[2] + 1), -1);
  auto node_id = [&](int i, int j, int l) { return (static_cast<size_t>(l) * (N[1] + 1) + j) * (N[0] + 1) + i; };
  for (int l = 0; l < N[2]; ++l)
    for (int j = 0; j < N[1]; ++j)
      for (int i = 0; i < N[0]; ++i) {
        std::uint8_t& s = state[cell_id(i, j, l)];
        if (s != 0) continue;
        bool ok = true;
        for (int c = 0; c < 8 && ok; ++c) {
          const int ii = i + (c & 1), jj = j + (c >> 1 & 1), ll = l + (c >> 2 & 1);
          std::int8_t& v = node_flat[node_id(ii, jj, ll)];
          if (v < 0) {
            const double hv = h({o[0] + ii * f, o[1] + jj * f, o[2] + ll * f});
            v = hv >= (1 - opt.flat) * href && hv <= href * (1 + 1e-9) ? 1 : 0;
          }
          ok = v > 0;
        }
        s = ok ? 2 : 1;
      }
  // Connected sets of candidates (6-neighbours); each inside or outside as a
  // whole (no face comes near any of its cells), decided by ray parity.
  // Directions with unrelated components: a ray from a lattice-aligned
  // centre must not run through the edges of axis-aligned faces.
  const double dirs[3][3] = {{0.8431, 0.4122, 0.3451}, {-0.3183, 0.8814, -0.3489}, {0.2718, -0.3141, 0.9093}};
  std::vector<size_t> queue;
  std::vector<size_t> comp;
  constexpr int kMaxParityTests = 256;
  constexpr size_t kMinCells = 512;
  int parity_tests = 0;
  for (size_t s0 = 0; s0 < ncell; ++s0) {
    if (state[s0] != 2) continue;
    comp.clear();
    queue.assign(1, s0);
    state[s0] = 4;
    while (!queue.empty()) {
      const size_t c = queue.back();
      queue.pop_back();
      comp.push_back(c);
      const int i = static_cast<int>(c % N[0]), j = static_cast<int>(c / N[0] % N[1]),
                l = static_cast<int>(c / (static_cast<size_t>(N[0]) * N[1]));
      const int nb[6][3] = {{i - 1, j, l}, {i + 1, j, l}, {i, j - 1, l}, {i, j + 1, l}, {i, j, l - 1}, {i, j, l + 1}};
      for (const auto& q : nb) {
        if (q[0] < 0 || q[1] < 0 || q[2] < 0 || q[0] >= N[0] || q[1] >= N[1] || q[2] >= N[2]) continue;
        const size_t id = cell_id(q[0], q[1], q[2]);
        if (state[id] == 2) state[id] = 4, queue.push_back(id);
      }
    }
    // A set of fewer than 8 cells holds at most one tet's box; the parity
    // tests, each O(faces), are bounded (many small sets: a thin, twisted
    // domain, where a core gains little): past the bound a set gets no core.
    if (comp.size() < kMinCells || ++parity_tests > kMaxParityTests) {
      for (size_t id : comp) state[id] = 1;
      continue;
    }
    const size_t c = comp.front();
    const int i = static_cast<int>(c % N[0]), j = static_cast<int>(c / N[0] % N[1]),
              l = static_cast<int>(c / (static_cast<size_t>(N[0]) * N[1]));
    const double x[3] = {o[0] + (i + 0.5) * f, o[1] + (j + 0.5) * f, o[2] + (l + 0.5) * f};
    int votes = 0;
    for (const auto& d : dirs) {
      int hits = 0;
      for (const auto& t : faces)
        hits += ray_hits(x, d, m.point(t[0]).data(), m.point(t[1]).data(), m.point(t[2]).data());
      votes += hits & 1;
    }
    const std::uint8_t to = votes >= 2 ? 3 : 1;
    for (size_t id : comp) state[id] = to;
  }
  // The lattice's tets whose boxes lie in core cells: for each pair of
  // face-adjacent cubes, the two centres with an edge of the common face.
  // Points in fine-grid coordinates (corners even, centres odd), numbered on
  // first use, in loop order (deterministic).
  struct Cand {
    int v[4][3];
  };
  std::vector<Cand> cand;
  auto in_core = [&](const int* a0, const int* a1) {  // cells [a0, a1) all core
    for (int l = a0[2]; l < a1[2]; ++l)
      for (int j = a0[1]; j < a1[1]; ++j)
        for (int i = a0[0]; i < a1[0]; ++i)
          if (state[cell_id(i, j, l)] != 3) return false;
    return true;
  };
  for (int l = 0; l < n[2]; ++l)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i)
        for (int axis = 0; axis < 3; ++axis) {
          const int A[3] = {i, j, l};
          if (A[axis] + 1 >= n[axis]) continue;
          const int u = (axis + 1) % 3, w = (axis + 2) % 3;
          const int du[4] = {0, 1, 1, 0}, dw[4] = {0, 0, 1, 1};
          for (int c = 0; c < 4; ++c) {
            Cand t;
            for (int k = 0; k < 3; ++k) t.v[0][k] = 2 * A[k] + 1, t.v[1][k] = 2 * A[k] + 1;
            t.v[1][axis] += 2;
            for (int e = 0; e < 2; ++e) {
              const int cc = (c + e) % 4;
              t.v[2 + e][axis] = 2 * A[axis] + 2;
              t.v[2 + e][u] = 2 * (A[u] + du[cc]);
              t.v[2 + e][w] = 2 * (A[w] + dw[cc]);
            }
            int b0[3], b1[3];
            for (int k = 0; k < 3; ++k) {
              b0[k] = std::min({t.v[0][k], t.v[1][k], t.v[2][k], t.v[3][k]});
              b1[k] = std::max({t.v[0][k], t.v[1][k], t.v[2][k], t.v[3][k]});
            }
            if (in_core(b0, b1)) cand.push_back(t);
          }
        }
  // The boundary of a set of lattice tets may be non-manifold (two parts
  // meeting along an edge) or have spikes (a tet with three or four faces
  // on it, a thin fin the front would have to wrap): such tets are dropped,
  // in rounds, until every boundary edge is used once each way.
  auto nid = [&](const int* p) { return static_cast<std::uint64_t>(node_id(p[0], p[1], p[2])); };
  constexpr int kTetFace[4][3] = {{0, 1, 2}, {0, 2, 3}, {0, 3, 1}, {1, 3, 2}};
  // Orient each candidate positively once (orientation in grid coordinates
  // equals that in space: the map is a positive scaling and a shift).
  auto orient_int = [](const int* p0, const int* p1, const int* p2, const int* p3) {
    const long long u[3] = {p1[0] - p0[0], p1[1] - p0[1], p1[2] - p0[2]};
    const long long v[3] = {p2[0] - p0[0], p2[1] - p0[1], p2[2] - p0[2]};
    const long long w[3] = {p3[0] - p0[0], p3[1] - p0[1], p3[2] - p0[2]};
    return u[0] * (v[1] * w[2] - v[2] * w[1]) - u[1] * (v[0] * w[2] - v[2] * w[0]) + u[2] * (v[0] * w[1] - v[1] * w[0]);
  };
  for (Cand& t : cand)
    if (orient_int(t.v[0], t.v[1], t.v[2], t.v[3]) < 0) std::swap(t.v[2], t.v[3]);
  std::vector<char> alive(cand.size(), 1);
  struct FaceKey {
    std::uint64_t a, b, c;
    bool operator==(const FaceKey& k) const { return a == k.a && b == k.b && c == k.c; }
  };
  struct FaceHash {
    size_t operator()(const FaceKey& k) const {
      std::uint64_t x = k.a;
      x = x * 0x9E3779B97F4A7C15ull ^ k.b;
      x = x * 0x9E3779B97F4A7C15ull ^ k.c;
      return static_cast<size_t>(x * 0x9E3779B97F4A7C15ull >> 17);
    }
  };
  auto sorted = [](std::uint64_t a, std::uint64_t b, std::uint64_t c) {
    std::uint64_t v[3] = {a, b, c};
    std::sort(v, v + 3);
    return FaceKey{v[0], v[1], v[2]};
  };
  std::unordered_map<FaceKey, int, FaceHash> count;
  count.reserve(cand.size() * 3);
  for (const Cand& t : cand)
    for (const auto& fc : kTetFace) ++count[sorted(nid(t.v[fc[0]]), nid(t.v[fc[1]]), nid(t.v[fc[2]]))];
  for (int round = 0; round < 32; ++round) {
    // Directed boundary edges (outward faces: t's face fc reversed).
    std::unordered_map<std::uint64_t, int> dir_edges;
    const std::uint64_t nn = static_cast<std::uint64_t>(N[0] + 1) * (N[1] + 1) * (N[2] + 1);
    auto for_boundary = [&](size_t ti, auto&& fn) {
      const Cand& t = cand[ti];
      for (const auto& fc : kTetFace)
        if (count[sorted(nid(t.v[fc[0]]), nid(t.v[fc[1]]), nid(t.v[fc[2]]))] == 1)
          fn(nid(t.v[fc[0]]), nid(t.v[fc[2]]), nid(t.v[fc[1]]));
    };
    for (size_t ti = 0; ti < cand.size(); ++ti)
      if (alive[ti])
        for_boundary(ti, [&](std::uint64_t p, std::uint64_t q, std::uint64_t r) {
          ++dir_edges[p * nn + q], ++dir_edges[q * nn + r], ++dir_edges[r * nn + p];
        });
    std::vector<size_t> drop;
    for (size_t ti = 0; ti < cand.size(); ++ti) {
      if (!alive[ti]) continue;
      int nb = 0;
      bool bad = false;
      for_boundary(ti, [&](std::uint64_t p, std::uint64_t q, std::uint64_t r) {
        ++nb;
        bad = bad || dir_edges[p * nn + q] > 1 || dir_edges[q * nn + r] > 1 || dir_edges[r * nn + p] > 1;
      });
      if (bad || nb >= 3) drop.push_back(ti);
    }
    if (drop.empty()) break;
    if (round == 31) return LatticeCore{};  // not settled: no core (never seen)
    for (size_t ti : drop) {
      alive[ti] = 0;
      const Cand& t = cand[ti];
      for (const auto& fc : kTetFace) --count[sorted(nid(t.v[fc[0]]), nid(t.v[fc[1]]), nid(t.v[fc[2]]))];
    }
  }
  // A small connected part of the core (a block's corner, far from a finer
  // region) saves few steps, and the shell that wraps it is tight on two or
  // three sides: ball_in_block at h 2 got a part of ~100 tets in each
  // corner and its min dihedral fell from 28.1 to 24.7 degrees. Parts of
  // fewer than kMinPartTets tets are dropped.
  {
    constexpr size_t kMinPartTets = 2000;
    std::vector<size_t> parent(cand.size());
    for (size_t i = 0; i < parent.size(); ++i) parent[i] = i;
    auto find = [&](size_t x) {
      while (parent[x] != x) x = parent[x] = parent[parent[x]];
      return x;
    };
    std::unordered_map<FaceKey, size_t, FaceHash> first;
    first.reserve(cand.size() * 2);
    for (size_t ti = 0; ti < cand.size(); ++ti) {
      if (!alive[ti]) continue;
      const Cand& t = cand[ti];
      for (const auto& fc : kTetFace) {
        const FaceKey k = sorted(nid(t.v[fc[0]]), nid(t.v[fc[1]]), nid(t.v[fc[2]]));
        if (count[k] != 2) continue;
        auto [it, fresh] = first.try_emplace(k, ti);
        if (!fresh) parent[find(ti)] = find(it->second);
      }
    }
    std::vector<size_t> size(cand.size(), 0);
    for (size_t ti = 0; ti < cand.size(); ++ti)
      if (alive[ti]) ++size[find(ti)];
    for (size_t ti = 0; ti < cand.size(); ++ti) {
      if (!alive[ti] || size[find(ti)] >= kMinPartTets) continue;
      alive[ti] = 0;
      const Cand& t = cand[ti];
      for (const auto& fc : kTetFace) --count[sorted(nid(t.v[fc[0]]), nid(t.v[fc[1]]), nid(t.v[fc[2]]))];
    }
  }
  // Points and tets.
  const Index base = m.num_points();
  std::unordered_map<std::uint64_t, Index> pt;
  auto point = [&](const int* p) {
    auto [it, fresh] = pt.try_emplace(nid(p), 0);
    if (fresh) {
      it->second = base + static_cast<Index>(core.points.size());
      core.points.push_back({o[0] + p[0] * f, o[1] + p[1] * f, o[2] + p[2] * f});
    }
    return it->second;
  };
  std::vector<char> centre_used(static_cast<size_t>(n[0]) * n[1] * n[2], 0);
  for (size_t ti = 0; ti < cand.size(); ++ti) {
    if (!alive[ti]) continue;
    const Cand& t = cand[ti];
    std::array<Index, 4> tet;
    for (int k = 0; k < 4; ++k) tet[k] = point(t.v[k]);
    for (int k = 0; k < 2; ++k) {
      const int* c = t.v[k];
      centre_used[(static_cast<size_t>(c[2] / 2) * n[1] + c[1] / 2) * n[0] + c[0] / 2] = 1;
    }
    core.tets.push_back(tet);
  }
  for (char c : centre_used) core.cubes += c;
  // The boundary: tet faces not shared by two core tets, outward (the
  // front's orientation: the normal into the unmeshed shell).
  for (size_t ti = 0, k = 0; ti < cand.size(); ++ti) {
    if (!alive[ti]) continue;
    const Cand& t = cand[ti];
    const std::array<Index, 4>& tet = core.tets[k++];
    for (const auto& fc : kTetFace)
      if (count[sorted(nid(t.v[fc[0]]), nid(t.v[fc[1]]), nid(t.v[fc[2]]))] == 1)
        core.front.push_back({tet[fc[0]], tet[fc[2]], tet[fc[1]]});
  }
  return core;
}

}  // namespace mg::front3d
