// Segments of a revolution's curve joined tangentially across different
// conics are one surface (csg/revolution_chain.h): the signed distance in
// the half plane to the chain, turned. Checked against the curve, finite
// differences, its own bounds, and the grouping of segments.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "csg/parse.h"
#include "csg/revolution.h"
#include "csg/revolution_chain.h"
#include "parse_errors.h"

using namespace mg::csg;
using mg::csg::test::error_of;

namespace {

// examples/csg/language/revolution_capsule.geo: a quarter circle from the
// axis, a line, a quarter circle back to the axis (spheres of radius 1
// about (0, 0, 1) and (0, 0, 3), a cylinder of radius 1 between).
const std::string kCapsule =
    "algebraic3d\ncurve2d half = (6; 0, 0; 0, 1; 1, 1; 3, 1; 4, 1; 4, 0;\n"
    "                3; 3, 1, 2, 3; 2, 3, 4; 3, 4, 5, 6);\n"
    "solid s = revolution (0, 0, 0; 0, 0, 1; half);\ntlo s;\n";

// A cylinder of radius 2, 0 <= z <= 3, its top rim rounded by a quarter
// circle of radius 0.5: the disc at z = 0 (a kink, an edge), then the
// cylinder, the torus and the top plane as one chain.
const std::string kRim =
    "algebraic3d\ncurve2d p = (6; 0, 0; 0, 2; 2.5, 2; 3, 2; 3, 1.5; 3, 0;\n"
    "                4; 2, 1, 2; 2, 2, 3; 3, 3, 4, 5; 2, 5, 6);\n"
    "solid s = revolution (0, 0, 0; 0, 0, 1; p);\ntlo s;\n";

// A bullet (examples/csg/language/revolution_bullet.geo about z): a disc,
// the cylinder of radius 1 to z = 2 running tangentially into an ogive
// spline of unequal legs to the tip (4, 0) on the axis, at atan(2) to it.
const std::string kBullet =
    "algebraic3d\ncurve2d p = (5; 0, 0; 0, 1; 2, 1; 3.5, 1; 4, 0; 3; 2, 1, 2; 2, 2, 3; 3, 3, 4, 5);\n"
    "solid s = revolution (0, 0, 0; 0, 0, 1; p);\ntlo s;\n";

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

TEST(RevolutionChain, GroupsTangentJointsOfDifferentConics) {
  std::string err;
  Curve2d c;
  // The capsule: all three segments, one chain.
  ASSERT_EQ(make_curve2d("c", {{6}, {0, 0}, {0, 1}, {1, 1}, {3, 1}, {4, 1}, {4, 0}, {3}, {3, 1, 2, 3}, {2, 3, 4},
                               {3, 4, 5, 6}},
                         &c),
            "");
  EXPECT_EQ(tangent_chains(c, false, &err), (std::vector<int>{0, 0, 0}));
  EXPECT_EQ(err, "");
  // The rim: the disc alone (a kink at (0, 2)), the rest one chain.
  ASSERT_EQ(make_curve2d("c", {{6}, {0, 0}, {0, 2}, {2.5, 2}, {3, 2}, {3, 1.5}, {3, 0}, {4}, {2, 1, 2}, {2, 2, 3},
                               {3, 3, 4, 5}, {2, 5, 6}},
                         &c),
            "");
  EXPECT_EQ(tangent_chains(c, false, &err), (std::vector<int>{-1, 0, 0, 0}));
  // Four quarter circles of one circle: one conic, no chain (one surface
  // already); revolution.geo's kinks: none.
  ASSERT_EQ(make_curve2d("c", {{8}, {1.5, 2}, {1.5, 2.5}, {2, 2.5}, {2.5, 2.5}, {2.5, 2}, {2.5, 1.5}, {2, 1.5},
                               {1.5, 1.5}, {4}, {3, 1, 2, 3}, {3, 3, 4, 5}, {3, 5, 6, 7}, {3, 7, 8, 1}},
                         &c),
            "");
  EXPECT_EQ(tangent_chains(c, false, &err), (std::vector<int>{-1, -1, -1, -1}));
  ASSERT_EQ(make_curve2d("c", {{5}, {0, 1}, {2, 1}, {2, 1.6}, {1.8, 2.6}, {0.6, 2.4}, {4}, {2, 1, 5}, {3, 5, 4, 3},
                               {2, 3, 2}, {2, 2, 1}},
                         &c),
            "");
  EXPECT_EQ(tangent_chains(c, false, &err), (std::vector<int>{-1, -1, -1, -1}));
}

TEST(RevolutionChain, OneSurfaceZeroOnTheCurveAndSmooth) {
  for (const std::string* src : {&kCapsule, &kRim}) {
    const Geometry g = parse_string(*src, "t.geo");
    ASSERT_EQ(g.revolutions.size(), 1u);
    const Revolution& rv = g.revolutions[0];
    const size_t n = rv.curve.segments.size();
    const int chain = rv.surface[n - 1];
    const Surface& s = g.surface(chain);
    EXPECT_FALSE(s.is_quadric());
    EXPECT_NE(s.describe().find("joined tangentially"), std::string::npos) << s.describe();
    for (size_t k = n == 3 ? 0 : 1; k < n; ++k) {
      EXPECT_EQ(rv.surface[k], chain);
      const CurveSegment& seg = rv.curve.segments[k];
      for (double t : {0.0, 0.1, 0.5, 0.9, 1.0}) {
        const Vec2 p = seg.eval(t);
        for (double phi : {0.0, 1.0, 4.0}) EXPECT_NEAR(s.value(at(p[0], p[1], phi)), 0, 1e-12) << k << " " << t;
      }
    }
    // Negative inside (clockwise curves, as the node lists its surfaces).
    const int t = g.tlos[0].node;
    for (const auto& [u, r] : {std::pair<double, double>{2, 0.9}, {0.1, 0.3}, {2.9, 1.9}}) {
      const Vec3 x = at(u, r, 0.4);
      EXPECT_EQ(g.inside(t, x) == Tri::Yes, s.value(x) < 0) << u << " " << r;
    }
    // Gradient and Hessian against central differences near the surface,
    // across the joints' circles (C1 there: the gradient only) and on the
    // axis at the capsule's ends (the spheres, smooth there).
    for (size_t k = n == 3 ? 0 : 1; k < n; ++k) {
      const CurveSegment& seg = rv.curve.segments[k];
      for (double tt : {0.0, 0.3, 0.7})
        for (double off : {0.0, 0.05, -0.1}) {
          const Vec2 p = seg.eval(tt), d = seg.tangent(tt).normalized();
          const Vec2 q = p + off * Vec2(d[1], -d[0]);
          const Vec3 x = at(q[0], q[1], 0.7);
          EXPECT_NEAR(s.gradient(x).norm(), 1, 1e-9);
          EXPECT_LT((s.gradient(x) - fd_gradient(s, x, 1e-6)).norm(), 1e-6) << k << " " << tt << " " << off;
          if (tt > 0 && q[1] > 1e-3) {
            EXPECT_LT((s.hessian(x) - fd_hessian(s, x, 1e-6)).norm(), 1e-4) << k << " " << tt << " " << off;
          }
        }
    }
    // Its bounds hold on samples of a box about a joint's circle and (the
    // capsule) about its end on the axis, a sphere's pole: the Hessian's
    // norm; the distance bound below the distance to the curve.
    std::vector<Vec3> centres{at(rv.curve.segments[1].p[2][0], rv.curve.segments[1].p[2][1], 0)};
    if (n == 3) centres.push_back(at(0, 0, 0));
    for (const Vec3& centre : centres) {
      Box b;
      b.lo = centre - Vec3::Constant(0.08);
      b.hi = centre + Vec3::Constant(0.08);
      const double hb = s.hessian_bound(b);
      EXPECT_LT(hb, 1e3);
      for (int i = 0; i < 200; ++i) {
        const Vec3 x = b.lo + (b.hi - b.lo).cwiseProduct(Vec3(std::fmod(i * 0.618034, 1.0),
                                                              std::fmod(i * 0.414214, 1.0), std::fmod(i * 0.732051, 1.0)));
        Eigen::SelfAdjointEigenSolver<Mat3> es(s.hessian(x));
        EXPECT_LE(es.eigenvalues().cwiseAbs().maxCoeff(), hb * (1 + 1e-12));
        const double d = s.distance_bound(x);
        for (size_t k = n == 3 ? 0 : 1; k < n; ++k)  // the chain's segments
          for (int m = 0; m <= 100; ++m) {
            const Vec2 p = rv.curve.segments[k].eval(m / 100.0);
            const double r = std::hypot(x[0], x[1]);
            EXPECT_LE(std::abs(d), std::hypot(p[0] - x[2], p[1] - r) + 1e-12);
          }
      }
    }
  }
}

// A chain's piece reaching the axis at a right angle must be a plane or a
// sphere there: a tilted cap (a spline leaving the axis at a right angle, not symmetric
// about it) running into a line tangentially is refused by name.
TEST(RevolutionChain, RefusesACapInAChain) {
  const std::string e = error_of(
      "algebraic3d\ncurve2d p = (5; 0, 0; 0, 1.2; 1, 2; 2, 2.8; 2, 0; 3; 3, 1, 2, 3; 2, 3, 4; 2, 4, 5);\n"
      "solid s = revolution (0, 0, 0; 0, 0, 1; p);\ntlo s;\n");
  EXPECT_NE(e.find("3:41: error: revolution: curve2d 'p': segment 1 is one surface with its neighbour"),
            std::string::npos)
      << e;
  EXPECT_NE(e.find("not supported yet"), std::string::npos) << e;
}

// A chain's piece reaching the axis at an angle is a tip (the bullet's
// ogive nose): grouped with the cylinder without an error, the chain's
// surface carries the tip as its apex (the tangent cone of the spline's
// tangent there, atan(2) about z), exact on the curve next to it, its
// derivatives right off the axis, its Hessian bound unbounded in a box
// about the tip and holding in one beside it.
TEST(RevolutionChain, ATipEndsTheChain) {
  std::string err;
  Curve2d c;
  ASSERT_EQ(make_curve2d("c", {{5}, {0, 0}, {0, 1}, {2, 1}, {3.5, 1}, {4, 0}, {3}, {2, 1, 2}, {2, 2, 3}, {3, 3, 4, 5}},
                         &c),
            "");
  EXPECT_EQ(tangent_chains(c, false, &err), (std::vector<int>{-1, 0, 0}));
  EXPECT_EQ(err, "");
  const Geometry g = parse_string(kBullet, "t.geo");
  ASSERT_EQ(g.revolutions.size(), 1u);
  const Revolution& rv = g.revolutions[0];
  ASSERT_EQ(rv.surface[1], rv.surface[2]);
  const Surface& s = g.surface(rv.surface[2]);
  const std::vector<Surface::Apex> tips = s.apexes();
  ASSERT_EQ(tips.size(), 1u);
  EXPECT_LT((tips[0].p - Vec3(0, 0, 4)).norm(), 1e-12);
  EXPECT_LT(tips[0].axis.cross(Vec3::UnitZ()).norm(), 1e-12);
  EXPECT_NEAR(tips[0].half_angle, std::atan(2.0), 1e-12);
  const CurveSegment& nose = rv.curve.segments[2];
  for (double t : {0.9, 0.99, 0.999, 1.0}) {
    const Vec2 p = nose.eval(t);
    EXPECT_NEAR(s.value(at(p[0], p[1], 0.3)), 0, 1e-12) << t;
  }
  // Off the axis next to the tip, on both sides of the nose.
  for (double t : {0.95, 0.99})
    for (double off : {0.0, 0.01, -0.01}) {
      const Vec2 p = nose.eval(t), d = nose.tangent(t).normalized();
      const Vec2 q = p + off * Vec2(d[1], -d[0]);
      const Vec3 x = at(q[0], q[1], 2.1);
      EXPECT_NEAR(s.gradient(x).norm(), 1, 1e-9);
      EXPECT_LT((s.gradient(x) - fd_gradient(s, x, 1e-6)).norm(), 1e-6) << t << " " << off;
      EXPECT_LT((s.hessian(x) - fd_hessian(s, x, 1e-6)).norm(), 1e-3 * s.hessian(x).norm()) << t << " " << off;
    }
  Box b;
  b.lo = Vec3(-0.05, -0.05, 3.95);
  b.hi = Vec3(0.05, 0.05, 4.05);
  EXPECT_GE(s.hessian_bound(b), 1e100);
  EXPECT_GE(s.third_bound(b), 1e100);
  const Vec2 p = nose.eval(0.8);
  const Vec3 centre = at(p[0], p[1], 0.5);
  b.lo = centre - Vec3::Constant(0.03);
  b.hi = centre + Vec3::Constant(0.03);
  const double hb = s.hessian_bound(b);
  EXPECT_LT(hb, 1e3);
  for (int i = 0; i < 200; ++i) {
    const Vec3 x = b.lo + (b.hi - b.lo).cwiseProduct(Vec3(std::fmod(i * 0.618034, 1.0), std::fmod(i * 0.414214, 1.0),
                                                          std::fmod(i * 0.732051, 1.0)));
    Eigen::SelfAdjointEigenSolver<Mat3> es(s.hessian(x));
    EXPECT_LE(es.eigenvalues().cwiseAbs().maxCoeff(), hb * (1 + 1e-12));
  }
}
