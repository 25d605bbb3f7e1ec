// The surface stage (issue 5): closed, conforming, oriented surface meshes of
// the shipped CSG examples and of closed surfaces without edges; points on
// their surfaces; areas within the chordal-error bound of the exact areas;
// minimum angle after improvement; the size field and the search tree.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <random>
#include <set>
#include <string>

#include "check/mesh_check.h"
#include "csg/parse.h"
#include "csg/special_points.h"
#include "edges/find_edges.h"
#include "size3d/size_field3d.h"
#include "surface/box_tree3.h"
#include "surface/coverage.h"
#include "surface/mesh_surfaces.h"

namespace {

using mg::surface::SurfaceResult;

const std::string kGeo = std::string(MESHER_SOURCE_DIR) + "/examples/csg/";

struct Meshed {
  mg::csg::Geometry g;
  mg::edges::EdgeSet es;
  SurfaceResult r;
};

// The edges of g subdivided at h (special points, then section 4's edges).
mg::edges::EdgeSet edges_at(const mg::csg::Geometry& g, double h) {
  const mg::csg::SpecialPoints sp = mg::csg::find_special_points(g);
  mg::edges::EdgeOptions eo;
  eo.maxh = h;
  return mg::edges::find_edges(g, sp, eo);
}

Meshed mesh_geometry(mg::csg::Geometry g, double h, int optimize = 3) {
  Meshed out;
  out.g = std::move(g);
  out.es = edges_at(out.g, h);
  mg::surface::SurfaceOptions so;
  so.maxh = h;
  so.optimize_steps = optimize;
  out.r = mg::surface::mesh_surfaces(out.g, out.es, so);
  return out;
}

Meshed mesh_file(const std::string& name, double h) { return mesh_geometry(mg::csg::parse_file(kGeo + name), h); }
Meshed mesh_text(const std::string& text, double h) {
  return mesh_geometry(mg::csg::parse_string(text, "test.geo"), h);
}

double tri_area(const mg::Mesh& m, const mg::Triangle& t) {
  const auto &a = m.point(t.v[0]), &b = m.point(t.v[1]), &c = m.point(t.v[2]);
  const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]}, w[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
  const double x = u[1] * w[2] - u[2] * w[1], y = u[2] * w[0] - u[0] * w[2], z = u[0] * w[1] - u[1] * w[0];
  return 0.5 * std::sqrt(x * x + y * y + z * z);
}

double area(const mg::Mesh& m, int face = -1) {
  double s = 0;
  for (const mg::Triangle& t : m.triangles())
    if (face < 0 || t.face == face) s += tri_area(m, t);
  return s;
}

double longest_edge(const mg::Mesh& m) {
  double l = 0;
  for (const mg::Triangle& t : m.triangles())
    for (int k = 0; k < 3; ++k) {
      const auto &a = m.point(t.v[k]), &b = m.point(t.v[(k + 1) % 3]);
      l = std::max(l, std::hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]));
    }
  return l;
}

// Everything the mesher itself checks, plus conformity along the edges:
// every edge segment is a side of a triangle of every face meeting the edge.
void expect_valid(const Meshed& M, const std::string& what) {
  const SurfaceResult& r = M.r;
  ASSERT_TRUE(r.ok) << what << ": " << r.error;
  const mg::Mesh& m = r.mesh;
  ASSERT_GT(m.num_triangles(), 0) << what;
  const mg::check::Report cr = mg::check::check_surface_mesh(m);
  EXPECT_TRUE(cr.ok) << what << ": " << cr.to_string();
  const auto bb = m.bounding_box();
  const double diag = std::hypot(bb[1][0] - bb[0][0], bb[1][1] - bb[0][1], bb[1][2] - bb[0][2]);
  EXPECT_LE(mg::surface::max_surface_distance(M.g, m), 1e-10 * diag) << what;
  std::set<std::tuple<int, int, int>> sides;  // (face, min point, max point)
  for (const mg::Triangle& t : m.triangles())
    for (int k = 0; k < 3; ++k) {
      const int a = t.v[k], b = t.v[(k + 1) % 3];
      sides.insert({t.face, std::min(a, b), std::max(a, b)});
    }
  std::map<int, std::set<int>> faces_of_edge;
  for (size_t e = 0; e < M.es.edges.size(); ++e)
    for (const mg::edges::EdgeFace& ef : M.es.edges[e].faces)
      for (int f = 0; f < m.num_face_descriptors(); ++f) {
        const mg::FaceDescriptor& d = m.face_descriptor(f);
        if (d.surface == ef.surface && d.domain_in == ef.domain_in && d.domain_out == ef.domain_out)
          faces_of_edge[static_cast<int>(e)].insert(f);
      }
  for (const mg::Segment& s : m.segments()) {
    for (int f : faces_of_edge[s.index]) {
      EXPECT_TRUE(sides.count({f, std::min(s.v[0], s.v[1]), std::max(s.v[0], s.v[1])}))
          << what << ": edge " << s.index << " segment not a side of face " << f;
    }
  }
  // Point kinds: edge points are the segments' points.
  ASSERT_EQ(r.point_kind.size(), static_cast<size_t>(m.num_points()));
  std::vector<char> on_seg(m.num_points(), 0);
  for (const mg::Segment& s : m.segments()) on_seg[s.v[0]] = on_seg[s.v[1]] = 1;
  for (int p = 0; p < m.num_points(); ++p)
    if (r.point_kind[p] == mg::surface::kFacePoint) {
      EXPECT_FALSE(on_seg[p]) << what << " point " << p;
    }
}

