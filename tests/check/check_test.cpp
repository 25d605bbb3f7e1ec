#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <cstdint>

#include "check/mesh_check.h"
#include "check/orientation.h"
#include "check/quality.h"
#include "check/triangle_intersection.h"
#include "geom/intersect.h"
#include "mesh/mesh_samples.h"

using namespace mg;
using check::Report;

namespace {

bool has(const Report& r, const std::string& what) {
  for (const auto& p : r.problems)
    if (p.what.find(what) != std::string::npos) return true;
  return false;
}

const check::Problem* find(const Report& r, const std::string& what) {
  for (const auto& p : r.problems)
    if (p.what.find(what) != std::string::npos) return &p;
  return nullptr;
}

// Two tets of domain 1 meeting only in a vertex (origin) or only along an
// edge, with their boundary triangles: a non-manifold domain boundary, a
// union of two manifold pieces meeting at a point or an edge (issue 19).
Mesh two_tets(bool share_edge) {
  Mesh m(3);
  m.add_point({0, 0, 0});
  m.add_point({1, 0, 0});
  m.add_point({0, 1, 0});
  m.add_point({0, 0, 1});
  if (share_edge) {
    // Second tet on the other side of the z axis edge (0 -> 3).
    m.add_point({-1, 0, 0});
    m.add_point({0, -1, 0});
    m.add_tet({{0, 1, 2, 3}, 1});
    m.add_tet({{0, 4, 5, 3}, 1});
  } else {
    m.add_point({-1, 0, 0});
    m.add_point({0, -1, 0});
    m.add_point({0, 0, -1});
    m.add_tet({{0, 1, 2, 3}, 1});
    m.add_tet({{0, 5, 4, 6}, 1});
  }
  samples::add_boundary_triangles(m, [](const Vec3&, const Vec3&) { return 1; });
  return m;
}

// The first tet of two_tets, (0, 1, 2, 3), and a second one (0, p, q, r)
// (indices; points `extra` are appended from 4), made positive, with the
// boundary triangles of each tet on its own (they do not cancel where the
// tets overlap or touch).
Mesh tet_and(const std::vector<Vec3>& extra, std::array<Index, 3> pqr) {
  Mesh first(3), second(3);
  for (const Vec3& x : {Vec3{0, 0, 0}, Vec3{1, 0, 0}, Vec3{0, 1, 0}, Vec3{0, 0, 1}}) {
    first.add_point(x);
    second.add_point(x);
  }
  for (const Vec3& x : extra) {
    first.add_point(x);
    second.add_point(x);
  }
  std::array<Index, 4> t{0, pqr[0], pqr[1], pqr[2]};
  if (check::orient3d(first.point(t[0]), first.point(t[1]), first.point(t[2]), first.point(t[3])) < 0)
    std::swap(t[2], t[3]);
  first.add_tet({{0, 1, 2, 3}, 1});
  second.add_tet({t, 1});
  samples::add_boundary_triangles(first, [](const Vec3&, const Vec3&) { return 1; });
  samples::add_boundary_triangles(second, [](const Vec3&, const Vec3&) { return 1; });
  for (const Triangle& tr : second.triangles()) first.add_triangle(tr);
  first.add_tet({t, 1});
  return first;
}

bool uses(const Triangle& t, Index v) { return t.v[0] == v || t.v[1] == v || t.v[2] == v; }

}  // namespace

TEST(Check, GoodMeshesPass) {
  for (const Mesh& m : {samples::cube5(), samples::cube6(), samples::two_domain_block(), samples::regular_tet(),
                        samples::unit_square(4), samples::two_domain_rectangle(3)}) {
    Report r = check::check_mesh(m);
    EXPECT_TRUE(r.ok) << r.to_string();
    EXPECT_EQ(r.num_problems, 0);
  }
}

TEST(Check, InvertedTet) {
  Mesh m = samples::cube6();
  std::swap(m.tet(2).v[0], m.tet(2).v[1]);
  Report r = check::check_volume_mesh(m);
  ASSERT_FALSE(r.ok);
  const check::Problem* p = find(r, "inverted tet");
  ASSERT_NE(p, nullptr) << r.to_string();
  EXPECT_EQ(p->elements, std::vector<Index>{2});
  EXPECT_NE(r.to_string().find("error: inverted tet (tet 2) at ("), std::string::npos) << r.to_string();
}

