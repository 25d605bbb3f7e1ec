// Known answers for crosspoints and extremal points (section 3).
#include <gtest/gtest.h>

#include <cstdio>

#include "csg/localize.h"
#include "csg/parse.h"
#include "csg/special_points.h"

using namespace mg::csg;

namespace {
Geometry example(const std::string& name) {
  return parse_file(std::string(MESHER_SOURCE_DIR) + "/examples/csg/" + name);
}
void print_levels(const char* what, const BisectionStats& st) {
  std::printf("%s boxes per level:", what);
  for (long n : st.boxes_per_level) std::printf(" %ld", n);
  std::printf("  (newton %ld, rejected %ld, unresolved %ld, dup %ld)\n", st.newton_runs,
              st.rejected_ill_conditioned, st.unresolved, st.duplicates);
}
}  // namespace

TEST(CsgSpecialPoints, CubeHasEightCorners) {
  Geometry g = example("cube.geo");
  BisectionStats st;
  auto pts = find_crosspoints(g, 0, {}, &st);
  print_levels("cube cross", st);
  ASSERT_EQ(pts.size(), 8u);
  for (const auto& p : pts)
    for (int k = 0; k < 3; ++k)
      EXPECT_TRUE(std::abs(p.p[k]) < 1e-12 || std::abs(p.p[k] - 10) < 1e-12) << p.p.transpose();
  BisectionStats se;
  EXPECT_EQ(find_extremal_points(g, 0, {}, &se).size(), 0u);
  print_levels("cube extremal", se);
}

// The paper's example of section 3.4: 24 crosspoints (3 in each corner) and
// 24 extremal points (4 on each of the 6 circles of the inner sphere).
TEST(CsgSpecialPoints, PaperSection34) {
  Geometry g = example("p3_cubespheres.geo");
  BisectionStats st;
  auto pts = find_crosspoints(g, 0, {}, &st);
  print_levels("p3 cross", st);
  ASSERT_EQ(pts.size(), 24u);
  // Each crosspoint to 1e-12: two coordinates in {0, 100}, the third
  // 50 +- 25 (plane, plane and the sphere of radius 75 about (50,50,50)).
  for (size_t i = 0; i < pts.size(); ++i) {
    const Vec3& p = pts[i].p;
    int on_faces = 0, free_axis = -1;
    for (int k = 0; k < 3; ++k) {
      if (std::abs(p[k]) < 1e-12 || std::abs(p[k] - 100) < 1e-12) ++on_faces;
      else free_axis = k;
    }
    ASSERT_EQ(on_faces, 2) << p.transpose();
    double z = p[free_axis];
    EXPECT_TRUE(std::abs(z - 25) < 1e-12 || std::abs(z - 75) < 1e-12) << p.transpose();
    EXPECT_LT(std::abs((p - Vec3(50, 50, 50)).norm() - 75), 1e-12);
    // Found once.
    for (size_t j = 0; j < i; ++j) EXPECT_GT((pts[j].p - p).norm(), 1.0);
  }
  // Bounded boxes per level (no exponential growth), within the paper's
  // magnitudes of Table 1, and everything resolved by Newton.
  ASSERT_LE(st.boxes_per_level.size(), 11u);
  for (long n : st.boxes_per_level) EXPECT_LE(n, 2000);
  EXPECT_EQ(st.unresolved, 0);

  BisectionStats se;
  auto ext = find_extremal_points(g, 0, {}, &se);
  print_levels("p3 extremal", se);
  ASSERT_EQ(ext.size(), 24u);
  const double rc = std::sqrt(60.0 * 60.0 - 50.0 * 50.0);  // radius of the 6 circles
  int per_axis[3] = {0, 0, 0};
  for (size_t i = 0; i < ext.size(); ++i) {
    const Vec3& p = ext[i].p;
    int d = ext[i].direction;
    ++per_axis[d];
    EXPECT_NEAR(std::abs(p[d] - 50), rc, 1e-12) << p.transpose();
    EXPECT_NEAR((p - Vec3(50, 50, 50)).norm(), 60, 1e-12);
    for (size_t j = 0; j < i; ++j)
      EXPECT_FALSE((ext[j].p - p).norm() < 1e-6 && ext[j].direction == d);
  }
  EXPECT_EQ(per_axis[0], 8);
  EXPECT_EQ(per_axis[1], 8);
  EXPECT_EQ(per_axis[2], 8);
  ASSERT_LE(se.boxes_per_level.size(), 22u);
  for (long n : se.boxes_per_level) EXPECT_LE(n, 3100);
  EXPECT_EQ(se.unresolved, 0);
}

