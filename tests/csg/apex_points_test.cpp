// A cone's apex as a special point (section 3, issue 19): the singular
// point of the surface (grad f = 0) is found when the cone bounds the solid
// there, and not when the solid ends before it (a truncated cone).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>
#include <string>

#include "csg/parse.h"
#include "csg/special_points.h"

using namespace mg::csg;

namespace {

long apexes(const SpecialPoints& sp) { return sp.count(SpecialPoint::Kind::Apex); }

TEST(ApexPoints, ConeSurfaceKnowsItsApexAndTangentCone) {
  const auto c = make_cone(Vec3(0, 0, 0), 0.5, Vec3(0, 0, 2), 0.25);  // apex at z = 4
  ASSERT_EQ(c->apexes().size(), 1u);
  const Surface::Apex a = c->apexes()[0];
  EXPECT_LT((a.p - Vec3(0, 0, 4)).norm(), 1e-12);
  EXPECT_NEAR(a.half_angle, std::atan(0.125), 1e-12);
  EXPECT_LT(c->gradient(a.p).norm(), 1e-12);  // singular: no normal there
  for (int side : {1, -1})
    for (double phi : {0.0, 1.0, 4.0}) {
      const Vec3 x = apex_generator_point(a, side, 0.7, phi);
      EXPECT_NEAR(c->value(x), 0, 1e-12);      // the generators lie on the cone
      EXPECT_NEAR((x - a.p).norm(), 0.7, 1e-12);
    }
  EXPECT_TRUE(make_cylinder(Vec3(0, 0, 0), Vec3(0, 0, 1), 1)->apexes().empty());
}

TEST(ApexPoints, FoundOnTheBoundaryOnly) {
  const std::string dir = std::string(MESHER_SOURCE_DIR);
  const SpecialPoints tip = find_special_points(parse_file(dir + "/tests/hostile/degenerate/sharp_cone_tip.geo"));
  ASSERT_EQ(apexes(tip), 1);
  for (const SpecialPoint& p : tip.points)
    if (p.kind == SpecialPoint::Kind::Apex) {
      EXPECT_LT((p.p - Vec3(0, 0, 1)).norm(), 1e-12);
      EXPECT_EQ(p.surfaces[1], -1);
      EXPECT_TRUE(p.unconditional());
      EXPECT_LT((tip.vertices[p.vertex] - p.p).norm(), 1e-12);
    }
  // The truncated cone (radii 10 and 4, apex at z = 20 beyond the plane z = 12).
  EXPECT_EQ(apexes(find_special_points(parse_file(dir + "/examples/csg/cone.geo"))), 0);
  // The tip cut off by a ball: the apex is outside the solid.
  EXPECT_EQ(apexes(find_special_points(parse_file(dir + "/tests/hostile/degenerate/cone_tip_cut_by_sphere.geo"))), 0);
  // Both nappes of a double cone in one solid: one apex point (the faces
  // stage reports it as not manifold).
  EXPECT_EQ(apexes(find_special_points(parse_file(dir + "/tests/hostile/degenerate/cones_touching_at_tips.geo"))), 1);
}

// revolution's cone tips (a line reaching the axis at an angle): the two
// ends of revolution_cone.geo, axis (0, 0, 0) towards (1, 2, 2), tips at
// lengths 0 and 3 along it; the solid inside the first cone and outside
// the second (its surface the complement, the same apex).
TEST(ApexPoints, RevolutionConeTips) {
  const std::string dir = std::string(MESHER_SOURCE_DIR);
  const Geometry g = parse_file(dir + "/examples/csg/language/revolution_cone.geo");
  const SpecialPoints sp = find_special_points(g);
  ASSERT_EQ(apexes(sp), 2);
  const Vec3 e = Vec3(1, 2, 2) / 3;
  std::vector<Vec3> at;
  for (const SpecialPoint& p : sp.points)
    if (p.kind == SpecialPoint::Kind::Apex) {
      at.push_back(p.p);
      Surface::Apex a;
      ASSERT_TRUE(apex_at(g.surface(p.surfaces[0]), p.p, 0, &a));
      EXPECT_NEAR(a.half_angle, M_PI / 4, 1e-12);
      EXPECT_LT(a.axis.cross(e).norm(), 1e-12);
      // The solid's side is negative: inside the first cone, outside the second.
      // (u, r) = (0.5, 0.1) by the first, (3.5, 0.8) by the second.
      const bool first = p.p.norm() < 1e-9;
      const Vec3 probe = p.p + 0.5 * e + (first ? 0.1 : 0.8) * Vec3(2, -1, 0).normalized();
      EXPECT_EQ(g.inside(g.tlos[0].node, probe), Tri::Yes) << probe.transpose();
      EXPECT_LT(g.surface(p.surfaces[0]).value(probe), 0) << probe.transpose();
    }
  ASSERT_EQ(at.size(), 2u);
  std::sort(at.begin(), at.end(), [](const Vec3& a, const Vec3& b) { return a.norm() < b.norm(); });
  EXPECT_LT(at[0].norm(), 1e-12);
  EXPECT_LT((at[1] - 3 * e).norm(), 1e-12);
}

// A spline reaching the axis at an angle (revolution_ogive.geo): a tip of
// no cone, its tangent cone of half angle atan(1 / 0.5) about z; found as
// a singular point at the origin.
TEST(ApexPoints, RevolutionSplineTip) {
  const std::string dir = std::string(MESHER_SOURCE_DIR);
  const Geometry g = parse_file(dir + "/examples/csg/language/revolution_ogive.geo");
  const SpecialPoints sp = find_special_points(g);
  ASSERT_EQ(apexes(sp), 1);
  for (const SpecialPoint& p : sp.points)
    if (p.kind == SpecialPoint::Kind::Apex) {
      EXPECT_LT(p.p.norm(), 1e-12);
      Surface::Apex a;
      ASSERT_TRUE(apex_at(g.surface(p.surfaces[0]), p.p, 0, &a));
      EXPECT_NEAR(a.half_angle, std::atan(2.0), 1e-12);
      EXPECT_LT(a.axis.cross(Vec3::UnitZ()).norm(), 1e-12);
      // The generators of the tangent cone leave the surface to second order.
      for (double r : {1e-2, 1e-3}) {
        const Vec3 x = apex_generator_point(a, 1, r, 0.7);
        EXPECT_LT(std::abs(g.surface(p.surfaces[0]).value(x)), 10 * r * r) << r;
      }
    }
}

// One spline with a tip on the axis at both ends (revolution_lens.geo: the
// arc from (0, 0) over (1, 1) to (2, 0), axis (0, 0, 0) towards (1, 2, 2)):
// one surface with two apexes, both special points, each with the tangent
// cone of its end (45 degrees, opening towards the other tip).
TEST(ApexPoints, RevolutionLensTwoTipsOneSurface) {
  const std::string dir = std::string(MESHER_SOURCE_DIR);
  const Geometry g = parse_file(dir + "/examples/csg/language/revolution_lens.geo");
  const Vec3 e = Vec3(1, 2, 2) / 3;
  const SpecialPoints sp = find_special_points(g);
  ASSERT_EQ(apexes(sp), 2);
  std::vector<Vec3> at;
  int surface = -1;
  for (const SpecialPoint& p : sp.points)
    if (p.kind == SpecialPoint::Kind::Apex) {
      at.push_back(p.p);
      if (surface < 0) surface = p.surfaces[0];
      EXPECT_EQ(p.surfaces[0], surface);  // one surface
      EXPECT_TRUE(p.unconditional());
      Surface::Apex a;
      ASSERT_TRUE(apex_at(g.surface(p.surfaces[0]), p.p, 0, &a));
      EXPECT_NEAR(a.half_angle, M_PI / 4, 1e-12);
      EXPECT_LT(a.axis.cross(e).norm(), 1e-12);
      // The nappe towards the other tip lies on the surface to second order,
      // and half way to the axis is the solid's inside (negative there).
      const int side = (p.p.norm() < 1e-9) == (a.axis.dot(e) > 0) ? 1 : -1;
      Surface::Apex half = a;
      half.half_angle = a.half_angle / 2;
      for (double r : {1e-2, 1e-3}) {
        const Vec3 x = apex_generator_point(a, side, r, 0.7);
        EXPECT_LT(std::abs(g.surface(p.surfaces[0]).value(x)), 10 * r * r) << r;
        const Vec3 in = apex_generator_point(half, side, r, 0.7);
        EXPECT_EQ(g.inside(g.tlos[0].node, in), Tri::Yes) << r;
        EXPECT_LT(g.surface(p.surfaces[0]).value(in), 0) << r;
      }
    }
  ASSERT_EQ(at.size(), 2u);
  EXPECT_EQ(g.surface(surface).apexes().size(), 2u);
  std::sort(at.begin(), at.end(), [](const Vec3& a, const Vec3& b) { return a.norm() < b.norm(); });
  EXPECT_LT(at[0].norm(), 1e-12);
  EXPECT_LT((at[1] - 2 * e).norm(), 1e-12);
}

}  // namespace

