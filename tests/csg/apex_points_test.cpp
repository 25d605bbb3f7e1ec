// A cone's apex as a special point (section 3, issue 19): the singular
// point of the surface (grad f = 0) is found when the cone bounds the solid
// there, and not when the solid ends before it (a truncated cone).
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "csg/parse.h"
#include "csg/special_points.h"

using namespace mg::csg;

namespace {

long apexes(const SpecialPoints& sp) { return sp.count(SpecialPoint::Kind::Apex); }

TEST(ApexPoints, ConeSurfaceKnowsItsApexAndTangentCone) {
  const auto c = make_cone(Vec3(0, 0, 0), 0.5, Vec3(0, 0, 2), 0.25);  // apex at z = 4
  Surface::Apex a;
  ASSERT_TRUE(c->apex(&a));
  EXPECT_LT((a.p - Vec3(0, 0, 4)).norm(), 1e-12);
  EXPECT_NEAR(a.half_angle, std::atan(0.125), 1e-12);
  EXPECT_LT(c->gradient(a.p).norm(), 1e-12);  // singular: no normal there
  for (int side : {1, -1})
    for (double phi : {0.0, 1.0, 4.0}) {
      const Vec3 x = apex_generator_point(a, side, 0.7, phi);
      EXPECT_NEAR(c->value(x), 0, 1e-12);      // the generators lie on the cone
      EXPECT_NEAR((x - a.p).norm(), 0.7, 1e-12);
    }
  EXPECT_FALSE(make_cylinder(Vec3(0, 0, 0), Vec3(0, 0, 1), 1)->apex(&a));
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

}  // namespace