// Inscribed in a convex smooth surface: the mesh area is below the exact
// one and at most a (L / R)^2 fraction below (L the longest edge, R the
// smallest radius of curvature): the chordal error of flat triangles.
void expect_area(const mg::Mesh& m, double exact, double R, const std::string& what, bool convex = true,
                 int face = -1) {
  const double a = area(m, face), L = longest_edge(m);
  const double rel = (L / R) * (L / R);
  if (convex) {
    EXPECT_LE(a, exact * (1 + 1e-9)) << what;
  }
  EXPECT_GE(a, exact * (1 - rel)) << what;
  EXPECT_LE(a, exact * (1 + rel)) << what;
}

const std::string kSphere = "algebraic3d\nsolid s = sphere (1, 2, 3; 2);\ntlo s;\n";

TEST(SurfaceMesh, SphereWithoutEdgesIsSeededAndClosed) {
  const Meshed M = mesh_text(kSphere, 0.4);
  expect_valid(M, "sphere");
  ASSERT_EQ(M.r.mesh.num_face_descriptors(), 1);
  const mg::FaceDescriptor& d = M.r.mesh.face_descriptor(0);
  EXPECT_EQ(d.domain_in, 1);
  EXPECT_EQ(d.domain_out, 0);
  expect_area(M.r.mesh, 4 * M_PI * 4, 2, "sphere");
  EXPECT_GE(M.r.stats.min_angle, 25);
  // Triangle normals point outwards (along grad f).
  for (const mg::Triangle& t : M.r.mesh.triangles()) {
    const auto &a = M.r.mesh.point(t.v[0]), &b = M.r.mesh.point(t.v[1]), &c = M.r.mesh.point(t.v[2]);
    const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]}, w[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
    const double n[3] = {u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]};
    EXPECT_GT(n[0] * (a[0] - 1) + n[1] * (a[1] - 2) + n[2] * (a[2] - 3), 0);
  }
}

TEST(SurfaceMesh, TwoSeparateBallsInOneTloAreBothMeshed) {
  const Meshed M = mesh_text(
      "algebraic3d\nsolid a = sphere (0, 0, 0; 1) or sphere (5, 0, 0; 1.5);\ntlo a;\n", 0.3);
  expect_valid(M, "two balls");
  EXPECT_EQ(M.r.mesh.num_face_descriptors(), 2);
  expect_area(M.r.mesh, 4 * M_PI * (1 + 2.25), 1, "two balls");
}

// The missed-piece check: silent on complete meshes, and it names the
// place when a face piece has no triangles.
TEST(SurfaceMesh, CoverageCheckFindsAMissingPiece) {
  const Meshed M = mesh_text(
      "algebraic3d\nsolid a = sphere (0, 0, 0; 1) or sphere (5, 0, 0; 1.5);\ntlo a;\n", 0.3);
  ASSERT_TRUE(M.r.ok) << M.r.error;
  EXPECT_GT(M.r.stats.coverage_samples, 50);
  mg::size3d::SizeOptions zo;
  zo.maxh = 0.3;
  const mg::size3d::SizeField3d field(M.g, M.es, zo);
  const mg::surface::CoverageStats full = mg::surface::check_coverage(M.g, M.r.mesh, field);
  EXPECT_EQ(full.uncovered, 0) << full.first;
  EXPECT_GT(full.samples, 50);
  mg::Mesh cut = M.r.mesh;
  for (int t = cut.num_triangles() - 1; t >= 0; --t)
    if (cut.triangle(t).face == 1) cut.remove_triangle(t);
  const mg::surface::CoverageStats missing = mg::surface::check_coverage(M.g, cut, field);
  EXPECT_GT(missing.uncovered, 10);
  EXPECT_NE(missing.first.find("a face piece was missed"), std::string::npos) << missing.first;
}

