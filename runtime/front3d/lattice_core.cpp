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
  const double a = opt.spacing * href;
  int n[3];
  double o[3];
  for (int k = 0; k < 3; ++k) {
    const double len = hi[k] - lo[k];
    n[k] = static_cast<int>(std::floor(len / a));
    if (n[k] < 3) return core;
    o[k] = lo[k] + (len - n[k] * a) / 2;  // the grid centred in the box
  }
  if (static_cast<double>(n[0]) * n[1] * n[2] > 5e7) return core;  // a memory bound; no core
  const size_t ncell = static_cast<size_t>(n[0]) * n[1] * n[2];
  auto cell_id = [&](int i, int j, int l) { return (static_cast<size_t>(l) * n[1] + j) * n[0] + i; };
  // 0: free, 1: near the surface (blocked), 2: candidate after the size
  // test, 3: in the core.
  std::vector<std::uint8_t> state(ncell, 0);
  const double gap = opt.gap * href;
  for (const auto& f : faces) {
    int c0[3], c1[3];
    for (int k = 0; k < 3; ++k) {
      double flo = 1e300, fhi = -1e300;
      for (Index p : f) flo = std::min(flo, m.point(p)[k]), fhi = std::max(fhi, m.point(p)[k]);
      c0[k] = std::max(0, static_cast<int>(std::floor((flo - gap - o[k]) / a)));
      c1[k] = std::min(n[k] - 1, static_cast<int>(std::floor((fhi + gap - o[k]) / a)));
    }
    for (int l = c0[2]; l <= c1[2]; ++l)
      for (int j = c0[1]; j <= c1[1]; ++j)
        for (int i = c0[0]; i <= c1[0]; ++i) state[cell_id(i, j, l)] = 1;
  }
  // The size test at the centre and the corners (corner values cached).
  std::vector<float> node_h(static_cast<size_t>(n[0] + 1) * (n[1] + 1) * (n[2] + 1), -1.f);
  auto node_id = [&](int i, int j, int l) { return (static_cast<size_t>(l) * (n[1] + 1) + j) * (n[0] + 1) + i; };
  auto flat_at = [&](const Vec3& x) {
    const double v = h(x);
    return v >= (1 - opt.flat) * href && v <= href * (1 + 1e-9);
  };
  for (int l = 0; l < n[2]; ++l)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i) {
        std::uint8_t& s = state[cell_id(i, j, l)];
        if (s != 0) continue;
        bool ok = flat_at({o[0] + (i + 0.5) * a, o[1] + (j + 0.5) * a, o[2] + (l + 0.5) * a});
        for (int c = 0; c < 8 && ok; ++c) {
          const int ii = i + (c & 1), jj = j + (c >> 1 & 1), ll = l + (c >> 2 & 1);
          float& v = node_h[node_id(ii, jj, ll)];
          if (v < 0) v = flat_at({o[0] + ii * a, o[1] + jj * a, o[2] + ll * a}) ? 1.f : 0.f;
          ok = v > 0.5f;
        }
        s = ok ? 2 : 1;
      }
  // Connected sets of candidates (6-neighbours); each inside or outside as a
  // whole (no face comes near any of its cubes), decided by ray parity.
  // Directions with unrelated components: a ray from a lattice-aligned
  // centre must not run through the edges of axis-aligned faces.
  const double dirs[3][3] = {{0.8431, 0.4122, 0.3451}, {-0.3183, 0.8814, -0.3489}, {0.2718, -0.3141, 0.9093}};
  std::vector<size_t> queue;
  std::vector<size_t> comp;
  constexpr int kMaxParityTests = 256;
  int parity_tests = 0;
  for (size_t s0 = 0; s0 < ncell; ++s0) {
    if (state[s0] != 2) continue;
    comp.clear();
    queue.assign(1, s0);
    state[s0] = 4;  // visited
    while (!queue.empty()) {
      const size_t c = queue.back();
      queue.pop_back();
      comp.push_back(c);
      const int i = static_cast<int>(c % n[0]), j = static_cast<int>(c / n[0] % n[1]),
                l = static_cast<int>(c / (static_cast<size_t>(n[0]) * n[1]));
      const int nb[6][3] = {{i - 1, j, l}, {i + 1, j, l}, {i, j - 1, l}, {i, j + 1, l}, {i, j, l - 1}, {i, j, l + 1}};
      for (const auto& q : nb) {
        if (q[0] < 0 || q[1] < 0 || q[2] < 0 || q[0] >= n[0] || q[1] >= n[1] || q[2] >= n[2]) continue;
        const size_t id = cell_id(q[0], q[1], q[2]);
        if (state[id] == 2) state[id] = 4, queue.push_back(id);
      }
    }
    // A lone cube makes no tet (tets join two cubes); the parity tests, each
    // O(faces), are bounded (many small sets: a thin, twisted domain, where
    // a core gains little): past the bound a set gets no core.
    if (comp.size() < 2 || ++parity_tests > kMaxParityTests) {
      for (size_t id : comp) state[id] = 1;
      continue;
    }
    const size_t c = comp.front();
    const int i = static_cast<int>(c % n[0]), j = static_cast<int>(c / n[0] % n[1]),
              l = static_cast<int>(c / (static_cast<size_t>(n[0]) * n[1]));
    const double x[3] = {o[0] + (i + 0.5) * a, o[1] + (j + 0.5) * a, o[2] + (l + 0.5) * a};
    int votes = 0;
    for (const auto& d : dirs) {
      int hits = 0;
      for (const auto& f : faces)
        hits += ray_hits(x, d, m.point(f[0]).data(), m.point(f[1]).data(), m.point(f[2]).data());
      votes += hits & 1;
    }
    const std::uint8_t to = votes >= 2 ? 3 : 1;
    for (size_t id : comp) state[id] = to;
  }
  // Points on first use, in loop order (deterministic): cube corners and centres.
  const Index base = m.num_points();
  std::unordered_map<size_t, Index> node_pt, centre_pt;
  auto node = [&](int i, int j, int l) {
    auto [it, fresh] = node_pt.try_emplace(node_id(i, j, l), 0);
    if (fresh) {
      it->second = base + static_cast<Index>(core.points.size());
      core.points.push_back({o[0] + i * a, o[1] + j * a, o[2] + l * a});
    }
    return it->second;
  };
  auto centre = [&](int i, int j, int l) {
    auto [it, fresh] = centre_pt.try_emplace(cell_id(i, j, l), 0);
    if (fresh) {
      it->second = base + static_cast<Index>(core.points.size());
      core.points.push_back({o[0] + (i + 0.5) * a, o[1] + (j + 0.5) * a, o[2] + (l + 0.5) * a});
    }
    return it->second;
  };
  auto X = [&](Index p) { return core.points[static_cast<size_t>(p - base)].data(); };
  for (int l = 0; l < n[2]; ++l)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i) {
        if (state[cell_id(i, j, l)] != 3) continue;
        ++core.cubes;
        for (int axis = 0; axis < 3; ++axis) {
          int q[3] = {i, j, l};
          ++q[axis];
          if (q[axis] >= n[axis] || state[cell_id(q[0], q[1], q[2])] != 3) continue;
          // The common face's corners in cyclic order.
          const int u = (axis + 1) % 3, w = (axis + 2) % 3;
          int corner[4][3];
          const int du[4] = {0, 1, 1, 0}, dw[4] = {0, 0, 1, 1};
          for (int c = 0; c < 4; ++c) {
            corner[c][axis] = q[axis];
            corner[c][u] = (u == 0 ? i : u == 1 ? j : l) + du[c];
            corner[c][w] = (w == 0 ? i : w == 1 ? j : l) + dw[c];
          }
          const Index ca = centre(i, j, l), cb = centre(q[0], q[1], q[2]);
          for (int c = 0; c < 4; ++c) {
            const Index p0 = node(corner[c][0], corner[c][1], corner[c][2]);
            const Index p1 = node(corner[(c + 1) % 4][0], corner[(c + 1) % 4][1], corner[(c + 1) % 4][2]);
            std::array<Index, 4> t{ca, cb, p0, p1};
            if (pred::orient3d(X(t[0]), X(t[1]), X(t[2]), X(t[3])) < 0) std::swap(t[2], t[3]);
            assert(pred::orient3d(X(t[0]), X(t[1]), X(t[2]), X(t[3])) > 0);
            core.tets.push_back(t);
          }
        }
      }
  // The boundary: tet faces not shared by two core tets, outward (the
  // front's orientation: the normal into the unmeshed shell).
  constexpr int kTetFace[4][3] = {{0, 1, 2}, {0, 2, 3}, {0, 3, 1}, {1, 3, 2}};  // inward
  struct Key {
    Index a, b, c;
    bool operator==(const Key& k) const { return a == k.a && b == k.b && c == k.c; }
  };
  struct KeyHash {
    size_t operator()(const Key& k) const {
      std::uint64_t x = static_cast<std::uint32_t>(k.a);
      x = x * 0x9E3779B97F4A7C15ull ^ static_cast<std::uint32_t>(k.b);
      x = x * 0x9E3779B97F4A7C15ull ^ static_cast<std::uint32_t>(k.c);
      return static_cast<size_t>(x * 0x9E3779B97F4A7C15ull >> 20);
    }
  };
  std::unordered_map<Key, int, KeyHash> count;
  count.reserve(core.tets.size() * 2);
  auto sorted = [](Index a, Index b, Index c) {
    Index v[3] = {a, b, c};
    std::sort(v, v + 3);
    return Key{v[0], v[1], v[2]};
  };
  for (const auto& t : core.tets)
    for (const auto& f : kTetFace) ++count[sorted(t[f[0]], t[f[1]], t[f[2]])];
  for (const auto& t : core.tets)
    for (const auto& f : kTetFace)
      if (count[sorted(t[f[0]], t[f[1]], t[f[2]])] == 1) core.front.push_back({t[f[0]], t[f[2]], t[f[1]]});
  return core;
}

}  // namespace mg::front3d