TEST(CsgSpecialPoints, CircleEdgesOfRoundPrimitives) {
  struct Case {
    const char* file;
    size_t cross, extremal;
  } cases[] = {{"cylinder_planes.geo", 0, 8}, {"cone.geo", 0, 8},  {"torus.geo", 0, 0},
               {"torus_cut.geo", 0, 8},       {"ellipsoid.geo", 0, 4}, {"p1_cylsphere.geo", 0, 16},
               {"elliptic_cylinder.geo", 0, 8}};
  for (const Case& c : cases) {
    SCOPED_TRACE(c.file);
    Geometry g = example(c.file);
    BisectionStats sc, se;
    auto cp = find_crosspoints(g, 0, {}, &sc);
    auto ep = find_extremal_points(g, 0, {}, &se);
    EXPECT_EQ(cp.size(), c.cross);
    EXPECT_EQ(ep.size(), c.extremal);
    EXPECT_EQ(se.unresolved, 0);
    // Every extremal point lies on both of its surfaces and the solid's boundary.
    for (const auto& p : ep) {
      EXPECT_LT(std::abs(g.surface(p.surfaces[0]).value(p.p)), 1e-10);
      EXPECT_LT(std::abs(g.surface(p.surfaces[1]).value(p.p)), 1e-10);
      EXPECT_EQ(classify(g, g.tlos[0].node, p.p, 1e-7), Tri::Maybe);
    }
  }
  // The cone's circles: radius 10 at z = 0 and 4 at z = 12.
  Geometry g = example("cone.geo");
  for (const auto& p : find_extremal_points(g, 0, {}, nullptr)) {
    double r = std::hypot(p.p[0], p.p[1]);
    EXPECT_TRUE((std::abs(p.p[2]) < 1e-12 && std::abs(r - 10) < 1e-12) ||
                (std::abs(p.p[2] - 12) < 1e-12 && std::abs(r - 4) < 1e-12))
        << p.p.transpose();
  }
}

TEST(CsgSpecialPoints, TwoDomainsShareTheBlockCorners) {
  Geometry g = example("ball_in_block.geo");
  ASSERT_EQ(g.tlos.size(), 2u);
  EXPECT_EQ(find_crosspoints(g, 0, {}, nullptr).size(), 8u);
  EXPECT_EQ(find_crosspoints(g, 1, {}, nullptr).size(), 0u);
  EXPECT_EQ(find_extremal_points(g, 1, {}, nullptr).size(), 0u);
}

TEST(CsgSpecialPoints, NearTangentSurfacesStayBounded) {
  // Two crossing cylinders touch at (0, 0, +-10); the extremal search must
  // not blow up there.
  Geometry g = example("two_cylinders.geo");
  BisectionStats se;
  auto ep = find_extremal_points(g, 0, {}, &se);
  print_levels("two cylinders extremal", se);
  EXPECT_EQ(ep.size(), 8u);  // (+-10, +-10, 0), extremal in x and in y
  long total = 0;
  for (long n : se.boxes_per_level) total += n;
  EXPECT_LT(total, 200000);
}

TEST(CsgSpecialPoints, EveryPointIsOnItsSurfacesAndTheBoundary) {
  for (const char* f : {"cube.geo", "p2_tool.geo", "p3_cubespheres.geo", "ball_in_block.geo"}) {
    SCOPED_TRACE(f);
    Geometry g = example(f);
    for (int t = 0; t < static_cast<int>(g.tlos.size()); ++t) {
      for (const auto& p : find_crosspoints(g, t, {}, nullptr)) {
        for (int s : p.surfaces) EXPECT_LT(std::abs(g.surface(s).value(p.p)), 1e-12 * 100);
        EXPECT_EQ(classify(g, g.tlos[t].node, p.p, 1e-7), Tri::Maybe);
        // Regular: the three normals are independent (section 3.1.2).
        Mat3 J;
        for (int i = 0; i < 3; ++i) J.row(i) = g.surface(p.surfaces[i]).gradient(p.p).normalized();
        EXPECT_GT(std::abs(J.determinant()), 1e-3);
      }
    }
  }
}

