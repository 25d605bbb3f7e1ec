// Degenerated points (section 3.3) and the tangents of special points.
#include <gtest/gtest.h>

#include "csg/parse.h"
#include "csg/report.h"
#include "csg/special_points.h"

using namespace mg::csg;

namespace {
Geometry example(const std::string& name) {
  return parse_file(std::string(MESHER_SOURCE_DIR) + "/examples/csg/" + name);
}
// Number of distinct lines among unit vectors (t and -t count once).
int lines(const std::vector<Vec3>& ts) {
  std::vector<Vec3> u;
  for (const Vec3& t : ts) {
    bool seen = false;
    for (const Vec3& v : u) seen = seen || std::abs(std::abs(v.dot(t)) - 1) < 1e-9;
    if (!seen) u.push_back(t);
  }
  return static_cast<int>(u.size());
}
}  // namespace

TEST(CsgDegeneratePoints, TwoCrossingCylindersTouchTwice) {
  Geometry g = example("two_cylinders.geo");
  BisectionStats st;
  auto pts = find_degenerate_points(g, 0, {}, &st);
  ASSERT_EQ(pts.size(), 2u);
  for (const auto& p : pts) {
    EXPECT_NEAR(std::abs(p.p[2]), 10, 1e-12);
    EXPECT_NEAR(p.p.head<2>().norm(), 0, 1e-12);
    // Two tangents (the ellipses in x = y and x = -y), both directions each.
    EXPECT_EQ(p.tangents.size(), 4u);
    EXPECT_EQ(lines(p.tangents), 2);
    for (const Vec3& t : p.tangents) {
      EXPECT_NEAR(t[2], 0, 1e-9);
      EXPECT_NEAR(std::abs(t[0]), std::abs(t[1]), 1e-9);
    }
  }
  EXPECT_EQ(st.unresolved, 0);
}

TEST(CsgDegeneratePoints, QuadraticFormCases) {
  // Definite: a sphere touching a plane from one side -> no tangent.
  auto sphere = make_sphere(Vec3(0, 0, 0), 1);
  auto plane = make_plane(Vec3(0, 0, 1), Vec3(0, 0, 1));
  EXPECT_TRUE(degenerate_tangent_lines(*sphere, *plane, Vec3(0, 0, 1)).empty());
  // Semidefinite: a sphere inside a cylinder of the same radius -> one
  // tangent, along the circle of contact.
  auto cyl = make_cylinder(Vec3(0, 0, 0), Vec3(0, 0, 1), 1);
  auto t1 = degenerate_tangent_lines(*sphere, *cyl, Vec3(1, 0, 0));
  ASSERT_EQ(t1.size(), 1u);
  EXPECT_NEAR(std::abs(t1[0][1]), 1, 1e-9);
  // Indefinite: two crossing cylinders -> two tangents.
  auto cx = make_cylinder(Vec3(0, 0, 0), Vec3(1, 0, 0), 1);
  auto cy = make_cylinder(Vec3(0, 0, 0), Vec3(0, 1, 0), 1);
  auto t2 = degenerate_tangent_lines(*cx, *cy, Vec3(0, 0, 1));
  ASSERT_EQ(t2.size(), 2u);
  EXPECT_NEAR(std::abs(t2[0].dot(t2[1])), 0, 1e-9);
}

TEST(CsgDegeneratePoints, NoneWhereSurfacesCrossTransversally) {
  for (const char* f : {"p3_cubespheres.geo", "cube.geo", "cone.geo", "p1_cylsphere.geo"}) {
    Geometry g = example(f);
    EXPECT_EQ(find_degenerate_points(g, 0, {}, nullptr).size(), 0u) << f;
  }
}