// Grid nodes of the check on an edge (issue 19: the outer box at y +-8
// puts nodes at y = -6, the core's edge x = -8, y = -6): moved off the edge
// to both sides, they find the faces there, and still report the face x = -8
// when its triangles are taken out.
TEST(SurfaceMesh, CoverageCheckSamplesOnAnEdgeFindTheirFaces) {
  const Meshed M = mesh_text(
      "algebraic3d\nsolid core = orthobrick(-8,-6,-1; 8,6,1);\n"
      "solid outer = orthobrick(-12,-8,-5; 12,8,5) and not core;\ntlo core;\ntlo outer;\n",
      2);
  ASSERT_TRUE(M.r.ok) << M.r.error;
  mg::size3d::SizeOptions zo;
  zo.maxh = 2;
  const mg::size3d::SizeField3d field(M.g, M.es, zo);
  const mg::surface::CoverageStats full = mg::surface::check_coverage(M.g, M.r.mesh, field);
  EXPECT_EQ(full.uncovered, 0) << full.first;
  int face = -1;  // the core's face x = -8
  for (int f = 0; f < M.r.mesh.num_face_descriptors(); ++f) {
    const mg::FaceDescriptor& d = M.r.mesh.face_descriptor(f);
    const mg::csg::Surface& sf = M.g.surface(d.surface);
    const mg::csg::Vec3 x(-8, 0, 0);
    if (sf.value(x) == 0 && sf.gradient(x).x() < 0 && d.domain_in == 1) face = f;
  }
  ASSERT_GE(face, 0);
  mg::Mesh cut = M.r.mesh;
  for (int t = cut.num_triangles() - 1; t >= 0; --t)
    if (cut.triangle(t).face == face) cut.remove_triangle(t);
  const mg::surface::CoverageStats missing = mg::surface::check_coverage(M.g, cut, field);
  EXPECT_GT(missing.uncovered, 0);
  const std::string want = "surface " + std::to_string(M.r.mesh.face_descriptor(face).surface) + " (plane";
  EXPECT_EQ(missing.first.rfind(want, 0), 0u) << missing.first;
}

TEST(SurfaceMesh, CubeIsExactAndConforming) {
  const Meshed M = mesh_file("cube.geo", 2);
  expect_valid(M, "cube");
  EXPECT_EQ(M.r.mesh.num_face_descriptors(), 6);
  EXPECT_NEAR(area(M.r.mesh), 600, 1e-9 * 600);
  EXPECT_GE(M.r.stats.min_angle, 25);
}

TEST(SurfaceMesh, CylinderBetweenPlanes) {
  const Meshed M = mesh_file("cylinder_planes.geo", 1);
  expect_valid(M, "cylinder");
  EXPECT_EQ(M.r.mesh.num_face_descriptors(), 3);
  // r = 5, height 20.
  expect_area(M.r.mesh, 2 * M_PI * 5 * 20 + 2 * M_PI * 25, 5, "cylinder");
  EXPECT_GE(M.r.stats.min_angle, 25);
}

TEST(SurfaceMesh, Cone) {
  const Meshed M = mesh_file("cone.geo", 1.5);
  expect_valid(M, "cone");
  // Frustum radius 10 at z = 0, 4 at z = 12: lateral pi (r1 + r2) s + discs.
  const double s = std::hypot(12.0, 6.0);
  // Smallest radius of curvature on the lateral face: 4 / cos(alpha), alpha the half angle.
  expect_area(M.r.mesh, M_PI * 14 * s + M_PI * (100 + 16), 4, "cone");
  EXPECT_GE(M.r.stats.min_angle, 25);
}

TEST(SurfaceMesh, TorusWithoutEdges) {
  const Meshed M = mesh_file("torus.geo", 1);
  expect_valid(M, "torus");
  EXPECT_EQ(M.r.mesh.num_face_descriptors(), 1);
  // Major 10, minor 3; not convex: the bound holds both ways.
  expect_area(M.r.mesh, 4 * M_PI * M_PI * 10 * 3, 3, "torus", false);
  EXPECT_GE(M.r.stats.min_angle, 25);
}

TEST(SurfaceMesh, TorusCutAndEllipsoidCut) {
  for (const auto& [file, h] : {std::pair{"torus_cut.geo", 1.0}, {"ellipsoid.geo", 2.0}, {"elliptic_cylinder.geo", 1.0},
                                {"two_cylinders.geo", 2.0}}) {
    const Meshed M = mesh_file(file, h);
    expect_valid(M, file);
    EXPECT_GE(M.r.stats.min_angle, 25) << file;
  }
}

TEST(SurfaceMesh, PaperExamplesAtThePapersH) {
  for (const auto& [file, h] : {std::pair{"p1_cylsphere.geo", 25.0}, {"p2_tool.geo", 20.0}, {"p3_cubespheres.geo", 8.0}}) {
    const Meshed M = mesh_file(file, h);
    expect_valid(M, file);
    EXPECT_GE(M.r.stats.min_angle, 25) << file;
  }
}