// A chain of tangent segments reaching the axis at an angle
// (revolution_bullet.geo: a cylinder running into an ogive spline to the
// tip (4, 0), about x): the chain's one surface has the tip as its apex, a
// special point, with the tangent cone of the spline's tangent there
// (atan(2)), its nappe towards the solid on the surface to second order.
TEST(ApexPoints, RevolutionChainTip) {
  const std::string dir = std::string(MESHER_SOURCE_DIR);
  const Geometry g = parse_file(dir + "/examples/csg/language/revolution_bullet.geo");
  const SpecialPoints sp = find_special_points(g);
  ASSERT_EQ(apexes(sp), 1);
  for (const SpecialPoint& p : sp.points)
    if (p.kind == SpecialPoint::Kind::Apex) {
      EXPECT_LT((p.p - Vec3(4, 0, 0)).norm(), 1e-12);
      const Surface& s = g.surface(p.surfaces[0]);
      EXPECT_NE(s.describe().find("joined tangentially"), std::string::npos) << s.describe();
      Surface::Apex a;
      ASSERT_TRUE(apex_at(s, p.p, 0, &a));
      EXPECT_NEAR(a.half_angle, std::atan(2.0), 1e-12);
      EXPECT_LT(a.axis.cross(Vec3::UnitX()).norm(), 1e-12);
      const int side = a.axis.x() > 0 ? -1 : 1;  // the nappe towards x < 4
      Surface::Apex half = a;
      half.half_angle = a.half_angle / 2;
      for (double r : {1e-2, 1e-3}) {
        EXPECT_LT(std::abs(s.value(apex_generator_point(a, side, r, 0.7))), 10 * r * r) << r;
        const Vec3 in = apex_generator_point(half, side, r, 0.7);
        EXPECT_EQ(g.inside(g.tlos[0].node, in), Tri::Yes) << r;
        EXPECT_LT(s.value(in), 0) << r;
      }
    }
}