TEST(CsgSpecialPointSet, PaperExampleWithTangents) {
  Geometry g = example("p3_cubespheres.geo");
  SpecialPoints sp = find_special_points(g);
  EXPECT_EQ(sp.count(SpecialPoint::Kind::Cross), 24);
  EXPECT_EQ(sp.count(SpecialPoint::Kind::Extremal), 24);
  EXPECT_EQ(sp.count(SpecialPoint::Kind::Degenerate), 0);
  EXPECT_EQ(sp.vertices.size(), 48u);
  for (const auto& p : sp.points) {
    if (p.kind == SpecialPoint::Kind::Cross) {
      // One edge leaves along each of the three surface pairs.
      EXPECT_EQ(p.tangents.size(), 3u) << p.p.transpose();
      EXPECT_TRUE(p.unconditional());
    } else {
      // An extremal point lies inside its edge: both directions.
      EXPECT_EQ(p.tangents.size(), 2u) << p.p.transpose();
      EXPECT_FALSE(p.unconditional());
      for (const Vec3& t : p.tangents) EXPECT_NEAR(t[p.direction], 0, 1e-9);
    }
  }
}

TEST(CsgSpecialPointSet, CubeCornersHaveThreeEdges) {
  Geometry g = example("cube.geo");
  SpecialPoints sp = find_special_points(g);
  ASSERT_EQ(sp.points.size(), 8u);
  for (const auto& p : sp.points) {
    ASSERT_EQ(p.tangents.size(), 3u);
    // The edges point into the cube along the axes.
    Vec3 sum = Vec3::Zero();
    for (const Vec3& t : p.tangents) sum += t;
    Vec3 inward = (Vec3(5, 5, 5) - p.p) / 5;
    EXPECT_NEAR((sum - inward).norm(), 0, 1e-9);
  }
}

TEST(CsgSpecialPointSet, SharedPositionsMerge) {
  // p2: the sphere's bottom point on the wedge edge is a crosspoint and
  // also z-extremal on two circles; all share one vertex.
  Geometry g = example("p2_tool.geo");
  SpecialPoints sp = find_special_points(g);
  EXPECT_EQ(sp.count(SpecialPoint::Kind::Cross), 4);
  EXPECT_LT(sp.vertices.size(), sp.points.size());
  for (const auto& p : sp.points) EXPECT_LT((sp.vertices[p.vertex] - p.p).norm(), 1e-9);
}

TEST(CsgSpecialPointSet, ReportJson) {
  Geometry g = example("p3_cubespheres.geo");
  std::string j = special_points_json(find_special_points(g));
  EXPECT_NE(j.find("\"special_points\": {\"crosspoints\": 24, \"extremal_points\": 24, "
                   "\"degenerate_points\": 0}"),
            std::string::npos)
      << j;
  EXPECT_NE(j.find("\"boxes_per_level\": {\"crosspoints\": [1, "), std::string::npos) << j;
}

TEST(CsgDegeneratePoints, PlaneTouchingSphereIsIsolated) {
  // The plane z = 10 touches the sphere at its top: a degenerated point
  // with a definite form C, so no edge leaves it.
  Geometry g = parse_string(
      "algebraic3d\nsolid s = sphere (0, 0, 0; 10) and plane (0, 0, 10; 0, 0, 1)"
      " and plane (0, 0, -5; 0, 0, -1);\ntlo s;\n",
      "touch.geo");
  auto pts = find_degenerate_points(g, 0, {}, nullptr);
  ASSERT_EQ(pts.size(), 1u);
  EXPECT_LT((pts[0].p - Vec3(0, 0, 10)).norm(), 1e-12);
  EXPECT_TRUE(pts[0].tangents.empty());
}

TEST(CsgDegeneratePoints, TouchingAlongACurveIsGivenUp) {
  // A sphere inside a cylinder of the same radius touches it along a
  // circle: not isolated (section 3.1.2); the search stops at the box limit.
  Geometry g = parse_string(
      "algebraic3d\nsolid s = cylinder (0, 0, -1; 0, 0, 1; 10) and sphere (0, 0, 0; 10);\ntlo s;\n",
      "circle.geo");
  SpecialPointOptions opt;
  opt.max_boxes_per_level = 2000;
  BisectionStats st;
  find_degenerate_points(g, 0, opt, &st);
  EXPECT_TRUE(st.truncated);
  for (long n : st.boxes_per_level) EXPECT_LE(n, 2000);
}