TEST(Check, FlatTet) {
  Mesh m = samples::cube6();
  Index p = m.add_point({0.5, 0.5, 0});
  m.add_tet({{0, 1, 3, p}, 1});
  Report r = check::check_volume_mesh(m);
  EXPECT_TRUE(has(r, "flat tet")) << r.to_string();
}

TEST(Check, DuplicatedTetIsAnOverlap) {
  Mesh m = samples::cube5();
  m.add_tet(m.tet(0));  // the central tet twice
  Report r = check::check_volume_mesh(m);
  ASSERT_FALSE(r.ok);
  EXPECT_TRUE(has(r, "face shared by 3 tets")) << r.to_string();
  EXPECT_TRUE(has(r, "volume of domain 1")) << r.to_string();
}

TEST(Check, OverlapOnTheSameSideOfAFace) {
  // A corner tet of cube5 duplicated: its cube-boundary faces now have two
  // tets on the same side.
  Mesh m = samples::cube5();
  m.add_tet(m.tet(1));
  Report r = check::check_volume_mesh(m);
  EXPECT_TRUE(has(r, "same side of a face")) << r.to_string();
}

TEST(Check, MissingTetIsAHole) {
  Mesh m = samples::cube6();
  m.remove_tet(3);
  Report r = check::check_volume_mesh(m);
  ASSERT_FALSE(r.ok);
  EXPECT_TRUE(has(r, "is not in the surface mesh")) << r.to_string();
  EXPECT_TRUE(has(r, "has no tet of domain 1 behind it")) << r.to_string();
  EXPECT_TRUE(has(r, "volume of domain 1")) << r.to_string();
}

TEST(Check, FaceSharedByThreeTets) {
  Mesh m = samples::cube6();
  // An interior face of cube6 (tets 0 and 1 share the triangle 0, 1, 7) and
  // a third tet on it, reaching outside the cube.
  Index p = m.add_point({1.5, -0.5, 0.5});
  m.add_tet({{0, 1, 7, p}, 1});
  if (check::orient3d(m.point(0), m.point(1), m.point(7), m.point(p)) < 0) std::swap(m.tet(6).v[0], m.tet(6).v[1]);
  Report r = check::check_volume_mesh(m);
  const check::Problem* q = find(r, "face shared by 3 tets");
  ASSERT_NE(q, nullptr) << r.to_string();
  EXPECT_EQ(q->elements.size(), 3u);
}

TEST(Check, WrongDomainOnSurface) {
  Mesh m = samples::two_domain_block();
  // Claim that the interface is on the other way round.
  for (Index f = 0; f < m.num_face_descriptors(); ++f)
    if (m.face_descriptor(f).surface == 7) std::swap(m.face_descriptor(f).domain_in, m.face_descriptor(f).domain_out);
  Report r = check::check_volume_mesh(m);
  EXPECT_FALSE(r.ok);
  EXPECT_TRUE(has(r, "not in the surface mesh")) << r.to_string();
}

// Solids touching along an edge or at a point: the boundary is a union of
// manifold pieces meeting there, the tets a valid mesh (issue 19).
TEST(Check, PiecesMeetingAtAnEdgeOrAPointPass) {
  for (bool edge : {false, true}) {
    const Mesh m = two_tets(edge);
    ASSERT_EQ(m.num_triangles(), 8);
    Report r = check::check_mesh(m);
    EXPECT_TRUE(r.ok) << (edge ? "edge: " : "point: ") << r.to_string();
  }
}