TEST(SurfaceMesh, BallInBlockInterfaceMeshedOnce) {
  const Meshed M = mesh_file("ball_in_block.geo", 4);
  expect_valid(M, "ball_in_block");
  const mg::Mesh& m = M.r.mesh;
  ASSERT_EQ(m.num_face_descriptors(), 7);
  int iface = -1;
  for (int f = 0; f < m.num_face_descriptors(); ++f) {
    const mg::FaceDescriptor& d = m.face_descriptor(f);
    if (d.domain_in > 0 && d.domain_out > 0) {
      EXPECT_EQ(iface, -1) << "one interface face";
      iface = f;
      EXPECT_EQ(d.domain_in, 2);   // the ball (tlo 2) where the sphere's f < 0
      EXPECT_EQ(d.domain_out, 1);  // the rest
    }
  }
  ASSERT_GE(iface, 0);
  // Its triangles bound both domains (check_surface_mesh closed both with
  // opposite orientation); the ball's -maxh=1 makes it fine.
  expect_area(m, 4 * M_PI * 25, 5, "interface", true, iface);
  EXPECT_NEAR(area(m) - area(m, iface), 2400, 1e-9 * 2400);
  for (const mg::Triangle& t : m.triangles())
    if (t.face == iface) {
      EXPECT_LE(tri_area(m, t), 1.0);  // h <= 1 on the ball
    }
  EXPECT_GE(M.r.stats.min_angle, 25);
}

TEST(SurfaceMesh, UnimprovedMeshIsValidToo) {
  const Meshed M = mesh_geometry(mg::csg::parse_file(kGeo + "p3_cubespheres.geo"), 10, 0);
  expect_valid(M, "p3 unimproved");
  EXPECT_FALSE(M.r.stats.improved);
  EXPECT_EQ(M.r.stats.min_angle, M.r.stats.min_angle_before);
}

TEST(SurfaceMesh, ProgressIsReported) {
  mg::csg::Geometry g = mg::csg::parse_string(kSphere, "s.geo");
  const mg::csg::SpecialPoints sp = mg::csg::find_special_points(g);
  const mg::edges::EdgeSet es = mg::edges::find_edges(g, sp, {});
  mg::surface::SurfaceOptions so;
  so.maxh = 0.1;
  so.optimize_steps = 0;
  std::vector<long long> calls;
  so.progress = [&](long long n) { calls.push_back(n); };
  const SurfaceResult r = mg::surface::mesh_surfaces(g, es, so);
  ASSERT_TRUE(r.ok) << r.error;
  ASSERT_GE(calls.size(), 2u);
  for (size_t i = 1; i < calls.size(); ++i) EXPECT_GT(calls[i], calls[i - 1]);
  EXPECT_LE(calls.back(), r.mesh.num_triangles() + 100);
}

// --- size field

TEST(SizeField3d, GradedLipschitzAndCurvature) {
  const mg::csg::Geometry g = mg::csg::parse_file(kGeo + "ball_in_block.geo");
  const mg::edges::EdgeSet es = edges_at(g, 4);
  mg::size3d::SizeOptions zo;
  zo.maxh = 4;
  zo.grading = 0.3;
  const mg::size3d::SizeField3d f(g, es, zo);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-10, 10);
  for (int i = 0; i < 2000; ++i) {
    const mg::csg::Vec3 x(u(rng), u(rng), u(rng)), y(u(rng), u(rng), u(rng));
    const double hx = f.h_near_faces(x), hy = f.h_near_faces(y);
    EXPECT_LE(hx, 4 + 1e-12);
    EXPECT_LE(std::abs(hx - hy), 0.3 * (x - y).norm() + 1e-12);
  }
  // On the ball (-maxh=1, radius 5 / safety 2 = 2.5): h <= 1; nearby graded.
  for (int s = 0; s < g.num_surfaces(); ++s)
    if (g.surface(s).describe().find("sphere") != std::string::npos) {
      EXPECT_LE(f.h_on_face(mg::csg::Vec3(0, 0, 5), s, 2, 1), 1 + 1e-12);
    }
  EXPECT_LE(f.h_near_faces(mg::csg::Vec3(0, 0, 6)), 1 + 0.3 * 1 + 0.3 * 0.5);
  // Far from the ball the global h.
  EXPECT_NEAR(f.h_near_faces(mg::csg::Vec3(9.9, 9.9, 9.9)), 4, 1e-12);
}

TEST(SizeField3d, CurvatureOfASphere) {
  const mg::csg::Geometry g = mg::csg::parse_string(kSphere, "s.geo");
  EXPECT_NEAR(mg::size3d::max_curvature(g.surface(0), mg::csg::Vec3(1, 2, 5)), 0.5, 1e-12);
  mg::size3d::SizeOptions zo;
  zo.maxh = 10;
  zo.curvature_safety = 2;
  const mg::size3d::SizeField3d f(g, {}, zo);
  EXPECT_NEAR(f.h_on_face(mg::csg::Vec3(1, 2, 5), 0, 1, 0), 1.0, 1e-12);  // R / safety
  EXPECT_LE(f.h(mg::csg::Vec3(1, 2, 3)), 1.0 + 0.3 * 2 + 0.2);             // graded inwards
}

