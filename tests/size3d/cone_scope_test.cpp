// --curvature-scope surface on circular cones (issue 20): a cone whose
// curvature over its face varies by more than 2x keeps the pointwise rule
// (Netgen's tutorial cone), a nearly cylindrical one takes its largest
// curvature's radius rule on all of it, like an elliptic cylinder.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "csg/parse.h"
#include "edges/edge.h"
#include "size3d/size_field3d.h"

namespace {

// A cone along x from radius 1 at x = 0 to radius r1 at x = 3, between planes.
mg::csg::Geometry cone(double r1) {
  return mg::csg::parse_string("algebraic3d\nsolid c = cone (0, 0, 0; 1; 3, 0, 0; " + std::to_string(r1) +
                                   ")\n and plane (0, 0, 0; -1, 0, 0) and plane (3, 0, 0; 1, 0, 0);\ntlo c;\n",
                               "cone.geo");
}

// h on the cone's face at x (on the generator in the xy plane), both scopes.
void h_both(const mg::csg::Geometry& g, double maxh, double x, double r1, double* surface, double* point) {
  const mg::edges::EdgeSet es;
  mg::size3d::SizeOptions opt;
  opt.maxh = maxh;
  const mg::size3d::SizeField3d fs(g, es, opt);
  opt.surface_curvature = false;
  const mg::size3d::SizeField3d fp(g, es, opt);
  const mg::csg::Vec3 p(x, 1 + (r1 - 1) * x / 3, 0);
  int s = -1;
  for (int k = 0; k < g.num_surfaces(); ++k)
    if (std::abs(g.surface(k).value(p)) < 1e-9 && g.surface(k).hessian_bound(mg::csg::Box(p, p)) > 0) s = k;
  ASSERT_GE(s, 0);
  *surface = fs.h_on_face(p, s, 1, 0);
  *point = fp.h_on_face(p, s, 1, 0);
}

}  // namespace

TEST(ConeCurvatureScope, TaperedConeKeepsThePointwiseRule) {
  // Netgen's tutorial cone (radius 1 to 0.1) at h 0.15: near the wide end
  // the chordal rule's ~0.146, not the small end's radius rule (~0.05).
  double hs = 0, hp = 0;
  h_both(cone(0.1), 0.15, 0.5, 0.1, &hs, &hp);
  EXPECT_EQ(hs, hp);
  EXPECT_GT(hs, 0.12);
}

TEST(ConeCurvatureScope, NearlyCylindricalConeTakesItsLargestCurvature) {
  // Radius 1 to 0.7 (within 2x) at h 1: the radius rule at the narrow end,
  // 0.7 / (2 cos(alpha)) ~ 0.35, everywhere; pointwise ~0.39 (chordal) at x 0.5.
  double hs = 0, hp = 0;
  h_both(cone(0.7), 1, 0.5, 0.7, &hs, &hp);
  EXPECT_LT(hs, 0.95 * hp) << hs << " " << hp;
  EXPECT_NEAR(hs, 0.7 / (2 * std::cos(std::atan(0.1))), 0.01);
}

namespace {

// h on the lateral face at p, with SizeOptions::curvature_reach `reach`.
double h_reach(const mg::csg::Geometry& g, double maxh, const mg::csg::Vec3& p, double reach) {
  const mg::edges::EdgeSet es;
  mg::size3d::SizeOptions opt;
  opt.maxh = maxh;
  opt.curvature_reach = reach;
  const mg::size3d::SizeField3d f(g, es, opt);
  for (int k = 0; k < g.num_surfaces(); ++k)
    if (std::abs(g.surface(k).value(p)) < 1e-9 && g.surface(k).hessian_bound(mg::csg::Box(p, p)) > 0)
      return f.h_on_face(p, k, 1, 0);
  ADD_FAILURE() << "no curved surface through the point";
  return 0;
}

}  // namespace

TEST(ConeCurvatureScope, RulesTakeTheCurvatureAtAnEdgesMiddle) {
  // Issue 20: on the tutorial cone at x 2.5 (r 0.25) the curvature
  // cos(alpha) / r grows along the generator by cos sin / r^2; the chordal
  // rule h = sqrt(8 delta / kappa) (delta 0.02 * 0.15) takes kappa + h0/2
  // times that, h0 the rule's h at kappa itself.
  const double r = 0.25, ca = std::cos(std::atan(0.3)), sa = std::sin(std::atan(0.3));
  const mg::csg::Vec3 p(2.5, r, 0);
  const double delta = 0.02 * 0.15, kappa = ca / r, h0 = std::sqrt(8 * delta / kappa);
  const double k_edge = kappa + 0.5 * h0 * ca * sa / (r * r);
  EXPECT_NEAR(h_reach(cone(0.1), 0.15, p, 0), h0, 1e-9);
  const double h = h_reach(cone(0.1), 0.15, p, 0.5);
  EXPECT_NEAR(h, std::sqrt(8 * delta / k_edge), 2e-3 * h);
  EXPECT_LT(h, 0.985 * h0);  // 2 % finer here
}

TEST(ConeCurvatureScope, ConstantCurvatureKeepsItsH) {
  // A cylinder's curvature is the same everywhere: the reach changes nothing
  // (not even by rounding: the shipped cylinders' meshes stay the same).
  const mg::csg::Geometry g = mg::csg::parse_string(
      "algebraic3d\nsolid c = cylinder (0, 0, 0; 3, 0, 0; 0.5)\n and plane (0, 0, 0; -1, 0, 0) and plane (3, 0, 0; "
      "1, 0, 0);\ntlo c;\n",
      "cyl.geo");
  const mg::csg::Vec3 p(1.3, 0.5 * std::cos(0.7), 0.5 * std::sin(0.7));
  EXPECT_EQ(h_reach(g, 0.15, p, 0.5), h_reach(g, 0.15, p, 0));
}