// Real defects at an edge or a vertex shared by more than one fan are still
// found.
TEST(Check, NonManifoldSurfaces) {
  // A second tet over the wedge 45..135 degrees about the z axis edge 0-3:
  // the orientations around the edge do not alternate (the pieces overlap).
  Report o = check::check_surface_mesh(tet_and({{1, 1, 0}, {-1, 1, 0}}, {4, 5, 3}));
  EXPECT_TRUE(has(o, "non-manifold edge shared by 4 triangles")) << o.to_string();
  // A second tet over 90..180 degrees whose face at 90 degrees lies on the
  // first one's (two triangles at one angle about the edge).
  Report c = check::check_surface_mesh(tet_and({{0, 2, 0}, {-1, 0, 0}}, {4, 5, 3}));
  EXPECT_TRUE(has(c, "non-manifold edge shared by 4 triangles")) << c.to_string();
  // Three triangles at the edge 0-3: one of the second tet's removed.
  Mesh f = two_tets(true);
  for (Index i = 0; i < f.num_triangles(); ++i)
    if (uses(f.triangle(i), 0) && uses(f.triangle(i), 3) && uses(f.triangle(i), 4)) {
      f.remove_triangle(i);
      break;
    }
  ASSERT_EQ(f.num_triangles(), 7);
  Report fr = check::check_surface_mesh(f);
  EXPECT_TRUE(has(fr, "non-manifold edge shared by 3 triangles")) << fr.to_string();
  // The second tet's boundary (the triangles at points 4 or 5) flipped.
  Mesh in = two_tets(true);
  for (Index i = 0; i < in.num_triangles(); ++i)
    if (uses(in.triangle(i), 4) || uses(in.triangle(i), 5)) std::swap(in.triangle(i).v[0], in.triangle(i).v[1]);
  Report ir = check::check_surface_mesh(in);
  EXPECT_TRUE(has(ir, "non-manifold edge shared by 4 triangles")) << ir.to_string();
  // Two tets at one vertex whose fans cross.
  Report x = check::check_surface_mesh(tet_and({{1, 0.3, -0.5}, {0.3, 1, -0.5}, {0.3, 0.3, 1}}, {4, 5, 6}));
  EXPECT_TRUE(has(x, "surface triangles intersect")) << x.to_string();
}

TEST(Check, OpenAndMisorientedSurfaces) {
  Mesh m = samples::cube6();
  m.remove_triangle(5);
  Report r = check::check_surface_mesh(m);
  EXPECT_TRUE(has(r, "open edge")) << r.to_string();
  Mesh f = samples::cube6();
  std::swap(f.triangle(4).v[0], f.triangle(4).v[1]);
  Report rf = check::check_surface_mesh(f);
  EXPECT_TRUE(has(rf, "inconsistently oriented")) << rf.to_string();
  Mesh inv = samples::cube6();
  for (Index i = 0; i < inv.num_triangles(); ++i) std::swap(inv.triangle(i).v[0], inv.triangle(i).v[1]);
  Report ri = check::check_surface_mesh(inv);
  EXPECT_TRUE(has(ri, "oriented inward")) << ri.to_string();
}

TEST(Check, IntersectingSurfaceTriangles) {
  // Two cubes' surfaces, the second shifted into the first.
  Mesh m = samples::cube5();
  Mesh b = samples::cube6();
  Index base = m.num_points();
  for (const Vec3& p : b.points()) m.add_point({p[0] + 0.3, p[1] + 0.4, p[2] + 0.2});
  Index fd = m.add_face_descriptor({10, 10, 2, 0});
  for (const Triangle& t : b.triangles()) m.add_triangle({{t.v[0] + base, t.v[1] + base, t.v[2] + base}, fd, 0});
  Report r = check::check_surface_mesh(m);
  EXPECT_TRUE(has(r, "surface triangles intersect")) << r.to_string();
  // Moved apart they are fine.
  for (Index i = base; i < m.num_points(); ++i) m.point(i)[0] += 5;
  EXPECT_TRUE(check::check_surface_mesh(m).ok) << check::check_surface_mesh(m).to_string();
}

// Crossing triangles of two faces whose normals are near colinear (the
// chords of two faces touching with colinear normals, a 0-degree cusp) are
// named as such; crossing at a wide angle they are not.
TEST(Check, CrossingChordsOfTouchingFacesAreNamedACusp) {
  for (double tilt : {0.05, 1.0}) {
    Mesh m(3);
    for (const Vec3& p : {Vec3{0, 0, 0}, Vec3{1, 0, 0}, Vec3{0, 1, 0}, Vec3{0.1, 0.1, -tilt * 0.5},
                          Vec3{1.1, 0.1, tilt * 0.5}, Vec3{0.1, 1.1, -tilt * 0.5}})
      m.add_point(p);
    const Index f0 = m.add_face_descriptor({1, 1, 1, 0}), f1 = m.add_face_descriptor({2, 2, 1, 0});
    m.add_triangle({{0, 1, 2}, f0, 0});
    m.add_triangle({{3, 4, 5}, f1, 0});
    Report r = check::check_surface_mesh(m);
    ASSERT_TRUE(has(r, "surface triangles intersect")) << r.to_string();
    EXPECT_EQ(has(r, "where faces 0 and 1 touch with normals"), tilt < 0.1) << r.to_string();
  }
}