// Two solids of a union cut by the same plane, their circles on it tangent
// at a point (a cone frustum and a cylinder touching at (1, 0, 0)): there
// the cone, the plane and the cylinder meet with dependent normals, so
// system (1) is singular; the point is found as a critical point of one
// surface on the curve of the other two (a touching crosspoint) and splits
// both circles, also when the plane is tilted (no extremal point there).
TEST(CsgSpecialPoints, TouchingCirclesOnASharedPlane) {
  const std::string base =
      "algebraic3d\n"
      "solid a = cone (0, 0, 0; 1; 0, 0, 2; 0.5) and plane (0, 0, 0; 0, 0, -1) and plane (0, 0, 2; 0, 0, 1);\n"
      "solid b = cylinder (1.8, 0, 0; 1.8, 0, 2; 0.8) and plane (0, 0, 0; 0, 0, -1) and plane (0, 0, 2; 0, 0, 1);\n"
      "solid u0 = a or b;\n";
  for (const char* tilt : {"solid u = u0;\n", "solid u = rotate (0, 0, 0; 0.3, 0.5, 0.4; u0);\n"}) {
    SCOPED_TRACE(tilt);
    Geometry g = parse_string(base + tilt + "tlo u;\n", "touching.geo");
    BisectionStats st;
    const auto pts = find_crosspoints(g, 0, {}, &st);
    ASSERT_EQ(pts.size(), 1u);
    EXPECT_EQ(st.touching, 1);
    for (int s : pts[0].surfaces) EXPECT_LT(std::abs(g.surface(s).value(pts[0].p)), 1e-12);
    if (std::string(tilt) == "solid u = u0;\n") { EXPECT_LT((pts[0].p - Vec3(1, 0, 0)).norm(), 1e-12); }
    // Its vertex starts the two circles both ways (4 tangents), the
    // cone-cylinder curve leaves it below the plane, off the solid.
    const SpecialPoints sp = find_special_points(g);
    size_t tangents = 0;
    for (const SpecialPoint& p : sp.points)
      if (p.unconditional() && (p.p - pts[0].p).norm() < 1e-9) tangents += p.tangents.size();
    EXPECT_EQ(tangents, 4u);
  }
}

// A rounded rectangle with its sides along the axes (extrusion_rounded_axes
// .geo: x in [-0.5, 0.5], y in [-1, 1], corner radius 0.25, z in [0, 3]):
// on the end planes' edges each side is extremal along its length in one
// axis and no axis has an isolated root, so the generic direction gives
// the points: its maximum and minimum on each edge, inside corner arcs
// (off the sides, where the tangent is an axis), on both surfaces.
TEST(CsgSpecialPoints, StraightStretchesAlongTheAxesGetGenericPoints) {
  Geometry g = parse_file(std::string(MESHER_SOURCE_DIR) + "/examples/csg/language/extrusion_rounded_axes.geo");
  BisectionStats se;
  auto ep = find_extremal_points(g, 0, {}, &se);
  print_levels("rounded axes extremal", se);
  ASSERT_EQ(ep.size(), 4u);
  EXPECT_FALSE(se.truncated);
  const Vec3 e = extremal_direction(3);
  EXPECT_NEAR(e.norm(), 1, 1e-15);
  int low = 0, high = 0;
  for (const auto& p : ep) {
    EXPECT_EQ(p.direction, 3);
    EXPECT_LT(std::abs(g.surface(p.surfaces[0]).value(p.p)), 1e-10);
    EXPECT_LT(std::abs(g.surface(p.surfaces[1]).value(p.p)), 1e-10);
    EXPECT_TRUE(std::abs(p.p.z()) < 1e-12 || std::abs(p.p.z() - 3) < 1e-12) << p.p.transpose();
    // On a corner arc, its tangent normal to e: the point is the arc's
    // centre plus 0.25 times e's part in the plane, made unit, either sign.
    const Vec3 ex(e.x(), e.y(), 0);
    const Vec3 c(p.p.x() > 0 ? 0.25 : -0.25, p.p.y() > 0 ? 0.75 : -0.75, p.p.z());
    const Vec3 u = (p.p - c) / 0.25;
    EXPECT_NEAR(std::abs(u.dot(ex.normalized())), 1, 1e-9) << p.p.transpose();
    (p.p.x() > 0 ? high : low) += 1;
  }
  EXPECT_EQ(low, 2);
  EXPECT_EQ(high, 2);
  // The same profile turned (d = (1, 0.4, 0)): isolated points in x and y
  // on each edge, and no generic ones: its edges are extremal along
  // stretches in z only (every curve in an end plane z = const is).
  Geometry t = parse_file(std::string(MESHER_SOURCE_DIR) + "/examples/csg/language/extrusion_rounded.geo");
  int axes[4] = {0, 0, 0, 0};
  for (const auto& p : find_extremal_points(t, 0, {}, nullptr)) ++axes[p.direction];
  EXPECT_EQ(axes[0], 4);
  EXPECT_EQ(axes[1], 4);
  EXPECT_EQ(axes[2], 0);
  EXPECT_EQ(axes[3], 0);
}
