// classify_quadric (csg/round_quadric.h), what identify closesurfaces reads
// its two surfaces as: cones from their quadric coefficients whatever
// their apex, axis and inside, tori from Surface::torus, ellipsoids, and a
// surface of none of the kinds (an elliptic cone).
#include <gtest/gtest.h>

#include <cmath>

#include "csg/round_quadric.h"

using namespace mg::csg;

namespace {

const double kPi = 3.14159265358979323846;

// The axis up to sign.
void expect_axis(const Vec3& got, const Vec3& want) {
  EXPECT_LT(got.cross(want.normalized()).norm(), 1e-9) << got.transpose() << " against " << want.transpose();
}

}  // namespace

TEST(RoundQuadric, ConeApexAxisAndHalfAngle) {
  // Radius 1 at z = 0, 2 at z = 1: apex (0, 0, -1), 45 degrees.
  const RoundQuadric a = classify_quadric(*make_cone(Vec3(0, 0, 0), 1, Vec3(0, 0, 1), 2));
  ASSERT_EQ(a.kind, RoundQuadric::Kind::Cone);
  EXPECT_LT((a.centre - Vec3(0, 0, -1)).norm(), 1e-9);
  expect_axis(a.axis, Vec3::UnitZ());
  EXPECT_NEAR(a.half_angle, kPi / 4, 1e-9);
  // Off the origin, slanted, narrowing along its axis (radius 3 at a, 1
  // at b): the apex at a + 1.5 (b - a), half-angle atan(2 / |b - a|).
  const Vec3 pa(1, -2, 0.5), pb(2, 0, 2.5);
  const double len = (pb - pa).norm();
  const RoundQuadric b = classify_quadric(*make_cone(pa, 3, pb, 1));
  ASSERT_EQ(b.kind, RoundQuadric::Kind::Cone);
  EXPECT_LT((b.centre - (pa + 1.5 * (pb - pa))).norm(), 1e-8);
  expect_axis(b.axis, pb - pa);
  EXPECT_NEAR(b.half_angle, std::atan(2 / len), 1e-9);
  // A cone with its apex given (radius 0) and a circular elliptic cone.
  const RoundQuadric c = classify_quadric(*make_cone(Vec3(0, 0, 3), 0, Vec3(0, 0, 1), 2));
  ASSERT_EQ(c.kind, RoundQuadric::Kind::Cone);
  EXPECT_LT((c.centre - Vec3(0, 0, 3)).norm(), 1e-9);
  const RoundQuadric d =
      classify_quadric(*make_elliptic_cone(Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), 1, 0.5));
  ASSERT_EQ(d.kind, RoundQuadric::Kind::Cone);
  EXPECT_LT((d.centre - Vec3(0, 0, 2)).norm(), 1e-9);
  EXPECT_NEAR(d.half_angle, std::atan(0.5), 1e-9);
}

TEST(RoundQuadric, TorusAndOthers) {
  const RoundQuadric t = classify_quadric(*make_torus(Vec3(1, 2, 3), Vec3(0, 1, 1), 2, 0.5));
  ASSERT_EQ(t.kind, RoundQuadric::Kind::Torus);
  EXPECT_LT((t.centre - Vec3(1, 2, 3)).norm(), 1e-12);
  expect_axis(t.axis, Vec3(0, 1, 1));
  EXPECT_DOUBLE_EQ(t.major, 2);
  EXPECT_DOUBLE_EQ(t.radius, 0.5);
  // An elliptic cone with unequal axes: none of the kinds. An ellipsoid,
  // slanted and off the origin: its centre; one of revolution too.
  EXPECT_EQ(classify_quadric(*make_elliptic_cone(Vec3(0, 0, 0), Vec3(2, 0, 0), Vec3(0, 1, 0), 1, 0.5)).kind,
            RoundQuadric::Kind::Other);
  const RoundQuadric e =
      classify_quadric(*make_ellipsoid(Vec3(1, -1, 2), Vec3(1, 1, 0), Vec3(-1.2, 1.2, 0), Vec3(0, 0, 1.4)));
  ASSERT_EQ(e.kind, RoundQuadric::Kind::Ellipsoid);
  EXPECT_LT((e.centre - Vec3(1, -1, 2)).norm(), 1e-9);
  EXPECT_EQ(classify_quadric(*make_ellipsoid(Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 2))).kind,
            RoundQuadric::Kind::Ellipsoid);
  // Still the old kinds.
  EXPECT_EQ(classify_quadric(*make_sphere(Vec3(1, 0, 0), 2)).kind, RoundQuadric::Kind::Sphere);
  EXPECT_EQ(classify_quadric(*make_cylinder(Vec3(0, 0, 0), Vec3(1, 1, 0), 2)).kind, RoundQuadric::Kind::Cylinder);
}
