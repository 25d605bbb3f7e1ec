#include "front3d/lattice_core.h"

#include <algorithm>
#include <atomic>
#include <cassert>
#include <cmath>
#include <cstdint>
#include <memory>

#include "geom/predicates.h"
#include "mesh/parallel_for.h"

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

// Connected sets of the items [0, n) for which member(a) holds, side by
// side (issue 18): a union-find in which each task joins the edges within
// its own range of items, then the edges across ranges are joined one
// after another. Links go to the smaller root, so a set's root is its
// smallest item: the sets and their roots are the same for any thread
// count. edges(a, join) calls join(b) for the members b > a next to a.
// Returns each member's root (others: themselves).
// (Its arrays are not zeroed first: every entry is written by the task of
// its range, so the pages are first touched side by side, not on one thread.)
template <class Member, class Edges>
std::unique_ptr<std::uint32_t[]> set_roots(size_t n, int threads, Member&& member, Edges&& edges) {
  const auto parent = std::make_unique_for_overwrite<std::uint32_t[]>(n);
  const size_t ranges = static_cast<size_t>(std::max(1, threads));
  auto range = [&](size_t r) { return std::pair<size_t, size_t>(n * r / ranges, n * (r + 1) / ranges); };
  auto find = [&](std::uint32_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  auto unite = [&](std::uint32_t a, std::uint32_t b) {
    a = find(a), b = find(b);
    if (a < b) parent[b] = a;
    else if (b < a) parent[a] = b;
  };
  std::vector<std::vector<std::pair<std::uint32_t, std::uint32_t>>> cross(ranges);
  parallel_for(static_cast<long long>(ranges), threads, [&](long long r) {
    const auto [lo, hi] = range(size_t(r));
    for (size_t a = lo; a < hi; ++a) parent[a] = static_cast<std::uint32_t>(a);
    // Within the range every path stays in it: no task touches another's.
    for (size_t a = lo; a < hi; ++a)
      if (member(a))
        edges(a, [&](size_t b) {
          if (b < hi) unite(static_cast<std::uint32_t>(a), static_cast<std::uint32_t>(b));
          else cross[size_t(r)].push_back({static_cast<std::uint32_t>(a), static_cast<std::uint32_t>(b)});
        });
  });
  for (const auto& c : cross)
    for (const auto& [a, b] : c) unite(a, b);
  auto root = std::make_unique_for_overwrite<std::uint32_t[]>(n);
  parallel_for(static_cast<long long>(ranges), threads, [&](long long r) {
    const auto [lo, hi] = range(size_t(r));
    for (size_t a = lo; a < hi; ++a) {
      std::uint32_t x = static_cast<std::uint32_t>(a);
      while (parent[x] != x) x = parent[x];  // no writes: others read these paths too
      root[a] = x;
    }
  });
  return root;
}

// The size of each set by its root (members only; the other entries 0):
// counted per block as runs of equal roots, the runs summed in order.
template <class Member>
std::unique_ptr<std::uint32_t[]> set_sizes(const std::uint32_t* root, size_t n, int threads, Member&& member) {
  constexpr long long kBlock = 1 << 16;
  const long long nb = num_blocks(static_cast<long long>(n), kBlock);
  std::vector<std::vector<std::pair<std::uint32_t, std::uint32_t>>> runs(static_cast<size_t>(nb));
  parallel_for(nb, threads, [&](long long b) {
    auto& out = runs[size_t(b)];
    for (size_t a = size_t(b) * kBlock, e = std::min(n, a + size_t(kBlock)); a < e; ++a) {
      if (!member(a)) continue;
      if (!out.empty() && out.back().first == root[a]) ++out.back().second;
      else out.push_back({root[a], 1});
    }
  });
  auto size = std::make_unique_for_overwrite<std::uint32_t[]>(n);
  parallel_for(nb, threads, [&](long long b) {  // zeroed side by side (first touch)
    std::fill(size.get() + size_t(b) * kBlock, size.get() + std::min(n, size_t(b + 1) * size_t(kBlock)), 0u);
  });
  for (const auto& r : runs)
    for (const auto& [x, c] : r) size[x] += c;
  return size;
}

}  // namespace