// Close edges: the side faces of a 10 x 10 plate 0.3 thick are strips far
// thinner than h = 2. Edge points that face an edge they share no vertex
// with (0.3 away) get h <= close_edge_aspect (3) x 0.3 (planes: no chord
// limit), so the strips are meshed with triangles about 0.3 by 0.9 (before
// close edges, the face front gave up on them); with aspect 1, h <= 0.3;
// corners, where edges meet, ask for nothing.
TEST(SizeField3d, CloseEdgesLimitHToTheGap) {
  const mg::csg::Geometry g =
      mg::csg::parse_string("algebraic3d\nsolid s = orthobrick(0, 0, 0; 10, 10, 0.3);\ntlo s;\n", "slab.geo");
  const mg::edges::EdgeSet es = edges_at(g, 2);
  mg::size3d::SizeOptions zo;
  zo.maxh = 2;
  const mg::size3d::SizeField3d on(g, es, zo);
  EXPECT_NEAR(on.h(mg::csg::Vec3(5, 0, 0)), 3 * 0.3, 0.3 * 0.1 * 2 + 1e-9);  // a long edge, samples 0.2 apart
  EXPECT_LE(on.h(mg::csg::Vec3(5, 0, 0.15)), 0.9 + 0.3 * 0.15 + 1e-9);
  EXPECT_GT(on.h(mg::csg::Vec3(5, 5, 0.15)), 1.5);  // the plate's middle: graded up
  zo.close_edge_aspect = 1;
  const mg::size3d::SizeField3d flat(g, es, zo);
  EXPECT_LE(flat.h(mg::csg::Vec3(5, 0, 0)), 0.3 + 1e-9);
  EXPECT_LE(flat.h(mg::csg::Vec3(5, 0, 0.15)), 0.3 + 0.3 * 0.15 + 1e-9);
  zo.close_edge_aspect = 3;
  zo.close_edge_factor = 0;
  const mg::size3d::SizeField3d off(g, es, zo);
  EXPECT_NEAR(off.h(mg::csg::Vec3(5, 0, 0)), 2, 1e-12);
  // End to end: the surface is closed and conforming at h 2.
  const Meshed m = mesh_text("algebraic3d\nsolid s = orthobrick(0, 0, 0; 10, 10, 0.3);\ntlo s;\n", 2);
  ASSERT_TRUE(m.r.ok) << m.r.error;
  EXPECT_TRUE(mg::check::check_surface_mesh(m.r.mesh).ok);
  EXPECT_NEAR(area(m.r.mesh), 2 * 100 + 4 * 10 * 0.3, 1e-9);
}

// A cylinder's rim strip 0.1 high at h 1 between two spherical caps (a lens
// of radius 2, 0.1 thick at its rim): whether the caps face each other
// across the strip (concentric spheres, a curved wall as random seed 5's
// half shell) or meet it 44 degrees apart (random seed 112's sphere strip
// between an ellipsoid and a cylinder), h along the strip is up to
// close_edge_aspect x the gap, capped by the caps' chords.
TEST(SizeField3d, CloseEdgesStretchAlongCurvedWalls) {
  auto rim_h = [](const std::string& lower) {
    const std::string src = "algebraic3d\nsolid s = cylinder (0, 0, -5; 0, 0, 5; 2) and sphere (0, 0, -10; 10.198039)"
                            " and " + lower + ";\ntlo s;\n";
    const mg::csg::Geometry g = mg::csg::parse_string(src, "lens.geo");
    const mg::edges::EdgeSet es = edges_at(g, 1);
    mg::size3d::SizeOptions zo;
    zo.maxh = 1;
    const mg::size3d::SizeField3d f(g, es, zo);
    return f.h(mg::csg::Vec3(2, 0, -0.05));
  };
  // Both caps centred at (0, 0, -10): the lower one 0.1 below at radius 2,
  // a curved wall (the half shells of random seeds 5 and 57): the aspect
  // too, h up to 3 d along the rim (h = d there before session 16).
  EXPECT_GT(rim_h("not sphere (0, 0, -10; 10.098020)"), 0.2);
  // The lower cap a sphere centred at (0, 0, 3) through (2, 0, -0.1).
  EXPECT_GT(rim_h("sphere (0, 0, 3; 3.689173)"), 0.2);
}