TEST(Check, TriangleIntersectionCases) {
  Mesh m(3);
  for (Vec3 p : {Vec3{0, 0, 0}, Vec3{1, 0, 0}, Vec3{0, 1, 0},      // 0-2: base triangle in z=0
                 Vec3{0.2, 0.2, -1}, Vec3{0.2, 0.2, 1},             // 3,4: pierce the base
                 Vec3{1, 1, 0}, Vec3{0.5, 0.5, 1},                  // 5,6
                 Vec3{0.2, 0.2, 0}, Vec3{-1, -1, 0}})               // 7,8: coplanar
    m.add_point(p);
  using T = std::array<Index, 3>;
  EXPECT_TRUE(check::triangles_intersect(m, T{0, 1, 2}, T{3, 4, 5}));   // piercing
  EXPECT_FALSE(check::triangles_intersect(m, T{0, 1, 2}, T{1, 5, 6}));  // share vertex 1 only
  EXPECT_FALSE(check::triangles_intersect(m, T{0, 1, 2}, T{2, 1, 5}));  // shared edge, coplanar, other side
  EXPECT_TRUE(check::triangles_intersect(m, T{0, 1, 2}, T{1, 2, 7}));   // shared edge, folded over
  EXPECT_FALSE(check::triangles_intersect(m, T{0, 1, 2}, T{1, 2, 6}));  // shared edge, not coplanar
  EXPECT_TRUE(check::triangles_intersect(m, T{0, 1, 2}, T{0, 7, 6}));   // shared vertex, 7 inside
  EXPECT_TRUE(check::triangles_intersect(m, T{0, 1, 2}, T{8, 5, 6}));   // edge 8-5 lies in the base plane and crosses the base
  EXPECT_TRUE(check::triangles_intersect(m, T{0, 1, 2}, T{0, 1, 2}));   // duplicate
  EXPECT_FALSE(check::segment_meets_triangle(m.point(3), {0.2, 0.2, -0.5}, m.point(0), m.point(1), m.point(2)));
  EXPECT_TRUE(check::segment_meets_triangle(m.point(3), m.point(7), m.point(0), m.point(1), m.point(2)));
}

TEST(Check, PlaneMeshDefects) {
  Mesh cw = samples::unit_square(2);
  std::swap(cw.triangle(1).v[0], cw.triangle(1).v[1]);
  Report r = check::check_plane_mesh(cw);
  const check::Problem* p = find(r, "clockwise triangle");
  ASSERT_NE(p, nullptr) << r.to_string();
  EXPECT_EQ(p->elements, std::vector<Index>{1});

  Mesh hole = samples::unit_square(2);
  hole.remove_triangle(3);
  Report rh = check::check_plane_mesh(hole);
  EXPECT_TRUE(has(rh, "is not a segment")) << rh.to_string();
  EXPECT_TRUE(has(rh, "area of domain 1")) << rh.to_string();

  Mesh dup = samples::unit_square(2);
  dup.add_triangle(dup.triangle(0));
  Report rd = check::check_plane_mesh(dup);
  EXPECT_TRUE(has(rd, "same side of an edge")) << rd.to_string();

  Mesh seg = samples::two_domain_rectangle(2);
  std::swap(seg.segment(seg.num_segments() - 1).left, seg.segment(seg.num_segments() - 1).right);
  Report rs = check::check_plane_mesh(seg);
  EXPECT_TRUE(has(rs, "segment has no triangle of domain")) << rs.to_string();
}

TEST(Quality, RegularTet) {
  check::TetQuality q = check::tet_mesh_quality(samples::regular_tet());
  const double ideal = std::acos(1.0 / 3.0) * 180 / M_PI;
  EXPECT_EQ(q.tets, 1);
  EXPECT_NEAR(q.min_dihedral, ideal, 1e-10);
  EXPECT_NEAR(q.max_dihedral, ideal, 1e-10);
  EXPECT_NEAR(q.radius_ratio_min, 1.0, 1e-12);
  EXPECT_NEAR(q.radius_ratio_mean, 1.0, 1e-12);
  EXPECT_NEAR(q.volume, 1 / (6 * std::sqrt(2.0)), 1e-15);
  EXPECT_EQ(q.pct_min_dihedral_below_20, 0);
  EXPECT_EQ(q.min_dihedral_hist.count[9], 1);
}

