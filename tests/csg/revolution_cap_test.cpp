// A spline reaching a revolution's axis at a right angle without being
// symmetric about it (csg/revolution_cap.h): its surface is the graph
// u = u0 + psi(r), smooth on the axis to second order. Checked against the
// curve itself, finite differences, and its own bounds.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "csg/parse.h"
#include "csg/revolution.h"

using namespace mg::csg;

namespace {

// examples/csg/language/revolution_ridge.geo: two tilted caps about z, at
// z = 0 (control point (0, 1.2)) and z = 4 (control point (4, 1.4)).
const std::string kSpindle =
    "algebraic3d\ncurve2d top = (6; 0, 0; 0, 1.2; 1, 2; 3, 2; 4, 1.4; 4, 0;\n"
    "                3; 3, 1, 2, 3; 2, 3, 4; 3, 4, 5, 6);\n"
    "solid s = revolution (0, 0, 0; 0, 0, 1; top);\ntlo s;\n";

// The point at axial u, radius r, angle phi about z.
Vec3 at(double u, double r, double phi) { return Vec3(r * std::cos(phi), r * std::sin(phi), u); }

Vec3 fd_gradient(const Surface& s, const Vec3& x, double h) {
  Vec3 g;
  for (int k = 0; k < 3; ++k) {
    Vec3 d = Vec3::Zero();
    d[k] = h;
    g[k] = (s.value(x + d) - s.value(x - d)) / (2 * h);
  }
  return g;
}

Mat3 fd_hessian(const Surface& s, const Vec3& x, double h) {
  Mat3 H;
  for (int k = 0; k < 3; ++k) {
    Vec3 d = Vec3::Zero();
    d[k] = h;
    H.col(k) = (s.gradient(x + d) - s.gradient(x - d)) / (2 * h);
  }
  return H;
}

}  // namespace

