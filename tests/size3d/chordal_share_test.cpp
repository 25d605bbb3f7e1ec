// The chordal rule's share of the curvature (size_field3d.cpp, chord_share):
// on a surface curved one way only (a cylinder) a mesh edge's sag, averaged
// over its directions, is half a sphere's of the same radius, so the rule
// takes half the curvature there; a sphere keeps the full one; the radius
// rule keeps the largest curvature on both.
#include <gtest/gtest.h>

#include <cmath>

#include "csg/parse.h"
#include "edges/edge.h"
#include "size3d/size_field3d.h"

namespace {

// h on the face of the one curved surface of `src` through p, at global h maxh.
double face_h(const char* src, double maxh, const mg::csg::Vec3& p) {
  const mg::csg::Geometry g = mg::csg::parse_string(src, "share.geo");
  const mg::edges::EdgeSet es;
  mg::size3d::SizeOptions opt;
  opt.maxh = maxh;
  const mg::size3d::SizeField3d f(g, es, opt);
  for (int k = 0; k < g.num_surfaces(); ++k)
    if (std::abs(g.surface(k).value(p)) < 1e-9 && g.surface(k).hessian_bound(mg::csg::Box(p, p)) > 0)
      return f.h_on_face(p, k, 1, 0);
  ADD_FAILURE() << "no curved surface through the point";
  return 0;
}

constexpr double kR = 2, kH = 1, kDelta = 0.02 * kH;  // radius, global h, the chordal sag bound

}  // namespace

TEST(ChordalShare, CylinderTakesHalfItsCurvature) {
  // Radius 2 at h 1: the radius rule allows 1, the chordal rule
  // sqrt(8 delta / (1 / (2 R))) = 0.8 (at the full curvature 0.566).
  const double h = face_h(
      "algebraic3d\nsolid c = cylinder (0, 0, 0; 6, 0, 0; 2)\n and plane (0, 0, 0; -1, 0, 0) and plane (6, 0, 0; 1, 0, "
      "0);\ntlo c;\n",
      kH, mg::csg::Vec3(3, kR * std::cos(0.4), kR * std::sin(0.4)));
  EXPECT_NEAR(h, std::sqrt(8 * kDelta * 2 * kR), 1e-6);
  EXPECT_GT(h, 1.3 * std::sqrt(8 * kDelta * kR));
}

TEST(ChordalShare, SphereKeepsItsCurvature) {
  const double h = face_h("algebraic3d\nsolid s = sphere (0, 0, 0; 2);\ntlo s;\n", kH,
                          mg::csg::Vec3(kR * std::cos(0.4), 0, kR * std::sin(0.4)));
  EXPECT_NEAR(h, std::sqrt(8 * kDelta * kR), 1e-6);
}

TEST(ChordalShare, RadiusRuleKeepsTheLargestCurvature) {
  // Radius 0.5 at h 1: chordal at half the curvature 0.4, the radius rule
  // at the full one 0.25 wins.
  const double h = face_h(
      "algebraic3d\nsolid c = cylinder (0, 0, 0; 6, 0, 0; 0.5)\n and plane (0, 0, 0; -1, 0, 0) and plane (6, 0, 0; 1, "
      "0, 0);\ntlo c;\n",
      kH, mg::csg::Vec3(3, 0.5 * std::cos(0.4), 0.5 * std::sin(0.4)));
  EXPECT_NEAR(h, 0.25, 1e-6);
}