TEST(Quality, KuhnTets) {
  // cube6 is six copies of the Kuhn simplex: dihedral angles 45, 45, 60,
  // 90, 90, 90; r_in = (1/2)/(1+sqrt 2), R = sqrt(3)/2.
  check::TetQuality q = check::tet_mesh_quality(samples::cube6());
  EXPECT_EQ(q.tets, 6);
  EXPECT_NEAR(q.min_dihedral, 45, 1e-10);
  EXPECT_NEAR(q.max_dihedral, 90, 1e-10);
  EXPECT_NEAR(q.radius_ratio_mean, std::sqrt(3.0) / (1 + std::sqrt(2.0)), 1e-12);
  EXPECT_NEAR(q.volume, 1.0, 1e-15);
  // 45 degrees in bins of 7.05: bin 6 = [42.3, 49.4).
  EXPECT_EQ(q.min_dihedral_hist.count[6], 6);
  EXPECT_NE(check::to_string(q).find("radius ratio"), std::string::npos);
}

TEST(Quality, Triangles) {
  // unit_square: right isosceles triangles, angles 45/45/90,
  // quality 4 sqrt3 (h^2/2) / (4 h^2) = sqrt(3)/2.
  check::TriangleQuality q = check::triangle_mesh_quality(samples::unit_square(3));
  EXPECT_EQ(q.triangles, 18);
  EXPECT_NEAR(q.min_angle, 45, 1e-10);
  EXPECT_NEAR(q.max_angle, 90, 1e-10);
  EXPECT_NEAR(q.quality_min, std::sqrt(3.0) / 2, 1e-12);
  EXPECT_NEAR(q.area, 1.0, 1e-14);
  EXPECT_EQ(q.min_angle_hist.count[7], 18);  // [42, 48)
}

TEST(Quality, Json) {
  std::string j = check::to_json(check::tet_mesh_quality(samples::cube6()));
  EXPECT_EQ(j.rfind("{\"tets\": 6, \"volume\": ", 0), 0u) << j;
  EXPECT_NEAR(std::stod(j.substr(j.find("\"volume\": ") + 10)), 1.0, 1e-15) << j;
  EXPECT_NE(j.find("\"min_dihedral\": 45"), std::string::npos) << j;
  EXPECT_NE(j.find("\"count\": [0, 0, 0, 0, 0, 0, 6, 0, 0, 0]"), std::string::npos) << j;
  std::string e = check::to_json(check::tet_mesh_quality(Mesh(3)));
  EXPECT_NE(e.find("\"min_dihedral\": 0"), std::string::npos) << e;
  std::string t = check::to_json(check::triangle_mesh_quality(samples::unit_square(2)));
  EXPECT_NE(t.find("\"triangles\": 8"), std::string::npos) << t;
}

TEST(Check, TriangleIntersectionAgreesWithGeom) {
  // Two independent implementations (check/ by segment-triangle reduction,
  // geom/ by separating axes) on small integer grids, where coplanar,
  // touching and shared-vertex cases are frequent.
  Mesh m(3);
  for (int z = 0; z < 3; ++z)
    for (int y = 0; y < 3; ++y)
      for (int x = 0; x < 3; ++x) m.add_point({double(x), double(y), double(z)});
  std::uint64_t state = 12345;
  auto rnd = [&state](int n) {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return Index((state >> 33) % std::uint64_t(n));
  };
  auto flat = [&m](const std::array<Index, 3>& t) {
    for (int axis = 0; axis < 3; ++axis)
      if (check::orient2d_projected(m.point(t[0]), m.point(t[1]), m.point(t[2]), axis) != 0) return false;
    return true;
  };
  int tested = 0, hits = 0;
  for (int iter = 0; iter < 20000; ++iter) {
    std::array<Index, 3> t{rnd(27), rnd(27), rnd(27)}, s{rnd(27), rnd(27), rnd(27)};
    if (flat(t) || flat(s)) continue;
    const double* pt[3] = {m.point(t[0]).data(), m.point(t[1]).data(), m.point(t[2]).data()};
    const double* ps[3] = {m.point(s[0]).data(), m.point(s[1]).data(), m.point(s[2]).data()};
    const long it[3] = {t[0], t[1], t[2]}, is[3] = {s[0], s[1], s[2]};
    bool mine = check::triangles_intersect(m, t, s);
    ASSERT_EQ(mine, geom::triangles_intersect(pt, ps, it, is))
        << "t = " << t[0] << " " << t[1] << " " << t[2] << ", s = " << s[0] << " " << s[1] << " " << s[2];
    ++tested;
    hits += mine;
  }
  EXPECT_GT(tested, 10000);
  EXPECT_GT(hits, 1000);
  EXPECT_LT(hits, tested);
}

