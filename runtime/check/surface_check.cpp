// check_surface_mesh (declared in mesh_check.h): the surface triangles of a
// 3D mesh, per domain and as a whole (issue 5, "Checks the mesher itself
// makes after this stage").
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <map>
#include <numeric>
#include <tuple>
#include <unordered_map>

#include "check/mesh_check.h"
#include "check/centroid.h"
#include "check/orientation.h"
#include "check/triangle_intersection.h"
#include "mesh/parallel_for.h"

namespace mg::check {
namespace {

bool degenerate(const Mesh& m, const Triangle& t) {
  if (t.v[0] == t.v[1] || t.v[1] == t.v[2] || t.v[0] == t.v[2]) return true;
  const Vec3 &a = m.point(t.v[0]), &b = m.point(t.v[1]), &c = m.point(t.v[2]);
  for (int axis = 0; axis < 3; ++axis)
    if (orient2d_projected(a, b, c, axis) != 0) return false;
  return true;  // collinear in all three projections: collinear in 3D
}

// Around an edge lo-hi shared by 2k > 2 triangles of one domain (solids
// touching along an edge or at a point, issue 19): the triangles in order of
// their angle about the axis lo -> hi. The boundary is a union of manifold
// pieces meeting there iff the orientations alternate around the edge: an
// outward normal points to increasing angle for a triangle running lo -> hi
// (dir 0), so the domain's wedges run from each dir-1 triangle to the next
// (a dir-0 one), the two faces of one piece there. False if the order does
// not alternate (also for an odd count) or two triangles are at one angle
// (a fin folded onto another bounds no wedge).
template <class E>
bool alternates_around_edge(const Mesh& m, const std::vector<std::array<Index, 3>>& tris, const std::vector<E>& edges,
                            size_t i, size_t j) {
  const Vec3 &a = m.point(edges[i].lo), &b = m.point(edges[i].hi);
  const double e[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
  const double ee = e[0] * e[0] + e[1] * e[1] + e[2] * e[2];
  if (!(ee > 0)) return false;
  // Each triangle's third vertex, its offset from a made perpendicular to e.
  auto offset = [&](size_t k, double d[3]) {
    const auto& t = tris[size_t(edges[k].t)];
    Index x = t[0];
    for (Index v : t)
      if (v != edges[k].lo && v != edges[k].hi) x = v;
    const Vec3& p = m.point(x);
    double q[3] = {p[0] - a[0], p[1] - a[1], p[2] - a[2]};
    const double s = (q[0] * e[0] + q[1] * e[1] + q[2] * e[2]) / ee;
    for (int c = 0; c < 3; ++c) d[c] = q[c] - s * e[c];
  };
  double u[3], w[3];
  offset(i, u);
  w[0] = e[1] * u[2] - e[2] * u[1];
  w[1] = e[2] * u[0] - e[0] * u[2];
  w[2] = e[0] * u[1] - e[1] * u[0];
  std::vector<std::pair<double, size_t>> order;
  for (size_t k = i; k < j; ++k) {
    double d[3];
    offset(k, d);
    const double x = d[0] * u[0] + d[1] * u[1] + d[2] * u[2], y = (d[0] * w[0] + d[1] * w[1] + d[2] * w[2]);
    order.push_back({std::atan2(y / std::sqrt(ee), x), k});
  }
  std::sort(order.begin(), order.end());
  const size_t n = order.size();
  for (size_t k = 0; k < n; ++k) {
    const auto &cur = order[k], &next = order[(k + 1) % n];
    double gap = next.first - cur.first;
    if (k + 1 == n) gap += 2 * M_PI;
    if (!(gap > 1e-9) || edges[cur.second].dir == edges[next.second].dir) return false;
  }
  return true;
}

// One domain's boundary: closed, consistently oriented, enclosing a positive
// volume; manifold but where pieces of it meet only along an edge or at a
// point (alternates_around_edge), as the boundary of two boxes touching along an
// edge or at a corner, a valid tet mesh (Netgen meshes them too). A vertex
// with several fans is then such a point: every edge at it has its pairs, so
// each fan is closed; fans that cross are found by the intersection test, and the
// volume check holds the tets against these triangles.
void check_domain_surface(const Mesh& m, int domain, const std::vector<std::array<Index, 3>>& tris,
                          const std::vector<Index>& ids, Report& r, size_t maxp) {
  const std::string dom = " of domain " + std::to_string(domain);
  struct E { Index lo, hi; int dir; Index t; };
  std::vector<E> edges;
  for (size_t t = 0; t < tris.size(); ++t)
    for (int k = 0; k < 3; ++k) {
      Index u = tris[t][size_t(k)], w = tris[t][size_t((k + 1) % 3)];
      edges.push_back({std::min(u, w), std::max(u, w), u < w ? 0 : 1, Index(t)});
    }
  std::sort(edges.begin(), edges.end(),
            [](const E& a, const E& b) { return std::tie(a.lo, a.hi, a.t) < std::tie(b.lo, b.hi, b.t); });
  for (size_t i = 0; i < edges.size();) {
    size_t j = i;
    while (j < edges.size() && edges[j].lo == edges[i].lo && edges[j].hi == edges[i].hi) ++j;
    std::vector<Index> which;
    for (size_t k = i; k < j; ++k) which.push_back(ids[size_t(edges[k].t)]);
    Index ev[2] = {edges[i].lo, edges[i].hi};
    Vec3 where = centroid(m, ev, 2);
    if (j - i == 1) {
      r.add({"open edge: the boundary" + dom + " is not closed", ElementKind::Triangle, which, where}, maxp);
    } else if (j - i > 2) {
      if (!alternates_around_edge(m, tris, edges, i, j))
        r.add({"non-manifold edge shared by " + std::to_string(j - i) + " triangles of the boundary" + dom,
               ElementKind::Triangle, which, where},
              maxp);
    } else if (edges[i].dir == edges[i + 1].dir) {
      r.add({"inconsistently oriented triangles on the boundary" + dom, ElementKind::Triangle, which, where}, maxp);
    }
    i = j;
  }
  // Orientation: the enclosed volume must be positive (outward normals).
  auto bb = m.bounding_box();
  Vec3 c{(bb[0][0] + bb[1][0]) / 2, (bb[0][1] + bb[1][1]) / 2, (bb[0][2] + bb[1][2]) / 2};
  double vol = 0;
  for (const auto& t : tris) {
    const Vec3 &a = m.point(t[0]), &b = m.point(t[1]), &d = m.point(t[2]);
    double u[3] = {a[0] - c[0], a[1] - c[1], a[2] - c[2]}, v[3] = {b[0] - c[0], b[1] - c[1], b[2] - c[2]},
           w[3] = {d[0] - c[0], d[1] - c[1], d[2] - c[2]};
    vol += u[0] * (v[1] * w[2] - v[2] * w[1]) - u[1] * (v[0] * w[2] - v[2] * w[0]) + u[2] * (v[0] * w[1] - v[1] * w[0]);
  }
  if (!tris.empty() && vol <= 0)
    r.add({"the boundary" + dom + " is oriented inward (enclosed volume " + std::to_string(vol / 6) + ")",
           ElementKind::Domain, {Index(domain)}, c},
          maxp);
}

// A sheet (a surface tlo: the same domain on both sides of its face): its
// triangles consistently oriented, an edge shared by at most two of them,
// and every open edge (one triangle) on an edge of the geometry (a segment
// of the mesh, if it has any): the sheet's free boundary or its curves on
// other faces.
void check_sheet(const Mesh& m, int face, const std::vector<Index>& ids,
                 const std::vector<std::array<Index, 2>>& segments, Report& r, size_t maxp) {
  const std::string of = " of the sheet (face " + std::to_string(face) + ")";
  struct E { Index lo, hi; int dir; Index t; };
  std::vector<E> edges;
  for (Index t : ids)
    for (int k = 0; k < 3; ++k) {
      const Index u = m.triangle(t).v[size_t(k)], w = m.triangle(t).v[size_t((k + 1) % 3)];
      edges.push_back({std::min(u, w), std::max(u, w), u < w ? 0 : 1, t});
    }
  std::sort(edges.begin(), edges.end(),
            [](const E& a, const E& b) { return std::tie(a.lo, a.hi, a.t) < std::tie(b.lo, b.hi, b.t); });
  for (size_t i = 0; i < edges.size();) {
    size_t j = i;
    while (j < edges.size() && edges[j].lo == edges[i].lo && edges[j].hi == edges[i].hi) ++j;
    std::vector<Index> which;
    for (size_t k = i; k < j; ++k) which.push_back(edges[k].t);
    Index ev[2] = {edges[i].lo, edges[i].hi};
    const Vec3 where = centroid(m, ev, 2);
    if (j - i == 1) {
      // (A mesh read from a file without its edges says nothing about them.)
      if (!segments.empty() &&
          !std::binary_search(segments.begin(), segments.end(), std::array<Index, 2>{edges[i].lo, edges[i].hi}))
        r.add({"open edge" + of + " is on no edge of the geometry", ElementKind::Triangle, which, where}, maxp);
    } else if (j - i > 2) {
      r.add({"edge shared by " + std::to_string(j - i) + " triangles" + of, ElementKind::Triangle, which, where},
            maxp);
    } else if (edges[i].dir == edges[i + 1].dir) {
      r.add({"inconsistently oriented triangles" + of, ElementKind::Triangle, which, where}, maxp);
    }
    i = j;
  }
}

// Why two crossing triangles of different faces may cross: their normals
// within 10 degrees of colinear, as the chords of two faces touching with
// colinear normals (section 3.3, a 0-degree cusp: a cavity touching its
// outer sphere from inside), else "".
std::string cusp_note(const Mesh& m, const Triangle& a, const Triangle& b) {
  if (a.face < 0 || b.face < 0 || a.face == b.face) return "";
  auto normal = [&m](const Triangle& t, double n[3]) {
    const Vec3 &p = m.point(t.v[0]), &q = m.point(t.v[1]), &r = m.point(t.v[2]);
    const double u[3] = {q[0] - p[0], q[1] - p[1], q[2] - p[2]}, v[3] = {r[0] - p[0], r[1] - p[1], r[2] - p[2]};
    n[0] = u[1] * v[2] - u[2] * v[1];
    n[1] = u[2] * v[0] - u[0] * v[2];
    n[2] = u[0] * v[1] - u[1] * v[0];
    return std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  };
  double na[3], nb[3];
  const double la = normal(a, na), lb = normal(b, nb);
  if (!(la > 0 && lb > 0)) return "";
  const double c = std::min(1.0, std::abs(na[0] * nb[0] + na[1] * nb[1] + na[2] * nb[2]) / (la * lb));
  if (c < std::cos(10 * M_PI / 180)) return "";
  char buf[200];
  std::snprintf(buf, sizeof buf,
                " where faces %d and %d touch with normals %.2g degrees from colinear (a 0-degree cusp, section 3.3)",
                a.face, b.face, std::acos(c) * 180 / M_PI);
  return buf;
}

// All pairs of surface triangles whose bounding boxes overlap, found with a
// uniform grid of about one cell per triangle; each pair is tested once, in
// the cell holding the low corner of the two boxes' overlap. The cells are
// tested in blocks side by side (threads), each block's crossings kept in
// its order, and reported in the grid's order of cells: the same report for
// any thread count.
void check_intersections(const Mesh& m, Report& r, size_t maxp, int threads) {
  const Index n = m.num_triangles();
  if (n < 2) return;
  std::vector<std::array<Vec3, 2>> box(static_cast<size_t>(n));
  double mean = 0;
  for (Index i = 0; i < n; ++i) {
    const Triangle& t = m.triangle(i);
    box[size_t(i)] = {m.point(t.v[0]), m.point(t.v[0])};
    for (Index v : t.v)
      for (int k = 0; k < 3; ++k) {
        box[size_t(i)][0][size_t(k)] = std::min(box[size_t(i)][0][size_t(k)], m.point(v)[size_t(k)]);
        box[size_t(i)][1][size_t(k)] = std::max(box[size_t(i)][1][size_t(k)], m.point(v)[size_t(k)]);
      }
    for (int k = 0; k < 3; ++k) mean += (box[size_t(i)][1][size_t(k)] - box[size_t(i)][0][size_t(k)]) / (3.0 * n);
  }
  auto bb = m.bounding_box();
  double ext = 0;
  for (int k = 0; k < 3; ++k) ext = std::max(ext, bb[1][size_t(k)] - bb[0][size_t(k)]);
  if (ext == 0) return;
  // Cells about the mean triangle size, but not more than ~8n cells.
  double cell = std::max({mean, ext / 1024.0, ext / std::cbrt(8.0 * n)});
  int dims[3];
  for (int k = 0; k < 3; ++k) dims[k] = std::max(1, int(std::ceil((bb[1][size_t(k)] - bb[0][size_t(k)]) / cell)) + 1);
  auto cell_of = [&](double x, int k) {
    return std::clamp(int((x - bb[0][size_t(k)]) / cell), 0, dims[k] - 1);
  };
  std::unordered_map<long long, std::vector<Index>> grid;
  auto key = [&](int i, int j, int k) { return (static_cast<long long>(k) * dims[1] + j) * dims[0] + i; };
  for (Index t = 0; t < n; ++t) {
    int lo[3], hi[3];
    for (int k = 0; k < 3; ++k) {
      lo[k] = cell_of(box[size_t(t)][0][size_t(k)], k);
      hi[k] = cell_of(box[size_t(t)][1][size_t(k)], k);
    }
    for (int z = lo[2]; z <= hi[2]; ++z)
      for (int y = lo[1]; y <= hi[1]; ++y)
        for (int x = lo[0]; x <= hi[0]; ++x) grid[key(x, y, z)].push_back(t);
  }
  std::vector<const std::pair<const long long, std::vector<Index>>*> cells;
  cells.reserve(grid.size());
  for (const auto& c : grid) cells.push_back(&c);
  constexpr long long kCells = 4096;
  std::vector<std::vector<std::array<Index, 2>>> crossing(size_t(num_blocks(long(cells.size()), kCells)));
  parallel_for(static_cast<long long>(crossing.size()), threads, [&](long long blk) {
    const size_t end = std::min(cells.size(), size_t(blk + 1) * size_t(kCells));
    for (size_t c = size_t(blk) * size_t(kCells); c < end; ++c) {
      const long long cellkey = cells[c]->first;
      const std::vector<Index>& list = cells[c]->second;
      for (size_t a = 0; a < list.size(); ++a)
        for (size_t b = a + 1; b < list.size(); ++b) {
          Index s = list[a], t = list[b];
          const auto &A = box[size_t(s)], &B = box[size_t(t)];
          bool overlap = true;
          int low[3];
          for (int k = 0; k < 3; ++k) {
            overlap = overlap && A[0][size_t(k)] <= B[1][size_t(k)] && B[0][size_t(k)] <= A[1][size_t(k)];
            low[k] = cell_of(std::max(A[0][size_t(k)], B[0][size_t(k)]), k);
          }
          if (!overlap || key(low[0], low[1], low[2]) != cellkey) continue;
          if (triangles_intersect(m, m.triangle(s).v, m.triangle(t).v)) crossing[size_t(blk)].push_back({s, t});
        }
    }
  });
  for (const auto& blk : crossing)
    for (const auto& [s, t] : blk) {
      Vec3 w = centroid(m, m.triangle(s).v.data(), 3);
      r.add({"surface triangles intersect" + cusp_note(m, m.triangle(s), m.triangle(t)), ElementKind::Triangle,
             {s, t}, w},
            maxp);
    }
}

}  // namespace

Report check_surface_mesh_triangles(const Mesh& m, const Options& opt) {
  Report r;
  const size_t maxp = opt.max_problems;
  bool any_degenerate = false;
  // Blocks of triangles side by side, reported in triangle order.
  constexpr long long kBlock = 1 << 14;
  std::vector<std::vector<Index>> bad(size_t(num_blocks(m.num_triangles(), kBlock)));
  parallel_for(static_cast<long long>(bad.size()), opt.threads, [&](long long blk) {
    const Index end = Index(std::min<long long>(m.num_triangles(), (blk + 1) * kBlock));
    for (Index i = Index(blk * kBlock); i < end; ++i)
      if (degenerate(m, m.triangle(i))) bad[size_t(blk)].push_back(i);
  });
  for (const auto& blk : bad)
    for (Index i : blk) {
      any_degenerate = true;
      r.add({"degenerate surface triangle", ElementKind::Triangle, {i}, centroid(m, m.triangle(i).v.data(), 3)},
            maxp);
    }
  // Each domain's boundary, oriented outward.
  std::map<int, std::pair<std::vector<std::array<Index, 3>>, std::vector<Index>>> by_domain;
  std::map<int, std::vector<Index>> sheets;  // face -> its triangles
  for (Index i = 0; i < m.num_triangles(); ++i) {
    const Triangle& t = m.triangle(i);
    if (t.face < 0) continue;
    const FaceDescriptor& fd = m.face_descriptor(t.face);
    if (fd.domain_in == fd.domain_out) {  // a sheet: no part of a domain's boundary
      sheets[t.face].push_back(i);
      continue;
    }
    if (fd.domain_in > 0) {
      by_domain[fd.domain_in].first.push_back(t.v);
      by_domain[fd.domain_in].second.push_back(i);
    }
    if (fd.domain_out > 0) {
      by_domain[fd.domain_out].first.push_back({t.v[0], t.v[2], t.v[1]});
      by_domain[fd.domain_out].second.push_back(i);
    }
  }
  for (const auto& [d, tl] : by_domain) check_domain_surface(m, d, tl.first, tl.second, r, maxp);
  if (!sheets.empty()) {
    std::vector<std::array<Index, 2>> segments;
    for (Index i = 0; i < m.num_segments(); ++i)
      segments.push_back({std::min(m.segment(i).v[0], m.segment(i).v[1]), std::max(m.segment(i).v[0], m.segment(i).v[1])});
    std::sort(segments.begin(), segments.end());
    for (const auto& [f, ids] : sheets) check_sheet(m, f, ids, segments, r, maxp);
  }
  // The intersection tests assume nondegenerate triangles.
  if (opt.intersections && !any_degenerate) check_intersections(m, r, maxp, opt.threads);
  return r;
}

}  // namespace mg::check
