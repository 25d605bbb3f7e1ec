// SizeOptions::chordal_floor (issue 19): on a surface no edge lies on, the
// chordal rule asks for no less than chordal_floor times the radius rule's
// h (capped at the global h); a surface with edges keeps the chordal rule.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "csg/parse.h"
#include "csg/special_points.h"
#include "edges/find_edges.h"
#include "size3d/size_field3d.h"

namespace {

using mg::csg::Vec3;

struct Fields {
  mg::csg::Geometry g;
  mg::edges::EdgeSet es;
  double on = 0, off = 0;  // h_on_face at the probe, with the floor and without
};

// h on surface `surface`'s face at p (domain 1 inside, 0 outside), the
// edges found as the mesher finds them.
Fields probe(const std::string& text, double maxh, const Vec3& p, int surface) {
  Fields f;
  f.g = mg::csg::parse_string(text, "floor.geo");
  const mg::csg::SpecialPoints sp = mg::csg::find_special_points(f.g);
  mg::edges::EdgeOptions eo;
  eo.maxh = maxh;
  f.es = mg::edges::find_edges(f.g, sp, eo);
  mg::size3d::SizeOptions zo;
  zo.maxh = maxh;
  f.on = mg::size3d::SizeField3d(f.g, f.es, zo).h_on_face(p, surface, 1, 0);
  zo.chordal_floor = 0;
  f.off = mg::size3d::SizeField3d(f.g, f.es, zo).h_on_face(p, surface, 1, 0);
  return f;
}

}  // namespace

TEST(ChordalFloor, BallOfAFewHTakesTheFloorOfTheRadiusRule) {
  // Radius 2 at h 1: the radius rule 1 (2 / 2), the chordal rule
  // sqrt(8 * 2 * 0.02) = 0.566, the floor 0.8 * min(1, 1) = 0.8.
  const Fields f = probe("algebraic3d\nsolid b = sphere (0, 0, 0; 2);\ntlo b;\n", 1, Vec3(0, 0, 2), 0);
  EXPECT_TRUE(f.es.edges.empty());
  EXPECT_NEAR(f.off, std::sqrt(8 * 2 * 0.02), 1e-6);
  EXPECT_NEAR(f.on, 0.8, 1e-6);
}

TEST(ChordalFloor, LargeBallKeepsTheChordalRule) {
  // Radius 10 at h 1: the chordal rule sqrt(8 * 10 * 0.02) = 1.26 is over
  // h, so h everywhere, floor or not; radius 5: chordal 0.894 > 0.8, kept.
  for (double r : {10.0, 5.0}) {
    const Fields f = probe("algebraic3d\nsolid b = sphere (0, 0, 0; " + std::to_string(r) + ");\ntlo b;\n", 1,
                           Vec3(0, 0, r), 0);
    EXPECT_EQ(f.on, f.off) << r;
    EXPECT_NEAR(f.on, std::min(1.0, std::sqrt(8 * r * 0.02)), 1e-6) << r;
  }
}

TEST(ChordalFloor, SmallBallKeepsTheRadiusRule) {
  // Radius 1 at h 1: the radius rule 0.5, the chordal 0.4, the floor
  // 0.8 * 0.5 = 0.4; never above the radius rule.
  const Fields f = probe("algebraic3d\nsolid b = sphere (0, 0, 0; 1);\ntlo b;\n", 1, Vec3(0, 0, 1), 0);
  EXPECT_LE(f.on, 0.5 + 1e-9);
  EXPECT_GE(f.on, f.off);
}

TEST(ChordalFloor, SurfaceWithEdgesKeepsTheChordalRule) {
  // A cylinder of radius 2 between two planes at h 1: its two circles lie
  // on it, so the chordal rule stays (0.566), with or without the floor.
  const Fields f = probe(
      "algebraic3d\nsolid c = cylinder (0, 0, -3; 0, 0, 3; 2) and plane (0, 0, -3; 0, 0, -1) and plane (0, 0, 3; 0, "
      "0, 1);\ntlo c;\n",
      1, Vec3(2, 0, 0), 0);
  ASSERT_FALSE(f.es.edges.empty());
  EXPECT_EQ(f.on, f.off);
  EXPECT_LT(f.on, 0.6);
}

TEST(ChordalFloor, CavityInABallOfRandomSeed37) {
  // random_csg seed 37: a cavity of radius 2.108 near the wall of a ball of
  // radius 4.479 at h 1.42 (4.5x Netgen 6.2's tets with the chordal rule
  // alone, 3.0x with the floor). On the cavity's far side (no close surface there) the
  // radius rule is 1.054 and the chordal 0.692: the floor gives 0.843.
  const std::string geo =
      "algebraic3d\nsolid m = sphere (0, 0, 0; 4.479216) and not sphere (-1.282606, 1.886068, 0.292044; "
      "2.107804);\ntlo m;\n";
  const Vec3 c(-1.282606, 1.886068, 0.292044);
  const Vec3 far = c + 2.107804 * Vec3(1.282606, -1.886068, -0.292044).normalized();
  mg::csg::Geometry g = mg::csg::parse_string(geo, "s37.geo");
  int cavity = -1;
  for (int k = 0; k < g.num_surfaces(); ++k)
    if (std::abs(g.surface(k).value(far)) < 1e-6 * g.surface(k).gradient(far).norm()) cavity = k;
  ASSERT_GE(cavity, 0);
  const Fields f = probe(geo, 1.419792, far, cavity);
  EXPECT_NEAR(f.off, std::sqrt(8 * 2.107804 * 0.02 * 1.419792), 1e-3);
  EXPECT_NEAR(f.on, 0.8 * 2.107804 / 2, 1e-3);
}
