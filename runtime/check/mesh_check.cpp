#include "check/mesh_check.h"

#include "mesh/prism_split.h"

#include <algorithm>
#include <cassert>
#include <cstdint>
#include <cmath>
#include <cstdio>
#include <map>
#include <tuple>

#include "check/centroid.h"
#include "check/orientation.h"
#include "mesh/parallel_for.h"

namespace mg::check {

// ------------------------------------------------------------- the report

void Report::add(Problem p, size_t max) {
  ok = false;
  ++num_problems;
  if (problems.size() < max) problems.push_back(std::move(p));
}

void Report::merge(const Report& r, size_t max) {
  ok = ok && r.ok;
  num_problems += r.num_problems;
  for (const Problem& p : r.problems)
    if (problems.size() < max) problems.push_back(p);
}

std::string Report::to_string() const {
  static const char* kind[] = {"tet", "triangle", "segment", "point", "domain"};
  std::string s;
  char buf[160];
  for (const Problem& p : problems) {
    s += "error: " + p.what;
    if (!p.elements.empty()) {
      s += std::string(" (") + kind[int(p.kind)] + (p.elements.size() > 1 ? "s" : "");
      for (size_t i = 0; i < p.elements.size(); ++i) s += (i ? ", " : " ") + std::to_string(p.elements[i]);
      s += ")";
    }
    std::snprintf(buf, sizeof buf, " at (%.17g, %.17g, %.17g)\n", p.where[0], p.where[1], p.where[2]);
    s += buf;
  }
  if (num_problems > static_cast<long long>(problems.size()))
    s += "error: ... and " + std::to_string(num_problems - static_cast<long long>(problems.size())) +
         " more problems\n";
  return s;
}

namespace {

Vec3 bbox_centre(const Mesh& m) {
  auto b = m.bounding_box();
  return {(b[0][0] + b[1][0]) / 2, (b[0][1] + b[1][1]) / 2, (b[0][2] + b[1][2]) / 2};
}

// Sorted vertex triple and the parity of the permutation that sorts it.
std::pair<std::array<Index, 3>, int> sorted3(std::array<Index, 3> f) {
  int parity = 0;
  if (f[0] > f[1]) { std::swap(f[0], f[1]); parity ^= 1; }
  if (f[1] > f[2]) { std::swap(f[1], f[2]); parity ^= 1; }
  if (f[0] > f[1]) { std::swap(f[0], f[1]); parity ^= 1; }
  return {f, parity};
}

// An oriented face on the boundary of one domain, from a tet or a triangle.
struct FaceRec {
  std::array<Index, 3> key;
  int parity;
  int domain;
  Index elem;
  bool operator<(const FaceRec& o) const {
    return std::tie(key, parity, domain, elem) < std::tie(o.key, o.parity, o.domain, o.elem);
  }
  bool same_side(const FaceRec& o) const {
    return key == o.key && parity == o.parity && domain == o.domain;
  }
};

// Signed volume of the cone from c over the oriented triangle abc'.
double cone_volume(const Vec3& c, const Vec3& a, const Vec3& b, const Vec3& d) {
  double u[3] = {a[0] - c[0], a[1] - c[1], a[2] - c[2]};
  double v[3] = {b[0] - c[0], b[1] - c[1], b[2] - c[2]};
  double w[3] = {d[0] - c[0], d[1] - c[1], d[2] - c[2]};
  return (u[0] * (v[1] * w[2] - v[2] * w[1]) - u[1] * (v[0] * w[2] - v[2] * w[0]) +
          u[2] * (v[0] * w[1] - v[1] * w[0])) / 6.0;
}

void balance(Report& r, const Options& opt, const std::map<int, double>& inner,
             const std::map<int, double>& enclosed, const char* measure, const char* by, const Vec3& where) {
  std::map<int, std::pair<double, double>> both;
  for (const auto& [d, v] : inner) both[d].first = v;
  for (const auto& [d, v] : enclosed) both[d].second = v;
  for (const auto& [d, v] : both) {
    double scale = std::max(std::abs(v.first), std::abs(v.second));
    if (std::abs(v.first - v.second) > opt.volume_tolerance * scale) {
      char buf[200];
      std::snprintf(buf, sizeof buf, "%s of domain %d: elements %.17g, enclosed by its %s %.17g", measure, d,
                    v.first, by, v.second);
      r.add({buf, ElementKind::Domain, {Index(d)}, where}, opt.max_problems);
    }
  }
}

}  // namespace

// ------------------------------------------------------------ tet meshes

Report check_tet_mesh(const Mesh& m, const Options& opt) {
  Report r;
  const size_t maxp = opt.max_problems;
  // Outward faces of a positive tet (a,b,c,d).
  static const int kFace[4][3] = {{1, 2, 3}, {0, 3, 2}, {0, 1, 3}, {0, 2, 1}};
  // The tets' faces, grouped by their smallest vertex p and sorted within a
  // group by (other vertices, tet, face): the order of one sort of all faces
  // by (key, tet), without storing them all (issue 8: 24-byte records, 96
  // bytes a tet, were this check's peak): only each face's code (4 bytes),
  // grouped by the counting sort; a group's keys are found again from the
  // tets.
  struct TetFace {
    Index b, c;
    std::uint32_t code;  // tet * 4 + face
    bool operator<(const TetFace& o) const { return std::tie(b, c, code) < std::tie(o.b, o.c, o.code); }
  };
  assert(size_t(m.num_tets()) < (size_t(1) << 30));
  std::map<int, double> tet_volume;
  const Vec3 c0 = bbox_centre(m);
  auto face_of = [&](std::uint32_t code) {
    const Tet& t = m.tet(Index(code >> 2));
    const int* f = kFace[code & 3];
    return sorted3({t.v[f[0]], t.v[f[1]], t.v[f[2]]});
  };
  // Side by side on opt.threads (issue 18): fixed blocks of tets, then of
  // points, each with its own problems and boundary faces, taken in block
  // order; the volumes are summed in tet order afterwards. The report is
  // the same for any thread count.
  const int threads = std::max(1, opt.threads);
  const size_t nt = size_t(m.num_tets());
  constexpr long long kTetBlock = 1 << 15;
  const long long tet_blocks = num_blocks(static_cast<long long>(nt), kTetBlock);
  std::vector<size_t> first(size_t(m.num_points()) + 1, 0);
  std::vector<double> volume(nt);
  std::vector<Report> tet_reports(static_cast<size_t>(tet_blocks));
  parallel_for(tet_blocks, threads, [&](long long blk) {
    Report& br = tet_reports[size_t(blk)];
    for (size_t i = size_t(blk) * kTetBlock, e = std::min(nt, i + size_t(kTetBlock)); i < e; ++i) {
      const Tet& t = m.tet(Index(i));
      const Vec3 &a = m.point(t.v[0]), &b = m.point(t.v[1]), &c = m.point(t.v[2]), &d = m.point(t.v[3]);
      if (const int o = orient3d(a, b, c, d); o <= 0)
        br.add({o < 0 ? "inverted tet" : "flat tet", ElementKind::Tet, {Index(i)}, centroid(m, t.v.data(), 4)},
               maxp);
      // Volume as four cones from c0: the same sums as the surface side, so
      // the balance compares like with like (rounding errors stay small).
      double v = 0;
      for (const auto& f : kFace) v += cone_volume(c0, m.point(t.v[f[0]]), m.point(t.v[f[1]]), m.point(t.v[f[2]]));
      volume[i] = v;
    }
  });
  // The faces counted and grouped by their smallest vertex: each task for
  // its own range of points, over all tets (no atomics, the same order).
  const size_t np = size_t(m.num_points());
  const long long ranges = threads;
  auto range_of = [&](long long k) { return std::pair<Index, Index>(Index(np * size_t(k) / size_t(ranges)),
                                                                     Index(np * size_t(k + 1) / size_t(ranges))); };
  parallel_for(ranges, threads, [&](long long k) {
    const auto [lo, hi] = range_of(k);
    for (size_t i = 0; i < nt; ++i) {
      const Tet& t = m.tet(Index(i));
      for (const auto& f : kFace)
        if (const Index p = std::min({t.v[f[0]], t.v[f[1]], t.v[f[2]]}); p >= lo && p < hi) ++first[size_t(p) + 1];
    }
  });
  for (const Report& br : tet_reports) r.merge(br, maxp);
  {
    double* sum = nullptr;
    int at_domain = 0;
    for (size_t i = 0; i < nt; ++i) {
      const int d = m.tet(Index(i)).domain;
      if (!sum || d != at_domain) sum = &tet_volume[d], at_domain = d;
      *sum += volume[i];
    }
  }
  std::vector<double>().swap(volume);
  for (size_t p = 1; p < first.size(); ++p) first[p] += first[p - 1];
  // code of each face, grouped by its smallest vertex (increasing code).
  std::vector<std::uint32_t> at_min(first.back());
  {
    std::vector<size_t> at(first.begin(), first.end() - 1);
    parallel_for(ranges, threads, [&](long long k) {
      const auto [lo, hi] = range_of(k);
      for (size_t i = 0; i < nt; ++i) {
        const Tet& t = m.tet(Index(i));
        for (std::uint32_t f = 0; f < 4; ++f)
          if (const Index p = std::min({t.v[kFace[f][0]], t.v[kFace[f][1]], t.v[kFace[f][2]]}); p >= lo && p < hi)
            at_min[at[size_t(p)]++] = std::uint32_t(i) << 2 | f;
      }
    });
  }
  // Sheets (surface tlos) inside a domain: triangles with the same domain on
  // both sides. There the two tets of that domain are checked against the
  // triangle's two sides (exactly one tet on each: the tets conform to it).
  std::vector<std::array<Index, 3>> sheet;
  for (Index i = 0; i < m.num_triangles(); ++i) {
    const Triangle& t = m.triangle(i);
    if (t.face < 0) continue;
    const FaceDescriptor& fd = m.face_descriptor(t.face);
    if (fd.domain_in > 0 && fd.domain_in == fd.domain_out) sheet.push_back(sorted3(t.v).first);
  }
  std::sort(sheet.begin(), sheet.end());
  auto on_sheet = [&](const std::array<Index, 3>& key) {
    return !sheet.empty() && std::binary_search(sheet.begin(), sheet.end(), key);
  };
  constexpr long long kPointBlock = 1 << 13;
  const long long point_blocks = num_blocks(static_cast<long long>(np), kPointBlock);
  std::vector<Report> group_reports(static_cast<size_t>(point_blocks));
  std::vector<std::vector<FaceRec>> boundary(static_cast<size_t>(point_blocks));  // faces on a domain boundary
  parallel_for(point_blocks, threads, [&](long long blk) {
    Report& br = group_reports[size_t(blk)];
    std::vector<FaceRec>& from_tets = boundary[size_t(blk)];
    std::vector<TetFace> faces;  // one group's
    for (size_t p = size_t(blk) * kPointBlock, pe = std::min(np, p + size_t(kPointBlock)); p < pe; ++p) {
      faces.clear();
      for (size_t k = first[p]; k < first[p + 1]; ++k) {
        const auto key = face_of(at_min[k]).first;
        faces.push_back({key[1], key[2], at_min[k]});
      }
      std::sort(faces.begin(), faces.end());
      for (size_t i = 0; i < faces.size();) {
        size_t j = i;
        while (j < faces.size() && faces[j].b == faces[i].b && faces[j].c == faces[i].c) ++j;
        const size_t n = j - i;
        const std::array<Index, 3> key = {Index(p), faces[i].b, faces[i].c};
        auto rec = [&](size_t k) {
          const std::uint32_t code = faces[k].code;
          return FaceRec{key, face_of(code).second, m.tet(Index(code >> 2)).domain, Index(code >> 2)};
        };
        auto tets = [&] {
          std::vector<Index> t;
          for (size_t k = i; k < j; ++k) t.push_back(Index(faces[k].code >> 2));
          return t;
        };
        if (n > 2) {
          br.add({"face shared by " + std::to_string(n) + " tets", ElementKind::Tet, tets(),
                  centroid(m, key.data(), 3)},
                 maxp);
        } else if (n == 2 && rec(i).parity == rec(i + 1).parity) {
          br.add({"two tets on the same side of a face (overlap)", ElementKind::Tet, tets(),
                  centroid(m, key.data(), 3)},
                 maxp);
        } else if (n == 2 && rec(i).domain == rec(i + 1).domain && !on_sheet(key)) {
          // interior face
        } else {
          for (size_t k = i; k < j; ++k) from_tets.push_back(rec(k));
        }
        i = j;
      }
    }
  });
  std::vector<FaceRec> from_tets;
  for (size_t b = 0; b < boundary.size(); ++b) {
    r.merge(group_reports[b], maxp);
    from_tets.insert(from_tets.end(), boundary[b].begin(), boundary[b].end());
  }
  std::vector<std::uint32_t>().swap(at_min);
  // The surface mesh's view of the same boundary (normals from domain_in
  // to domain_out: outward for domain_in, inward for domain_out).
  std::vector<FaceRec> from_surface;
  std::map<int, double> enclosed;
  for (Index i = 0; i < m.num_triangles(); ++i) {
    const Triangle& t = m.triangle(i);
    if (t.face < 0) continue;
    const FaceDescriptor& fd = m.face_descriptor(t.face);
    auto [key, par] = sorted3(t.v);
    double v = cone_volume(c0, m.point(t.v[0]), m.point(t.v[1]), m.point(t.v[2]));
    if (fd.domain_in > 0) {
      from_surface.push_back({key, par, fd.domain_in, i});
      enclosed[fd.domain_in] += v;
    }
    if (fd.domain_out > 0) {
      from_surface.push_back({key, par ^ 1, fd.domain_out, i});
      enclosed[fd.domain_out] -= v;
    }
  }
  std::sort(from_tets.begin(), from_tets.end());
  std::sort(from_surface.begin(), from_surface.end());
  size_t a = 0, b = 0;
  while (a < from_tets.size() || b < from_surface.size()) {
    if (a < from_tets.size() && b < from_surface.size() && from_tets[a].same_side(from_surface[b])) {
      ++a;
      ++b;
    } else if (b == from_surface.size() || (a < from_tets.size() && from_tets[a] < from_surface[b])) {
      const FaceRec& f = from_tets[a++];
      r.add({"boundary face of a tet of domain " + std::to_string(f.domain) + " is not in the surface mesh",
             ElementKind::Tet, {f.elem}, centroid(m, f.key.data(), 3)},
            maxp);
    } else {
      const FaceRec& f = from_surface[b++];
      r.add({"surface triangle has no tet of domain " + std::to_string(f.domain) + " behind it",
             ElementKind::Triangle, {f.elem}, centroid(m, f.key.data(), 3)},
            maxp);
    }
  }
  balance(r, opt, tet_volume, enclosed, "volume", "surface", c0);
  return r;
}

// ------------------------------------------------------------- 2D meshes

Report check_plane_mesh(const Mesh& m, const Options& opt) {
  Report r;
  const size_t maxp = opt.max_problems;
  // Directed edge a->b with the domain on its left.
  struct EdgeRec {
    Index lo, hi;
    int dir;  // 0: lo->hi
    int domain;
    Index elem;
    auto tie() const { return std::tie(lo, hi, dir, domain, elem); }
  };
  const Vec3 c0 = bbox_centre(m);
  auto cross2 = [&c0](const Vec3& a, const Vec3& b) {
    return ((a[0] - c0[0]) * (b[1] - c0[1]) - (a[1] - c0[1]) * (b[0] - c0[0])) / 2;
  };
  std::vector<EdgeRec> edges;
  std::map<int, double> area, enclosed;
  for (Index i = 0; i < m.num_triangles(); ++i) {
    const Triangle& t = m.triangle(i);
    const Vec3 &a = m.point(t.v[0]), &b = m.point(t.v[1]), &c = m.point(t.v[2]);
    int o = orient2d(a, b, c);
    if (o <= 0)
      r.add({o < 0 ? "clockwise triangle" : "flat triangle", ElementKind::Triangle, {i}, centroid(m, t.v.data(), 3)},
            maxp);
    for (int k = 0; k < 3; ++k) {
      Index u = t.v[size_t(k)], w = t.v[size_t((k + 1) % 3)];
      edges.push_back({std::min(u, w), std::max(u, w), u < w ? 0 : 1, t.domain, i});
      area[t.domain] += cross2(m.point(u), m.point(w));
    }
  }
  std::sort(edges.begin(), edges.end(), [](const EdgeRec& x, const EdgeRec& y) {
    return std::tie(x.lo, x.hi, x.elem) < std::tie(y.lo, y.hi, y.elem);
  });
  std::vector<EdgeRec> from_tris;
  for (size_t i = 0; i < edges.size();) {
    size_t j = i;
    while (j < edges.size() && edges[j].lo == edges[i].lo && edges[j].hi == edges[i].hi) ++j;
    std::vector<Index> tris;
    for (size_t k = i; k < j; ++k) tris.push_back(edges[k].elem);
    Index ev[2] = {edges[i].lo, edges[i].hi};
    Vec3 where = centroid(m, ev, 2);
    if (j - i > 2)
      r.add({"edge shared by " + std::to_string(j - i) + " triangles", ElementKind::Triangle, tris, where}, maxp);
    else if (j - i == 2 && edges[i].dir == edges[i + 1].dir)
      r.add({"two triangles on the same side of an edge (overlap)", ElementKind::Triangle, tris, where}, maxp);
    else if (j - i == 2 && edges[i].domain == edges[i + 1].domain) {
      // interior edge
    } else
      for (size_t k = i; k < j; ++k) from_tris.push_back(edges[k]);
    i = j;
  }
  std::vector<EdgeRec> from_segs;
  for (Index i = 0; i < m.num_segments(); ++i) {
    const Segment& s = m.segment(i);
    Index u = s.v[0], w = s.v[1];
    double c = cross2(m.point(u), m.point(w));
    if (s.left > 0) {
      from_segs.push_back({std::min(u, w), std::max(u, w), u < w ? 0 : 1, s.left, i});
      enclosed[s.left] += c;
    }
    if (s.right > 0) {
      from_segs.push_back({std::min(u, w), std::max(u, w), u < w ? 1 : 0, s.right, i});
      enclosed[s.right] -= c;
    }
  }
  auto less = [](const EdgeRec& x, const EdgeRec& y) { return x.tie() < y.tie(); };
  auto same = [](const EdgeRec& x, const EdgeRec& y) {
    return x.lo == y.lo && x.hi == y.hi && x.dir == y.dir && x.domain == y.domain;
  };
  std::sort(from_tris.begin(), from_tris.end(), less);
  std::sort(from_segs.begin(), from_segs.end(), less);
  size_t a = 0, b = 0;
  while (a < from_tris.size() || b < from_segs.size()) {
    if (a < from_tris.size() && b < from_segs.size() && same(from_tris[a], from_segs[b])) {
      ++a;
      ++b;
    } else if (b == from_segs.size() || (a < from_tris.size() && less(from_tris[a], from_segs[b]))) {
      const EdgeRec& e = from_tris[a++];
      Index ev[2] = {e.lo, e.hi};
      r.add({"boundary edge of a triangle of domain " + std::to_string(e.domain) + " is not a segment",
             ElementKind::Triangle, {e.elem}, centroid(m, ev, 2)},
            maxp);
    } else {
      const EdgeRec& e = from_segs[b++];
      Index ev[2] = {e.lo, e.hi};
      r.add({"segment has no triangle of domain " + std::to_string(e.domain) + " beside it",
             ElementKind::Segment, {e.elem}, centroid(m, ev, 2)},
            maxp);
    }
  }
  balance(r, opt, area, enclosed, "area", "segments", c0);
  return r;
}

namespace {

// A mixed mesh is checked as its split (mesh/prism_split.h): a prism is
// valid when its three tets are positive, it conforms to its neighbours
// when the split tets do (a quad shared with tets must be cut as the rule
// cuts it, else the mesh does not conform), and the boundary is the split
// quads' triangles. The quads must be planar too (their two triangles'
// normals agree), since a reader may take them as bilinear.
Report check_mixed(const Mesh& m, const Options& opt, bool volume) {
  const Mesh s = split_mixed(m);
  Report r = volume ? check_tet_mesh(s, opt) : check_surface_mesh_triangles(s, opt);
  for (Problem& p : r.problems) p.what += " (prisms and quads checked as their split into tets and triangles)";
  for (Index i = 0; i < m.num_quads() && !volume; ++i) {
    const Quad& q = m.quad(i);
    const Vec3 &a = m.point(q.v[0]), &b = m.point(q.v[1]), &c = m.point(q.v[2]), &d = m.point(q.v[3]);
    double l = 0;
    for (int k = 0; k < 4; ++k) {
      const Vec3 &x = m.point(q.v[size_t(k)]), &y = m.point(q.v[size_t((k + 1) % 4)]);
      l = std::max(l, std::hypot(x[0] - y[0], x[1] - y[1], x[2] - y[2]));
    }
    // det[b-a, c-a, d-a] is 6 times the volume of the tet of the corners.
    const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]}, v[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]},
                 w[3] = {d[0] - a[0], d[1] - a[1], d[2] - a[2]};
    const double det = u[0] * (v[1] * w[2] - v[2] * w[1]) - u[1] * (v[0] * w[2] - v[2] * w[0]) +
                       u[2] * (v[0] * w[1] - v[1] * w[0]);
    if (!(std::abs(det) <= 1e-9 * l * l * l) || q.v[0] == q.v[2] || q.v[1] == q.v[3])
      r.add({"quad not planar", ElementKind::Triangle, {i}, centroid(m, q.v.data(), 4)}, opt.max_problems);
  }
  r.ok = r.num_problems == 0;
  return r;
}

}  // namespace

Report check_volume_mesh(const Mesh& m, const Options& opt) {
  if (m.num_prisms() > 0 || m.num_quads() > 0) return check_mixed(m, opt, true);
  return check_tet_mesh(m, opt);
}

Report check_surface_mesh(const Mesh& m, const Options& opt) {
  if (m.num_quads() > 0) return check_mixed(m, opt, false);
  return check_surface_mesh_triangles(m, opt);
}

Report check_mesh(const Mesh& m, const Options& opt) {
  if (m.dim() == 2) return check_plane_mesh(m, opt);
  Report r = check_surface_mesh(m, opt);
  if (m.num_tets() > 0 || m.num_prisms() > 0) r.merge(check_volume_mesh(m, opt), opt.max_problems);
  return r;
}

}  // namespace mg::check