// Two boxes 0.02 apart face to face (random seeds 9, 33, 61, 105: box_gap):
// the gap is outside the tlo, nothing is meshed in it, so their facing
// edges are no close pair (they were refined to h = 0.02 there: 11x Netgen
// 6.2's tets on seed 105, now 1.3x). A plate 0.02 thick still is a pair.
TEST(SizeField3d, CloseEdgesAcrossEmptySpaceAskForNothing) {
  const char* two = "algebraic3d\nsolid s = orthobrick(0, 0, 0; 4, 4, 4) or orthobrick(4.02, 1, 1; 7, 5, 5);\ntlo s;\n";
  const mg::csg::Geometry g = mg::csg::parse_string(two, "box_gap.geo");
  const mg::edges::EdgeSet es = edges_at(g, 1);
  mg::size3d::SizeOptions zo;
  zo.maxh = 1;
  const mg::size3d::SizeField3d f(g, es, zo);
  // The first box's edge x = 4, z = 4 faces the second's edge x = 4.02, y = 1.
  EXPECT_NEAR(f.h(mg::csg::Vec3(4, 1, 4)), 1, 1e-12);
  EXPECT_NEAR(f.h(mg::csg::Vec3(4.02, 1, 4)), 1, 1e-12);
  const char* plate = "algebraic3d\nsolid s = orthobrick(0, 0, 0; 4, 4, 0.02);\ntlo s;\n";
  const mg::csg::Geometry gp = mg::csg::parse_string(plate, "plate.geo");
  const mg::size3d::SizeField3d fp(gp, edges_at(gp, 1), zo);
  EXPECT_LE(fp.h(mg::csg::Vec3(2, 0, 0)), 3 * 0.02 + 0.3 * 0.04 + 1e-9);
}

// Face strips far thinner than h (issue 6, faces of boxes that come within
// 0.01 of each other). Without close-edge sources the side faces of a plate
// 0.02 thick at h 2 are strips at 1/100 of h: no rule reaches across (their
// reference points lie about h away), local repair cannot help; the face
// front closes them with triangles to the opposite boundary point it sees
// under the largest angle. Closed, conforming, exact area.
TEST(SurfaceMesh, StripsFarThinnerThanHAreClosed) {
  const std::string text = "algebraic3d\nsolid s = orthobrick(0, 0, 0; 10, 10, 0.02);\ntlo s;\n";
  const mg::csg::Geometry g = mg::csg::parse_string(text, "plate.geo");
  const mg::edges::EdgeSet es = edges_at(g, 2);
  mg::size3d::SizeOptions zo;
  zo.maxh = 2;
  zo.close_edge_factor = 0;
  const mg::size3d::SizeField3d field(g, es, zo);
  mg::surface::SurfaceOptions so;
  so.maxh = 2;
  const SurfaceResult r = mg::surface::mesh_surfaces(g, es, field, so);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_TRUE(mg::check::check_surface_mesh(r.mesh).ok);
  EXPECT_NEAR(area(r.mesh), 2 * 100 + 4 * 10 * 0.02, 1e-9);
}

// Unions of boxes whose faces are 0.009 apart (random_union seeds 1, 4, 5 of
// tests/front3d_csg): a boundary edge along a straight line maps to the
// reference plane with rounding, and the exact tests alone saw its points a
// hair outside a triangle whose side ran along the line over them; the
// triangle was accepted, the front got a slit it never closed ("local repair
// gave up"). Points within the rounding bound of a triangle now count as on it.
TEST(SurfaceMesh, BoxesWithFacesAHundredthApart) {
  const char* unions[] = {
      "solid p0 = orthobrick (-3.36511, -1.75625, -3.49808; 3.36511, 1.75625, 3.49808);\n"
      "solid p1 = orthobrick (-3.83457, -3.37425, -2.3234; 2.90758, 3.01099, 1.92969);\n"
      "solid p2 = orthobrick (-3.73921, -2.71629, -3.13332; 2.91663, 2.11253, 1.58947);\n"
      "solid all = p0 or p1 or p2;\n",
      "solid p0 = orthobrick (-1.84539, -3.21124, -2.71807; 1.84539, 3.21124, 2.71807);\n"
      "solid p1 = orthobrick (-3.12633, -3.42756, -2.01871; 3.48639, 2.10429, 1.00192);\n"
      "solid p2 = sphere (0.289311, -0.870823, -0.351122; 3.6239);\n"
      "solid all = p0 or p1 or p2;\n",
      "solid p0 = sphere (0, 0, 0; 3.66266);\n"
      "solid p1 = sphere (-0.499085, 1.75604, -1.50234; 2.70828);\n"
      "solid p2 = orthobrick (-3.67422, 1.10024, -3.69618; 2.60367, 5.0704, 2.36131);\n"
      "solid p3 = orthobrick (-3.85502, 0.0137718, -4.3873; 1.23968, 4.98232, 1.54018);\n"
      "solid all = p0 or p1 or p2 or p3;\n"};
  for (const char* u : unions) {
    const Meshed M = mesh_text(std::string("algebraic3d\n") + u + "tlo all;\n", 1.5);
    ASSERT_TRUE(M.r.ok) << u << M.r.error;
    expect_valid(M, u);
  }
}

// Faces beside tori sized finer than the radius rule (--torus-factor,
// README "Tori"), random_csg seeds at their own h. Each closed over itself
// before (a triangle of the front on top of earlier ones: non-manifold
// edges, or the front stuck in the highest class behind the fold).
Meshed mesh_with_torus_factor(const std::string& text, double h, double factor) {
  Meshed out;
  out.g = mg::csg::parse_string(text, "random.geo");
  const mg::csg::SpecialPoints sp = mg::csg::find_special_points(out.g);
  mg::edges::EdgeOptions eo;
  eo.maxh = h;
  eo.torus_factor = factor;
  out.es = mg::edges::find_edges(out.g, sp, eo);
  mg::surface::SurfaceOptions so;
  so.maxh = h;
  so.torus_factor = factor;
  out.r = mg::surface::mesh_surfaces(out.g, out.es, so);
  return out;
}