TEST(RevolutionCap, ZeroOnTheSplineAndSmoothAtTheAxis) {
  const Geometry g = parse_string(kSpindle, "t.geo");
  ASSERT_EQ(g.revolutions.size(), 1u);
  const Revolution& rv = g.revolutions[0];
  for (size_t k : {size_t(0), size_t(2)}) {
    const CurveSegment& seg = rv.curve.segments[k];
    const Surface& s = g.surface(rv.surface[k]);
    EXPECT_FALSE(s.is_quadric());
    EXPECT_NE(s.describe().find("cap"), std::string::npos) << s.describe();
    // The spline turned about the axis is the zero set (to rounding).
    for (double t : {0.0, 0.01, 0.2, 0.5, 0.8, 1.0}) {
      const Vec2 p = seg.eval(t);
      for (double phi : {0.0, 1.0, 2.5, 4.0}) EXPECT_NEAR(s.value(at(p[0], p[1], phi)), 0, 1e-12) << k << " " << t;
    }
    const double u0 = seg.p[k == 0 ? 0 : 2][0];
    // On the axis the gradient is along it, unit, and the same from every
    // side at small radii (the conic's g(u, |q|) jumps there by its term
    // c (u - u0) r: not smooth off the surface).
    for (double du : {0.0, 0.3, -0.3}) {
      const Vec3 g0 = s.gradient(at(u0 + du, 0, 0));
      EXPECT_NEAR(std::abs(g0.z()), 1, 1e-12);
      EXPECT_NEAR(g0.head<2>().norm(), 0, 1e-12);
      for (double phi : {0.0, 2.0, M_PI}) {
        const Vec3 gx = s.gradient(at(u0 + du, 1e-7, phi));
        EXPECT_LT((gx - g0).norm(), 1e-6) << k << " " << du << " " << phi;
        EXPECT_LT((s.hessian(at(u0 + du, 1e-7, phi)) - s.hessian(at(u0 + du, 0, 0))).norm(), 1e-5);
      }
    }
    // Gradient and Hessian against central differences near the apex, on
    // and off the surface, across the axis too (points at r below the step).
    for (double du : {0.0, 0.05, -0.05, 0.2})
      for (double r : {0.0, 1e-4, 0.05, 0.3, 0.9})
        for (double phi : {0.3, 2.0}) {
          const Vec3 x = at(u0 + du, r, phi);
          EXPECT_LT((s.gradient(x) - fd_gradient(s, x, 1e-5)).norm(), 1e-6) << k << " " << du << " " << r;
          EXPECT_LT((s.hessian(x) - fd_hessian(s, x, 1e-5)).norm(), 1e-4) << k << " " << du << " " << r;
        }
    // Its bounds hold on samples of a box around the apex: the Hessian's
    // norm, and the distance bound below the distance to sampled surface
    // points.
    Box b;
    b.lo = Vec3(-0.5, -0.5, u0 - 0.5);
    b.hi = Vec3(0.5, 0.5, u0 + 0.5);
    const double hb = s.hessian_bound(b), tb = s.third_bound(b);
    EXPECT_LT(hb, 1e3);  // finite at the axis
    EXPECT_LT(tb, 1e3);
    for (int i = 0; i < 200; ++i) {
      const Vec3 x = b.lo + (b.hi - b.lo).cwiseProduct(Vec3(std::fmod(i * 0.618034, 1.0),
                                                            std::fmod(i * 0.414214, 1.0), std::fmod(i * 0.732051, 1.0)));
      Eigen::SelfAdjointEigenSolver<Mat3> es(s.hessian(x));
      EXPECT_LE(es.eigenvalues().cwiseAbs().maxCoeff(), hb);
      // The third derivative: the Hessian's change along a step, within
      // the bound (Frobenius norm over sqrt 3 <= spectral per direction).
      const Vec3 v = Vec3(1, -2, 0.5).normalized() * 1e-4;
      if (((x + v) - b.lo).minCoeff() >= 0 && (b.hi - (x + v)).minCoeff() >= 0)
        EXPECT_LE((s.hessian(x + v) - s.hessian(x)).norm() / std::sqrt(3.0) / 1e-4, tb);
      const double d = s.distance_bound(x);
      EXPECT_EQ(d > 0, s.value(x) > 0);
      for (int j = 0; j <= 100; ++j) {
        const Vec2 p = seg.eval(j / 100.0);
        for (double phi : {0.0, 0.5, 1.0, 1.5, 2.0, 2.5, 3.0, 3.5, 4.0, 4.5, 5.0, 5.5, 6.0})
          EXPECT_LE(std::abs(d), (at(p[0], p[1], phi) - x).norm() + 1e-12);
      }
    }
  }
}

TEST(RevolutionCap, InsideOnTheSolidsSide) {
  const Geometry g = parse_string(kSpindle, "t.geo");
  const Revolution& rv = g.revolutions[0];
  const Surface& bottom = g.surface(rv.surface[0]);
  const Surface& top = g.surface(rv.surface[2]);
  const int t = g.tlos[0].node;
  // Along the axis just inside and just outside each apex.
  for (double phi : {0.0, 1.0}) {
    EXPECT_EQ(g.inside(t, at(0.01, 0, phi)), Tri::Yes);
    EXPECT_EQ(g.inside(t, at(-0.01, 0, phi)), Tri::No);
    EXPECT_EQ(g.inside(t, at(3.99, 0, phi)), Tri::Yes);
    EXPECT_EQ(g.inside(t, at(4.01, 0, phi)), Tri::No);
    // The surfaces are negative on the solid's side next to their segments
    // (or flipped alike, as the node lists them).
    EXPECT_LT(bottom.value(at(0.01, 0.2, phi)) * bottom.value(at(-0.01, 0.2, phi)), 0);
    EXPECT_LT(top.value(at(3.99, 0.2, phi)) * top.value(at(4.01, 0.2, phi)), 0);
  }
  // The bottom spline passes r = 1 at u = 0.21: (0.3, 1) inside, (0.12, 1)
  // outside, the cap's sign changing between them, at opposite angles.
  for (double phi : {0.7, 0.7 + M_PI}) {
    EXPECT_EQ(g.inside(t, at(0.3, 1.0, phi)), Tri::Yes);
    EXPECT_EQ(g.inside(t, at(0.12, 1.0, phi)), Tri::No);
    EXPECT_LT(bottom.value(at(0.3, 1.0, phi)) * bottom.value(at(0.12, 1.0, phi)), 0);
  }
}