LatticeCore lattice_core(const Mesh& m, const std::vector<std::array<Index, 3>>& faces,
                         const SizeField3& h, const LatticeOptions& opt, int threads) {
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
  // Faces near a grid plane (normal within 14 degrees of axis k), by the
  // side the domain is on: the shell between such a plane and the core is
  // of one thickness T, gap <= T < gap + a / 2, and the front does best at
  // T near gap + a / 4 (a cube at h 0.425 with T = 0.48 h took 1.7x the
  // steps of T = 0.85 h; p3 at h 1.668 1.44x those at h 1.663). So along
  // an axis with such faces the grid is shifted to bring T, weighted by
  // area, nearest that; along the others it is centred in the box.
  struct Plane {
    double at, area;
    bool up;      // the domain on the side of larger coordinates
    bool planar;  // on a grid plane: gap_plane, else gap
  };
  constexpr double kPlanarCos = 0.9998;
  std::vector<Plane> planes[3];
  // 0: tilted or curved, 1: near a grid plane (or degenerate), 2: on one
  // (a plane face of the geometry, its normal within ~1 degree of an axis).
  std::vector<char> aligned(faces.size(), 1);
  for (size_t fi = 0; fi < faces.size(); ++fi) {
    const auto& t = faces[fi];
    const double* A = m.point(t[0]).data();
    const double* B = m.point(t[1]).data();
    const double* C = m.point(t[2]).data();
    const double u[3] = {B[0] - A[0], B[1] - A[1], B[2] - A[2]}, w[3] = {C[0] - A[0], C[1] - A[1], C[2] - A[2]};
    const double nr[3] = {u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]};
    const double nl = std::sqrt(nr[0] * nr[0] + nr[1] * nr[1] + nr[2] * nr[2]);
    if (!(nl > 0)) continue;
    aligned[fi] = 0;
    for (int k = 0; k < 3; ++k)
      if (std::abs(nr[k]) > 0.97 * nl) {
        const bool planar = std::abs(nr[k]) > kPlanarCos * nl;
        planes[k].push_back({(A[k] + B[k] + C[k]) / 3, nl / 2, nr[k] > 0, planar});
        aligned[fi] = planar ? 2 : 1;
      }
  }
  const double gap_aligned = opt.gap * href, gap_plane = opt.gap_plane * href;
  for (int k = 0; k < 3; ++k) {
    const double len = hi[k] - lo[k];
    n[k] = static_cast<int>(std::floor(len / a));
    if (n[k] < 3) return core;
    o[k] = lo[k] + (len - n[k] * a) / 2;  // the grid centred in the box
    if (planes[k].empty()) {
      N[k] = 2 * n[k];
      continue;
    }
    double best = 1e300, best_o = o[k];
    constexpr int kShifts = 32;
    for (int si = 0; si < kShifts; ++si) {
      const double oo = lo[k] - a + a * si / kShifts;
      double cost = 0;
      for (const Plane& pl : planes[k]) {
        const double gap0 = pl.planar ? gap_plane : gap_aligned, target = gap0 + a / 4;
        const double T = pl.up ? oo + std::ceil((pl.at + gap0 - oo) / f) * f - pl.at
                               : pl.at - (oo + std::floor((pl.at - gap0 - oo) / f) * f);
        cost += pl.area * (T - target) * (T - target);
      }
      if (cost < best) best = cost, best_o = oo;
    }
    o[k] = best_o;
    n[k] = static_cast<int>(std::ceil((hi[k] - o[k]) / a));
  }
  for (int k = 0; k < 3; ++k) N[k] = 2 * n[k];
  if (static_cast<double>(N[0] + 1) * (N[1] + 1) * (N[2] + 1) > 6e7) return core;  // a memory bound; no core
  const size_t ncell = static_cast<size_t>(N[0]) * N[1] * N[2];
  auto cell_id = [&](int i, int j, int l) { return (static_cast<size_t>(l) * N[1] + j) * N[0] + i; };
  // 0: free, 1: blocked (near the surface, not flat, outside, or in a set
  // too small), 2: candidate after the size test, 3: in the core.
  std::vector<std::uint8_t> state(ncell, 0);
  // A face within 14 degrees of a grid plane keeps `gap` (a shell of
  // uniform thickness between gap and gap + half a cube: thinner made the
  // front take 2-3x the steps on a cube, at some h); a tilted or curved one
  // meets the core's steps at varying distances and keeps gap_tilted.
  const double gap_tilted = opt.gap_tilted * href;
  // Side by side per layer of cells (each face in the layers its box
  // meets; a cell is blocked by any face: the order does not matter).
  struct FaceBox {
    int c0[3], c1[3];
  };
  std::vector<FaceBox> fbox(faces.size());
  std::vector<std::vector<std::uint32_t>> in_layer(static_cast<size_t>(N[2]));
  for (size_t fi = 0; fi < faces.size(); ++fi) {
    const auto& t = faces[fi];
    const double gap = aligned[fi] == 2 ? gap_plane : aligned[fi] ? gap_aligned : gap_tilted;
    FaceBox& b = fbox[fi];
    for (int k = 0; k < 3; ++k) {
      double flo = 1e300, fhi = -1e300;
      for (Index p : t) flo = std::min(flo, m.point(p)[k]), fhi = std::max(fhi, m.point(p)[k]);
      b.c0[k] = std::max(0, static_cast<int>(std::floor((flo - gap - o[k]) / f)));
      b.c1[k] = std::min(N[k] - 1, static_cast<int>(std::floor((fhi + gap - o[k]) / f)));
    }
    for (int l = b.c0[2]; l <= b.c1[2]; ++l) in_layer[static_cast<size_t>(l)].push_back(static_cast<std::uint32_t>(fi));
  }
  parallel_for(N[2], threads, [&](long long layer) {
    const int l = static_cast<int>(layer);
    for (const std::uint32_t fi : in_layer[static_cast<size_t>(l)]) {
      const auto& t = faces[fi];
      const double gap = aligned[fi] == 2 ? gap_plane : aligned[fi] ? gap_aligned : gap_tilted;
      const FaceBox& b = fbox[fi];
      for (int j = b.c0[1]; j <= b.c1[1]; ++j)
        for (int i = b.c0[0]; i <= b.c1[0]; ++i) {
          std::uint8_t& st = state[cell_id(i, j, l)];
          if (st == 1) continue;
          const double mc[3] = {o[0] + (i + 0.5) * f, o[1] + (j + 0.5) * f, o[2] + (l + 0.5) * f};
          if (triangle_meets_cube(m.point(t[0]).data(), m.point(t[1]).data(), m.point(t[2]).data(), mc,
                                  f / 2 + gap))
            st = 1;
        }
    }
  });
  // The size test at the cells' corners: first at every corner of a cell
  // not blocked yet (side by side per layer of corners), then per cell.
  std::vector<std::int8_t> node_flat(static_cast<size_t>(N[0] + 1) * (N[1] + 1) * (N[2] + 1), 0);
  auto node_id = [&](int i, int j, int l) { return (static_cast<size_t>(l) * (N[1] + 1) + j) * (N[0] + 1) + i; };
  parallel_for(N[2] + 1, threads, [&](long long layer) {
    const int ll = static_cast<int>(layer);
    for (int jj = 0; jj <= N[1]; ++jj)
      for (int ii = 0; ii <= N[0]; ++ii) {
        bool needed = false;
        for (int c = 0; c < 8 && !needed; ++c) {
          const int i = ii - (c & 1), j = jj - (c >> 1 & 1), l = ll - (c >> 2 & 1);
          needed = i >= 0 && j >= 0 && l >= 0 && i < N[0] && j < N[1] && l < N[2] && state[cell_id(i, j, l)] == 0;
        }
        if (!needed) continue;
        const double hv = h({o[0] + ii * f, o[1] + jj * f, o[2] + ll * f});
        node_flat[node_id(ii, jj, ll)] = hv >= (1 - opt.flat) * href && hv <= href * (1 + 1e-9) ? 1 : 0;
      }
  });
  parallel_for(N[2], threads, [&](long long layer) {
    const int l = static_cast<int>(layer);
    for (int j = 0; j < N[1]; ++j)
      for (int i = 0; i < N[0]; ++i) {
        std::uint8_t& s = state[cell_id(i, j, l)];
        if (s != 0) continue;
        bool ok = true;
        for (int c = 0; c < 8 && ok; ++c) ok = node_flat[node_id(i + (c & 1), j + (c >> 1 & 1), l + (c >> 2 & 1))] > 0;
        s = ok ? 2 : 1;
      }
  });
  // Connected sets of candidates (6-neighbours); each inside or outside as a
  // whole (no face comes near any of its cells), decided by ray parity.
  // Directions with unrelated components: a ray from a lattice-aligned
  // centre must not run through the edges of axis-aligned faces.
  const double dirs[3][3] = {{0.8431, 0.4122, 0.3451}, {-0.3183, 0.8814, -0.3489}, {0.2718, -0.3141, 0.9093}};
  constexpr int kMaxParityTests = 256;
  constexpr size_t kMinCells = 512;
  {
    // The sets side by side (set_roots); then in the order of their
    // smallest cells (the order of a scan that floods each set from its
    // first cell) each is decided, and the verdict goes to its cells.
    auto is_cand = [&](size_t c) { return state[c] == 2; };
    const size_t layer = static_cast<size_t>(N[0]) * N[1];
    const auto root = set_roots(ncell, threads, is_cand, [&](size_t c, auto&& join) {
      const int i = static_cast<int>(c % N[0]), j = static_cast<int>(c / N[0] % N[1]),
                l = static_cast<int>(c / layer);
      if (i + 1 < N[0] && state[c + 1] == 2) join(c + 1);
      if (j + 1 < N[1] && state[c + N[0]] == 2) join(c + N[0]);
      if (l + 1 < N[2] && state[c + layer] == 2) join(c + layer);
    });
    const auto size = set_sizes(root.get(), ncell, threads, is_cand);
    // The sets' roots in increasing order (found per block side by side);
    // only their verdicts are read.
    constexpr long long kRootBlock = 1 << 16;
    const long long rb = num_blocks(static_cast<long long>(ncell), kRootBlock);
    std::vector<std::vector<std::uint32_t>> block_roots(static_cast<size_t>(rb));
    parallel_for(rb, threads, [&](long long b) {
      for (size_t c = size_t(b) * kRootBlock, e = std::min(ncell, c + size_t(kRootBlock)); c < e; ++c)
        if (state[c] == 2 && root[c] == c) block_roots[size_t(b)].push_back(static_cast<std::uint32_t>(c));
    });
    const auto verdict = std::make_unique_for_overwrite<std::uint8_t[]>(ncell);
    int parity_tests = 0;
    for (const auto& br : block_roots)
      for (const std::uint32_t c : br) {
        // A set of fewer than 8 cells holds at most one tet's box; the parity
        // tests, each O(faces), are bounded (many small sets: a thin, twisted
        // domain, where a core gains little): past the bound a set gets no core.
        if (size[c] < kMinCells || ++parity_tests > kMaxParityTests) {
          verdict[c] = 1;
          continue;
        }
        const int i = static_cast<int>(c % N[0]), j = static_cast<int>(c / N[0] % N[1]),
                  l = static_cast<int>(c / layer);
        const double x[3] = {o[0] + (i + 0.5) * f, o[1] + (j + 0.5) * f, o[2] + (l + 0.5) * f};
        int votes = 0;
        for (const auto& d : dirs) {
          int hits = 0;
          for (const auto& t : faces)
            hits += ray_hits(x, d, m.point(t[0]).data(), m.point(t[1]).data(), m.point(t[2]).data());
          votes += hits & 1;
        }
        verdict[c] = votes >= 2 ? 3 : 1;
      }
    parallel_for(num_blocks(static_cast<long long>(ncell), 1 << 16), threads, [&](long long b) {
      for (size_t c = size_t(b) << 16, e = std::min(ncell, c + (size_t(1) << 16)); c < e; ++c)
        if (state[c] == 2) state[c] = verdict[root[c]];
    });
  }
  // The lattice's tets whose boxes lie in core cells: for each pair of
  // face-adjacent cubes, the two centres with an edge of the common face.
  // Points in fine-grid coordinates (corners even, centres odd), numbered on
  // first use, in loop order (deterministic).
  struct Cand {
    int v[4][3];
  };
  auto in_core = [&](const int* a0, const int* a1) {  // cells [a0, a1) all core
    for (int l = a0[2]; l < a1[2]; ++l)
      for (int j = a0[1]; j < a1[1]; ++j)
        for (int i = a0[0]; i < a1[0]; ++i)
          if (state[cell_id(i, j, l)] != 3) return false;
    return true;
  };
  // Candidate c (0..3) across cube A's face towards +axis: its grid points
  // and their box [b0, b1].
  auto make_cand = [](const int* A, int axis, int c, Cand& t, int* b0, int* b1) {
    const int u = (axis + 1) % 3, w = (axis + 2) % 3;
    const int du[4] = {0, 1, 1, 0}, dw[4] = {0, 0, 1, 1};
    for (int k = 0; k < 3; ++k) t.v[0][k] = 2 * A[k] + 1, t.v[1][k] = 2 * A[k] + 1;
    t.v[1][axis] += 2;
    for (int e = 0; e < 2; ++e) {
      const int cc = (c + e) % 4;
      t.v[2 + e][axis] = 2 * A[axis] + 2;
      t.v[2 + e][u] = 2 * (A[u] + du[cc]);
      t.v[2 + e][w] = 2 * (A[w] + dw[cc]);
    }
    for (int k = 0; k < 3; ++k) {
      b0[k] = std::min({t.v[0][k], t.v[1][k], t.v[2][k], t.v[3][k]});
      b1[k] = std::max({t.v[0][k], t.v[1][k], t.v[2][k], t.v[3][k]});
    }
  };
  // Orientation in grid coordinates equals that in space (the map is a
  // positive scaling and a shift).
  auto orient_int = [](const int* p0, const int* p1, const int* p2, const int* p3) {
    const long long u[3] = {p1[0] - p0[0], p1[1] - p0[1], p1[2] - p0[2]};
    const long long v[3] = {p2[0] - p0[0], p2[1] - p0[1], p2[2] - p0[2]};
    const long long w[3] = {p3[0] - p0[0], p3[1] - p0[1], p3[2] - p0[2]};
    return u[0] * (v[1] * w[2] - v[2] * w[1]) - u[1] * (v[0] * w[2] - v[2] * w[0]) + u[2] * (v[0] * w[1] - v[1] * w[0]);
  };
  // Per layer of cubes (side by side): which of a cube's 12 candidates are
  // in (bit 4 axis + c), then, from the layers' counts, each candidate at
  // its place in cube order (l, j, i, axis, c): the order of one loop.
  const size_t ncube = static_cast<size_t>(n[0]) * n[1] * n[2];
  std::vector<std::uint16_t> cand_bits(ncube, 0);
  std::vector<size_t> layer_count(static_cast<size_t>(n[2]) + 1, 0);
  auto cube_id = [&](int i, int j, int l) { return (static_cast<size_t>(l) * n[1] + j) * n[0] + i; };
  parallel_for(n[2], threads, [&](long long layer) {
    const int l = static_cast<int>(layer);
    size_t count = 0;
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i) {
        const int A[3] = {i, j, l};
        std::uint16_t bits = 0;
        for (int axis = 0; axis < 3; ++axis) {
          if (A[axis] + 1 >= n[axis]) continue;
          for (int c = 0; c < 4; ++c) {
            Cand t;
            int b0[3], b1[3];
            make_cand(A, axis, c, t, b0, b1);
            if (in_core(b0, b1)) bits = static_cast<std::uint16_t>(bits | 1u << (4 * axis + c)), ++count;
          }
        }
        cand_bits[cube_id(i, j, l)] = bits;
      }
    layer_count[size_t(l) + 1] = count;
  });
  for (int l = 0; l < n[2]; ++l) layer_count[size_t(l) + 1] += layer_count[size_t(l)];
  const auto cand = std::make_unique_for_overwrite<Cand[]>(layer_count.back());
  parallel_for(n[2], threads, [&](long long layer) {
    const int l = static_cast<int>(layer);
    size_t at = layer_count[size_t(l)];
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i) {
        const int A[3] = {i, j, l};
        const std::uint16_t bits = cand_bits[cube_id(i, j, l)];
        for (int b = 0; b < 12; ++b) {
          if (!(bits >> b & 1)) continue;
          Cand& t = cand[at++];
          int b0[3], b1[3];
          make_cand(A, b / 4, b % 4, t, b0, b1);
          if (orient_int(t.v[0], t.v[1], t.v[2], t.v[3]) < 0) std::swap(t.v[2], t.v[3]);
        }
      }
  });
  std::vector<std::uint16_t>().swap(cand_bits);
  // The boundary of a set of lattice tets may be non-manifold (two parts
  // meeting along an edge) or have spikes (a tet with three or four faces
  // on it, a thin fin the front would have to wrap): such tets are dropped,
  // in rounds, until every boundary edge is used once each way.
  //
  // Faces and edges are keyed by their smallest grid node and the offsets
  // of the others (each within -2..2 per axis: 7 bits), sorted instead of
  // hashed (hash maps were ~8 % of a run on the sphere at ~140k tets).
  const std::uint64_t nx = static_cast<std::uint64_t>(N[0] + 1), ny = static_cast<std::uint64_t>(N[1] + 1);
  auto nid = [&](const int* p) { return (static_cast<std::uint64_t>(p[2]) * ny + p[1]) * nx + p[0]; };
  auto offset = [](const int* from, const int* to) {
    return static_cast<std::uint64_t>((to[0] - from[0] + 2) + 5 * (to[1] - from[1] + 2) + 25 * (to[2] - from[2] + 2));
  };
  auto lex_less = [](const int* a, const int* b) {
    return a[2] != b[2] ? a[2] < b[2] : a[1] != b[1] ? a[1] < b[1] : a[0] < b[0];
  };
  auto face_key = [&](const int* a, const int* b, const int* c) {
    const int* v[3] = {a, b, c};
    std::sort(v, v + 3, lex_less);
    return nid(v[0]) << 14 | offset(v[0], v[1]) << 7 | offset(v[0], v[2]);
  };
  auto edge_key = [&](const int* from, const int* to) { return nid(from) << 7 | offset(from, to); };
  constexpr int kTetFace[4][3] = {{0, 1, 2}, {0, 2, 3}, {0, 3, 1}, {1, 3, 2}};
  const size_t ntet = layer_count.back();
  std::vector<char> alive(ntet, 1);
  // Tet faces sorted by (key, tet face): face id per tet face, the tets
  // using each face. Packed into one word when both fit (half the memory,
  // a faster sort), else as pairs: the same order either way, and for any
  // thread count (the elements are distinct).
  // (Large arrays filled by the threads, not zeroed first: their pages are
  // first touched side by side.)
  const auto face_of = std::make_unique_for_overwrite<std::uint32_t[]>(4 * ntet);
  std::vector<std::uint8_t> count;  // live tets on each face
  const auto other = std::make_unique_for_overwrite<std::int64_t[]>(4 * ntet);  // the tet across each tet face
  // Runs of equal keys are the faces, numbered in key order; side by side
  // over fixed blocks of the sorted array: each block takes the runs that
  // start in it (counted first, so each knows its first face's number).
  auto group = [&](size_t nf, auto key_at, auto id_at) {
    constexpr long long kGroupBlock = 1 << 16;
    const long long gb = num_blocks(static_cast<long long>(nf), kGroupBlock);
    auto starts = [&](size_t i) { return i == 0 || key_at(i) != key_at(i - 1); };
    std::vector<size_t> faces_before(size_t(gb) + 1, 0);
    parallel_for(gb, threads, [&](long long b) {
      size_t c = 0;
      for (size_t i = size_t(b) * kGroupBlock, e = std::min(nf, i + size_t(kGroupBlock)); i < e; ++i) c += starts(i);
      faces_before[size_t(b) + 1] = c;
    });
    for (size_t b = 0; b < size_t(gb); ++b) faces_before[b + 1] += faces_before[b];
    count.resize(faces_before.back());
    parallel_for(gb, threads, [&](long long b) {
      size_t i = size_t(b) * kGroupBlock;
      const size_t e = std::min(nf, i + size_t(kGroupBlock));
      while (i < e && !starts(i)) ++i;
      for (size_t g = faces_before[size_t(b)]; i < e; ++g) {
        size_t j = i + 1;
        while (j < nf && key_at(j) == key_at(i)) ++j;
        for (size_t k = i; k < j; ++k) face_of[id_at(k)] = static_cast<std::uint32_t>(g);
        if (j - i == 2) other[id_at(i)] = id_at(i + 1) / 4, other[id_at(i + 1)] = id_at(i) / 4;
        count[g] = static_cast<std::uint8_t>(j - i);
        i = j;
      }
    });
  };
  auto fill = [&](auto put) {
    constexpr long long kBlock = 1 << 15;
    parallel_for(num_blocks(static_cast<long long>(ntet), kBlock), threads, [&](long long b) {
      for (size_t ti = size_t(b * kBlock), e = std::min(ntet, ti + size_t(kBlock)); ti < e; ++ti)
        for (int k = 0; k < 4; ++k) {
          const Cand& t = cand[ti];
          put(4 * ti + k, face_key(t.v[kTetFace[k][0]], t.v[kTetFace[k][1]], t.v[kTetFace[k][2]]));
          other[4 * ti + k] = -1;
        }
    });
  };
  auto bits = [](std::uint64_t x) {
    int b = 0;
    while (x >> b) ++b;
    return b;
  };
  const int id_bits = bits(4 * ntet), key_bits = bits(nx * ny * static_cast<std::uint64_t>(N[2] + 1)) + 14;
  if (id_bits + key_bits <= 64) {
    const auto tf = std::make_unique_for_overwrite<std::uint64_t[]>(4 * ntet);
    fill([&](size_t i, std::uint64_t key) { tf[i] = key << id_bits | i; });
    parallel_sort(tf.get(), tf.get() + 4 * ntet, threads);
    const std::uint64_t mask = (std::uint64_t{1} << id_bits) - 1;
    group(
        4 * ntet, [&](size_t i) { return tf[i] >> id_bits; },
        [&](size_t i) { return static_cast<std::uint32_t>(tf[i] & mask); });
  } else {
    std::vector<std::pair<std::uint64_t, std::uint32_t>> tf(4 * ntet);
    fill([&](size_t i, std::uint64_t key) { tf[i] = {key, static_cast<std::uint32_t>(i)}; });
    parallel_sort(tf.data(), tf.data() + tf.size(), threads);
    group(
        tf.size(), [&](size_t i) { return tf[i].first; }, [&](size_t i) { return tf[i].second; });
  }
  auto kill = [&](size_t ti) {
    alive[ti] = 0;
    for (int k = 0; k < 4; ++k) --count[face_of[4 * ti + k]];
  };
  // The tets with a face on the boundary (the only ones a round can drop).
  std::vector<size_t> rim;
  {
    // Found per block side by side, joined in block order (tet order).
    constexpr long long kRimBlock = 1 << 15;
    const long long rbn = num_blocks(static_cast<long long>(ntet), kRimBlock);
    std::vector<std::vector<size_t>> part(static_cast<size_t>(rbn));
    parallel_for(rbn, threads, [&](long long b) {
      for (size_t ti = size_t(b) * kRimBlock, e = std::min(ntet, ti + size_t(kRimBlock)); ti < e; ++ti)
        for (int k = 0; k < 4; ++k)
          if (count[face_of[4 * ti + k]] == 1) {
            part[size_t(b)].push_back(ti);
            break;
          }
    });
    size_t total = 0;
    for (const auto& p : part) total += p.size();
    rim.reserve(total);
    for (const auto& p : part) rim.insert(rim.end(), p.begin(), p.end());
  }
  std::vector<std::uint64_t> edges, bad;
  for (int round = 0;; ++round) {
    // Directed boundary edges of the outward faces (t's face k reversed).
    edges.clear();
    for (size_t ti : rim) {
      if (!alive[ti]) continue;
      const Cand& t = cand[ti];
      for (int k = 0; k < 4; ++k) {
        if (count[face_of[4 * ti + k]] != 1) continue;
        const int* a = t.v[kTetFace[k][0]];
        const int* b = t.v[kTetFace[k][2]];
        const int* c = t.v[kTetFace[k][1]];
        edges.push_back(edge_key(a, b)), edges.push_back(edge_key(b, c)), edges.push_back(edge_key(c, a));
      }
    }
    std::sort(edges.begin(), edges.end());
    bad.clear();
    for (size_t i = 1; i < edges.size(); ++i)
      if (edges[i] == edges[i - 1] && (bad.empty() || bad.back() != edges[i])) bad.push_back(edges[i]);
    std::vector<size_t> drop;
    for (size_t ti : rim) {
      if (!alive[ti]) continue;
      const Cand& t = cand[ti];
      int nb = 0;
      bool is_bad = false;
      for (int k = 0; k < 4; ++k) {
        if (count[face_of[4 * ti + k]] != 1) continue;
        ++nb;
        const int* a = t.v[kTetFace[k][0]];
        const int* b = t.v[kTetFace[k][2]];
        const int* c = t.v[kTetFace[k][1]];
        for (std::uint64_t e : {edge_key(a, b), edge_key(b, c), edge_key(c, a)})
          is_bad = is_bad || std::binary_search(bad.begin(), bad.end(), e);
      }
      if (is_bad || nb >= 3) drop.push_back(ti);
    }
    if (drop.empty()) break;
    if (round == 31) return LatticeCore{};  // not settled: no core (never seen)
    for (size_t ti : drop) {
      kill(ti);
      for (int k = 0; k < 4; ++k)  // its neighbours join the rim
        if (other[4 * ti + k] >= 0 && alive[static_cast<size_t>(other[4 * ti + k])])
          rim.push_back(static_cast<size_t>(other[4 * ti + k]));
    }
    std::sort(rim.begin(), rim.end());
    rim.erase(std::unique(rim.begin(), rim.end()), rim.end());
  }
  // A small connected part of the core (a block's corner, far from a finer
  // region) saves few steps, and the shell that wraps it is tight on two or
  // three sides: ball_in_block at h 2 got a part of ~100 tets in each
  // corner and its min dihedral fell from 28.1 to 24.7 degrees. Parts of
  // fewer than kMinPartTets tets are dropped.
  {
    constexpr size_t kMinPartTets = 2000;
    // The parts side by side (set_roots: the same parts for any count).
    auto live = [&](size_t ti) { return alive[ti] != 0; };
    const auto root = set_roots(ntet, threads, live, [&](size_t ti, auto&& join) {
      for (int k = 0; k < 4; ++k) {
        const std::int64_t u = other[4 * ti + k];
        if (u > static_cast<std::int64_t>(ti) && alive[static_cast<size_t>(u)]) join(static_cast<size_t>(u));
      }
    });
    const auto size = set_sizes(root.get(), ntet, threads, live);
    // The tets of small parts found per block side by side, then killed in
    // tet order on this thread (kill counts down shared faces).
    constexpr long long kPartBlock = 1 << 15;
    const long long pbn = num_blocks(static_cast<long long>(ntet), kPartBlock);
    std::vector<std::vector<size_t>> small(static_cast<size_t>(pbn));
    parallel_for(pbn, threads, [&](long long b) {
      for (size_t ti = size_t(b) * kPartBlock, e = std::min(ntet, ti + size_t(kPartBlock)); ti < e; ++ti)
        if (alive[ti] && size[root[ti]] < kMinPartTets) small[size_t(b)].push_back(ti);
    });
    for (const auto& sb : small)
      for (size_t ti : sb) kill(ti);
  }
  // Points (numbered on first use, in tet order: deterministic) and tets,
  // side by side: each point's first use found by tasks over ranges of the
  // grid (each scanning all tets), the uses numbered by a count over blocks
  // of tets, then the tets and their boundary faces per block, in order.
  const Index base = m.num_points();
  const size_t nnode = static_cast<size_t>(nx * ny * static_cast<std::uint64_t>(N[2] + 1));
  // (Both filled side by side: their pages are first touched by the threads.)
  const auto pt = std::make_unique_for_overwrite<Index[]>(nnode);
  const auto first_use = std::make_unique_for_overwrite<std::uint8_t[]>(4 * ntet);
  {
    constexpr long long kFillBlock = 1 << 16;
    parallel_for(num_blocks(static_cast<long long>(nnode), kFillBlock), threads, [&](long long b) {
      std::fill(pt.get() + size_t(b) * kFillBlock, pt.get() + std::min(nnode, size_t(b + 1) * size_t(kFillBlock)), Index(-1));
    });
    parallel_for(num_blocks(static_cast<long long>(4 * ntet), kFillBlock), threads, [&](long long b) {
      std::fill(first_use.get() + size_t(b) * kFillBlock,
                first_use.get() + std::min(4 * ntet, size_t(b + 1) * size_t(kFillBlock)), std::uint8_t{0});
    });
  }
  const long long ranges = std::max(1, threads);
  parallel_for(ranges, threads, [&](long long r) {
    const std::uint64_t lo = nnode * static_cast<std::uint64_t>(r) / static_cast<std::uint64_t>(ranges);
    const std::uint64_t hi = nnode * static_cast<std::uint64_t>(r + 1) / static_cast<std::uint64_t>(ranges);
    for (size_t ti = 0; ti < ntet; ++ti) {
      if (!alive[ti]) continue;
      for (int k = 0; k < 4; ++k) {
        const std::uint64_t id = nid(cand[ti].v[k]);
        if (id >= lo && id < hi && pt[id] == -1) pt[id] = -2, first_use[4 * ti + size_t(k)] = 1;
      }
    }
  });
  constexpr long long kBlock = 1 << 15;
  const long long nb = num_blocks(static_cast<long long>(ntet), kBlock);
  std::vector<size_t> new_before(size_t(nb) + 1, 0), tets_before(size_t(nb) + 1, 0);
  parallel_for(nb, threads, [&](long long b) {
    for (size_t ti = size_t(b) * kBlock, e = std::min(ntet, ti + size_t(kBlock)); ti < e; ++ti) {
      tets_before[size_t(b) + 1] += alive[ti] ? 1 : 0;
      for (int k = 0; k < 4; ++k) new_before[size_t(b) + 1] += first_use[4 * ti + size_t(k)];
    }
  });
  for (size_t b = 0; b < size_t(nb); ++b) new_before[b + 1] += new_before[b], tets_before[b + 1] += tets_before[b];
  core.points.resize(new_before.back());
  if (opt.room_for > 0) {
    // In doubles: the estimate may be huge (a tiny h somewhere) or not finite.
    const double n = static_cast<double>(tets_before.back());
    core.tets.reserve(static_cast<size_t>(std::min(2 * n, std::max(n, opt.room_for))));
  }
  core.tets.resize(tets_before.back());
  std::vector<std::vector<std::array<Index, 3>>> front(static_cast<size_t>(nb));
  std::vector<char> centre_used(static_cast<size_t>(n[0]) * n[1] * n[2], 0);
  parallel_for(nb, threads, [&](long long b) {
    size_t at = new_before[size_t(b)];
    for (size_t ti = size_t(b) * kBlock, e = std::min(ntet, ti + size_t(kBlock)); ti < e; ++ti)
      for (int k = 0; k < 4; ++k)
        if (first_use[4 * ti + size_t(k)]) {
          const int* p = cand[ti].v[k];
          pt[nid(p)] = base + static_cast<Index>(at);
          core.points[at++] = {o[0] + p[0] * f, o[1] + p[1] * f, o[2] + p[2] * f};
        }
  });
  parallel_for(nb, threads, [&](long long b) {
    size_t at = tets_before[size_t(b)];
    for (size_t ti = size_t(b) * kBlock, e = std::min(ntet, ti + size_t(kBlock)); ti < e; ++ti) {
      if (!alive[ti]) continue;
      const Cand& t = cand[ti];
      std::array<Index, 4> tet;
      for (int k = 0; k < 4; ++k) tet[k] = pt[nid(t.v[k])];
      for (int k = 0; k < 2; ++k) {
        const int* c = t.v[k];
        std::atomic_ref<char>(centre_used[(static_cast<size_t>(c[2] / 2) * n[1] + c[1] / 2) * n[0] + c[0] / 2])
            .store(1, std::memory_order_relaxed);
      }
      core.tets[at++] = tet;
      // The boundary: tet faces not shared by two core tets, outward (the
      // front's orientation: the normal into the unmeshed shell).
      for (int k = 0; k < 4; ++k)
        if (count[face_of[4 * ti + k]] == 1)
          front[size_t(b)].push_back({tet[kTetFace[k][0]], tet[kTetFace[k][2]], tet[kTetFace[k][1]]});
    }
  });
  for (const auto& fb : front) core.front.insert(core.front.end(), fb.begin(), fb.end());
  for (char c : centre_used) core.cubes += c;
  return core;
}

}  // namespace mg::front3d