// A long side in the base's chart: on seed 7's torus face, a thin piece
// between its edges with the cylinder and its cap 0.025 apart (h 0.18);
// a triangle with a side 3.2 h long along one edge had that edge's points
// 0.00004 outside it in the base's tangent plane and 0.045 inside in its own
// plane. The triangle is now also tested along its own normal. That also
// cured seed 68 (a cone, a cut cone, a torus, an ellipsoid in a box; not
// traced): at --torus-factor 2.5, and at 1 with h 5-10 % off its own, the
// cut cone's face and its cap's, two triangles each, overlapped where they
// meet (the check: "a 0-degree cusp").
TEST(SurfaceMesh, TriangleIsTestedInItsOwnPlaneToo) {
  const char* seed7 =
      "algebraic3d\n"
      "solid c = sphere (0.000000, 0.000000, 0.000000; 4.500000);\n"
      "solid i0 = torus (-1.210617, 1.774940, 0.242827; 0.852185, -0.334061, -0.402721; 1.757760; 0.734628);\n"
      "solid i1 = (cylinder (-2.091290, 0.465321, -0.808222; -2.116606, 2.830117, -1.218578; 1.228808) and "
      "plane (-2.116606, 2.830117, -1.218578; -0.010547, 0.985221, -0.170963) and "
      "plane (-2.091290, 0.465321, -0.808222; 0.010547, -0.985221, 0.170963));\n"
      "solid i2 = sphere (-1.894159, -0.245132, -0.139716; 1.472474);\n"
      "solid inc = c and ((i0 and not i1) and not i2);\n"
      "solid rest = c and not ((i0 and not i1) and not i2);\n"
      "tlo inc;\ntlo rest;\n";
  const Meshed M7 = mesh_with_torus_factor(seed7, 1.480295, 2);
  expect_valid(M7, "random_csg seed 7 at torus factor 2");
  const char* seed68 =
      "algebraic3d\n"
      "solid p0 = (cone (0.000000, 0.000000, 2.524600; 1.450422; 0.000000, 0.000000, -2.524600; 0.902830) and "
      "plane (0.000000, 0.000000, -2.524600; 0.000000, 0.000000, -1.000000) and "
      "plane (0.000000, 0.000000, 2.524600; 0.000000, 0.000000, 1.000000));\n"
      "solid p1 = (cone (0.442747, -0.827186, 1.848634; 1.533488; -3.972165, -0.827186, 1.848634; 0.340687) and "
      "plane (-3.972165, -0.827186, 1.848634; -1.000000, 0.000000, 0.000000) and "
      "plane (0.442747, -0.827186, 1.848634; 1.000000, 0.000000, 0.000000));\n"
      "solid p2 = torus (-0.905773, -0.658170, 1.046932; 0.000000, 0.000000, -1.000000; 2.821884; 1.019736);\n"
      "solid p3 = ellipsoid (-1.372459, 0.978401, -0.206133; 0.000000, 0.000000, 0.930074; 0.000000, 1.166555, "
      "0.000000; -1.615662, 0.000000, 0.000000);\n"
      "solid p4 = orthobrick (-4.444078, -2.681507, -2.023569; 2.221750, 2.223605, 3.861389);\n"
      "solid m = ((((p0 and not p1) and p2) or p3) and p4);\n"
      "tlo m;\n";
  const Meshed M68 = mesh_with_torus_factor(seed68, 0.423875, 2.5);
  expect_valid(M68, "random_csg seed 68 at torus factor 2.5");
  const Meshed M68h = mesh_with_torus_factor(seed68, 0.9 * 0.423875, 1);
  expect_valid(M68h, "random_csg seed 68 at 0.9 h");
}