// A sheet (a surface tlo inside a domain, csg::SheetObject): a triangle
// with the same domain on both sides, on a face between two tets of that
// domain. Valid when each side has its tet and its open edges are edge
// segments; the checks say which part is missing otherwise.
namespace {
struct SheetCube {
  Mesh m{3};
  std::array<Index, 3> face{};
};
SheetCube sheet_cube() {
  SheetCube s{samples::cube6(), {}};
  static const int kFace[4][3] = {{1, 2, 3}, {0, 3, 2}, {0, 1, 3}, {0, 2, 1}};
  std::map<std::array<Index, 3>, std::pair<int, std::array<Index, 3>>> uses;
  for (const Tet& t : s.m.tets())
    for (const auto& f : kFace) {
      std::array<Index, 3> v = {t.v[f[0]], t.v[f[1]], t.v[f[2]]}, k = v;
      std::sort(k.begin(), k.end());
      auto& u = uses[k];
      ++u.first;
      u.second = v;
    }
  for (const auto& [k, u] : uses)
    if (u.first == 2) {
      s.face = u.second;
      break;
    }
  const Index fd = s.m.add_face_descriptor(FaceDescriptor(6, 9, 1, 1));
  Triangle tr;
  tr.v = s.face;
  tr.face = fd;
  s.m.add_triangle(tr);
  for (int k = 0; k < 3; ++k) {
    Segment seg;
    seg.v = {s.face[k], s.face[(k + 1) % 3]};
    seg.index = 100 + k;
    seg.left = seg.right = fd;
    s.m.add_segment(seg);
  }
  return s;
}
}  // namespace

TEST(Check, SheetInsideADomainIsValid) {
  const SheetCube s = sheet_cube();
  ASSERT_NE(s.face[0], s.face[1]);
  const Report r = check::check_mesh(s.m);
  EXPECT_TRUE(r.ok) << r.to_string();
}

TEST(Check, SheetWithoutATetOnOneSide) {
  SheetCube s = sheet_cube();
  // The tet on one side goes: its side of the sheet has no tet.
  for (Index i = 0; i < s.m.num_tets(); ++i) {
    const Tet& t = s.m.tet(i);
    int shared = 0;
    for (Index v : t.v) shared += v == s.face[0] || v == s.face[1] || v == s.face[2];
    if (shared == 3) {
      s.m.remove_tet(i);
      break;
    }
  }
  const Report r = check::check_volume_mesh(s.m);
  EXPECT_TRUE(has(r, "surface triangle has no tet of domain 1 behind it")) << r.to_string();
}

TEST(Check, SheetOpenEdgeOnNoEdge) {
  SheetCube s = sheet_cube();
  Mesh m(3);
  for (Index i = 0; i < s.m.num_points(); ++i) m.add_point(s.m.point(i));
  for (Index f = 0; f < s.m.num_face_descriptors(); ++f) m.add_face_descriptor(s.m.face_descriptor(f));
  for (const Triangle& t : s.m.triangles()) m.add_triangle(t);
  for (const Tet& t : s.m.tets()) m.add_tet(t);
  for (Index i = 0; i + 1 < s.m.num_segments(); ++i) m.add_segment(s.m.segment(i));  // one segment less
  const Report r = check::check_surface_mesh(m);
  EXPECT_TRUE(has(r, "open edge of the sheet (face")) << r.to_string();
  EXPECT_TRUE(check::check_surface_mesh(s.m).ok);
}