// A sliver hole: fronts met and left three points almost on a line in
// space (the middle one 0.002 off the chord, along the normal, and 6e-5
// aside), a loop whose triangle stands across the surface. Which side of
// the base its third point is on differs from one tangent plane to the
// next, so a rule put a new point over it and folded the front over the
// triangles behind (seed 56's ellipsoid beside a torus at --torus-factor 2;
// seeds 88 and 100 at 1.5 and 2.5). Such a hole is now swapped away at
// once (the triangle behind its longest side taken in) and no rule may
// touch it.
TEST(SurfaceMesh, SliverHolesAreSwappedAway) {
  struct Case {
    const char* text;
    double h, factor;
  };
  const Case cases[] = {
      {"algebraic3d\n"
       "solid p0 = (cylinder (-1.987280, 0.935790, -0.187503; 1.987280, -0.935790, 0.187503; 2.011004) and "
       "plane (1.987280, -0.935790, 0.187503; 0.901435, -0.424477, 0.085052) and "
       "plane (-1.987280, 0.935790, -0.187503; -0.901435, 0.424477, -0.085052));\n"
       "solid p1 = torus (0.192110, 1.571785, -1.165127; 0.566327, -0.266983, -0.779739; 1.658405; 0.338687);\n"
       "solid p2 = torus (0.163290, 0.867152, 0.173741; -0.370413, 0.051854, 0.927419; 2.616466; 0.914483);\n"
       "solid p3 = ellipsoid (-0.322593, 0.768921, -0.319754; -0.655138, 1.802857, -2.073692; 0.000000, "
       "-1.447519, -1.258466; -2.233641, -0.349408, 0.401897);\n"
       "solid m = (((p0 or p1) or p2) or p3);\ntlo m;\n",
       0.937707, 2},
      {"algebraic3d\n"
       "solid p0 = (cylinder (0.000000, -3.033541, 0.000000; 0.000000, 3.033541, 0.000000; 2.116728) and "
       "plane (0.000000, 3.033541, 0.000000; 0.000000, 1.000000, 0.000000) and "
       "plane (0.000000, -3.033541, 0.000000; 0.000000, -1.000000, 0.000000));\n"
       "solid p1 = sphere (-1.932586, -2.212704, 1.133407; 2.596527);\n"
       "solid p2 = torus (-3.749995, -2.738367, 1.743696; -0.677411, -0.536954, 0.502786; 1.668699; 0.584540);\n"
       "solid p3 = (cone (-1.206534, -3.317254, 3.171787; 2.007613; -3.383278, -4.540586, -0.297381; 0.934340) and "
       "plane (-3.383278, -4.540586, -0.297381; -0.509260, -0.286205, -0.811629) and "
       "plane (-1.206534, -3.317254, 3.171787; 0.509260, 0.286205, 0.811629));\n"
       "solid p4 = (cylinder (-1.902457, -2.329661, 2.431472; -4.344189, -2.439053, 0.255326; 0.725419) and "
       "plane (-4.344189, -2.439053, 0.255326; -0.746124, -0.033427, -0.664968) and "
       "plane (-1.902457, -2.329661, 2.431472; 0.746124, 0.033427, 0.664968));\n"
       "solid p5 = ellipsoid (-2.881501, -2.577920, 2.459808; -1.742448, 0.000000, 0.000000; 0.000000, 0.000000, "
       "-3.213468; 0.000000, -1.611085, 0.000000);\n"
       "solid m = (((((p0 or p1) and not p2) or p3) or p4) or p5);\ntlo m;\n",
       1.114007, 1.5},
      {"algebraic3d\n"
       "solid p0 = torus (0.000000, 0.000000, 0.000000; 0.000000, 0.000000, -1.000000; 1.959177; 0.650842);\n"
       "solid p1 = ellipsoid (-0.000051, -0.922462, 1.019809; 0.000000, 0.000000, -2.253216; 0.000000, "
       "-1.364209, 0.000000; -1.738337, 0.000000, 0.000000);\n"
       "solid m = (p0 or p1);\ntlo m;\n",
       0.672516, 2.5},
  };
  for (const Case& c : cases) {
    const Meshed M = mesh_with_torus_factor(c.text, c.h, c.factor);
    expect_valid(M, std::string(c.text).substr(0, 120));
  }
}

// --- search tree

TEST(BoxTree3, QueryEqualsBruteForce) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(0, 10), w(0, 1);
  mg::surface::BoxTree3 t;
  const double lo[3] = {0, 0, 0}, hi[3] = {11, 11, 11};
  t.reset(lo, hi);
  std::vector<std::array<double, 6>> boxes(500);
  for (int i = 0; i < 500; ++i) {
    for (int k = 0; k < 3; ++k) {
      boxes[i][k] = u(rng);
      boxes[i][3 + k] = boxes[i][k] + w(rng);
    }
    if (i == 7) boxes[i] = {-3, 1, 1, -2, 2, 2};  // outside the domain box: still found
    t.insert(i, boxes[i].data());
  }
  for (int i = 0; i < 500; i += 3) t.remove(i);
  for (int q = 0; q < 200; ++q) {
    double qb[6];
    for (int k = 0; k < 3; ++k) {
      qb[k] = u(rng) - 3;
      qb[3 + k] = qb[k] + 2 * w(rng);
    }
    std::vector<int> got;
    t.query(qb, got);
    std::sort(got.begin(), got.end());
    std::vector<int> want;
    for (int i = 0; i < 500; ++i) {
      if (i % 3 == 0) continue;
      bool meets = true;
      for (int k = 0; k < 3; ++k) meets = meets && boxes[i][k] <= qb[3 + k] && boxes[i][3 + k] >= qb[k];
      if (meets) want.push_back(i);
    }
    EXPECT_EQ(got, want);
  }
}

}  // namespace
