// extrusion along plane paths with arcs of ellipses (Netgen's 3-point
// splines with unequal legs, csg/sweep.h's conic pieces): the point test
// against a brute-force nearest point of the path (dense samples of the
// rational Bezier), the surfaces' gradients and Hessians against
// differences, the point test's volume by Monte Carlo against Pappus, and
// the errors.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "csg/parse.h"
#include "parse_errors.h"

using namespace mg::csg;
using mg::csg::test::error_of;

namespace {

const std::string kHead = "algebraic3d\n";
// The ellipse of semi-axes 3 and 2 about the origin in z = 0 as four
// quarter splines (legs 2 and 3), counterclockwise about z.
const std::string kEllipse =
    "curve3d el = (8; 3, 0, 0; 3, 2, 0; 0, 2, 0; -3, 2, 0; -3, 0, 0; -3, -2, 0; 0, -2, 0; 3, -2, 0;\n"
    "  4; 3, 1, 2, 3; 3, 3, 4, 5; 3, 5, 6, 7; 3, 7, 8, 1);\n";
// The rectangle x in [-0.2, 0.4], y in [0, 0.6] (counterclockwise).
const std::string kRect = "curve2d r = (4; -0.2, 0; 0.4, 0; 0.4, 0.6; -0.2, 0.6; 4; 2, 1, 2; 2, 2, 3; 2, 3, 4; 2, 4, 1);\n";

// Netgen's spline (csg/curve2d.h): weight |P0 P2| / sqrt(2 (|P0 P1|^2 + |P1 P2|^2)).
Vec3 bezier(const std::array<Vec3, 3>& q, double t) {
  const double w = (q[2] - q[0]).norm() / std::sqrt(2 * ((q[1] - q[0]).squaredNorm() + (q[2] - q[1]).squaredNorm()));
  const double s = 1 - t;
  return (s * s * q[0] + 2 * w * s * t * q[1] + t * t * q[2]) / (s * s + 2 * w * s * t + t * t);
}

// The profile coordinates (u, v) of x by brute force: the nearest of
// dense samples of the path's arcs, u the distance signed by the side of
// X = t x z (t along the samples).
Vec2 brute_local(const std::vector<std::array<Vec3, 3>>& arcs, const Vec3& x) {
  double best = INFINITY, u = 0;
  constexpr int n = 20000;
  const Vec3 xp(x.x(), x.y(), 0);
  for (const auto& q : arcs)
    for (int i = 0; i < n; ++i) {
      const Vec3 a = bezier(q, double(i) / n), b = bezier(q, double(i + 1) / n);
      const double d = (xp - a).norm();
      if (d < best) {
        best = d;
        const Vec3 X = (b - a).normalized().cross(Vec3::UnitZ());
        u = X.dot(xp - a) >= 0 ? d : -d;
      }
    }
  return {u, x.z()};
}

const std::vector<std::array<Vec3, 3>> kEllipseArcs = {
    {Vec3(3, 0, 0), Vec3(3, 2, 0), Vec3(0, 2, 0)},
    {Vec3(0, 2, 0), Vec3(-3, 2, 0), Vec3(-3, 0, 0)},
    {Vec3(-3, 0, 0), Vec3(-3, -2, 0), Vec3(0, -2, 0)},
    {Vec3(0, -2, 0), Vec3(3, -2, 0), Vec3(3, 0, 0)}};

}  // namespace

// The point test against the brute-force coordinates, away from the
// profile's boundary (where the samples' error could flip the answer).
TEST(CsgExtrusionConic, EllipsePointTestsMatchTheNearestPoint) {
  const Geometry g = parse_string(kHead + kRect + kEllipse + "solid a = extrusion (el; r; 0, 0, 1);\ntlo a;\n", "t.geo");
  EXPECT_EQ(g.num_surfaces(), 4);  // the planes z = 0, 0.6 and the offsets u = -0.2, 0.4
  const int t = g.tlos[0].node;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> ang(0, 2 * M_PI), off(-0.6, 0.8), z(-0.2, 0.8);
  int checked = 0, inside = 0;
  for (int i = 0; i < 300; ++i) {
    const double a = ang(rng), o = off(rng);
    // About the ellipse point at parameter a, offset along its normal.
    const Vec3 p(3 * std::cos(a), 2 * std::sin(a), 0);
    const Vec3 n = Vec3(2 * std::cos(a), 3 * std::sin(a), 0).normalized();
    const Vec3 x = p + o * n + Vec3(0, 0, z(rng));
    const Vec2 uv = brute_local(kEllipseArcs, x);
    EXPECT_NEAR(uv[0], o, 1e-3);  // the normal's offset is the distance
    const double margin = std::min({std::abs(uv[0] + 0.2), std::abs(uv[0] - 0.4), std::abs(uv[1]),
                                    std::abs(uv[1] - 0.6)});
    if (margin < 1e-3) continue;
    const bool in = uv[0] > -0.2 && uv[0] < 0.4 && uv[1] > 0 && uv[1] < 0.6;
    EXPECT_EQ(g.inside(t, x), in ? Tri::Yes : Tri::No) << x.transpose() << " u " << uv[0];
    ++checked;
    inside += in;
  }
  EXPECT_GT(checked, 250);
  EXPECT_GT(inside, 50);
}

// The offsets' values are u - u0 (a signed distance: |grad| = 1), their
// gradients and Hessians those of the values (central differences), on
// the arcs and across the joints between them.
TEST(CsgExtrusionConic, EllipseSurfaceDerivatives) {
  const Geometry g = parse_string(kHead + kRect + kEllipse + "solid a = extrusion (el; r; 0, 0, 1);\ntlo a;\n", "t.geo");
  int offsets = 0;
  for (int s = 0; s < g.num_surfaces(); ++s) {
    const Surface& f = g.surface(s);
    if (f.is_quadric()) continue;
    ++offsets;
    for (const Vec3& x : {Vec3(2.9, 0.7, 0.3), Vec3(-1.2, 2.1, 0.1), Vec3(0.4, -1.7, 0.5), Vec3(3.3, 0, 0.2),
                          Vec3(0, 2.35, 0.4), Vec3(-2.2, -1.5, 0.3)}) {
      EXPECT_NEAR(f.gradient(x).norm(), 1, 1e-9) << x.transpose();
      Vec3 fd;
      for (int k = 0; k < 3; ++k) {
        Vec3 e = Vec3::Zero();
        e[k] = 1e-6;
        fd[k] = (f.value(x + e) - f.value(x - e)) / 2e-6;
        const Vec3 col = (f.gradient(x + e) - f.gradient(x - e)) / 2e-6;
        EXPECT_LT((col - f.hessian(x).col(k)).norm(), 1e-4) << x.transpose();
      }
      EXPECT_LT((fd - f.gradient(x)).norm(), 1e-6) << x.transpose();
    }
    // Continuous across the joint at (0, 2) (the normal line x = 0).
    for (double y : {1.9, 2.1, 2.3}) {
      const Vec3 a(-1e-7, y, 0.3), b(1e-7, y, 0.3);
      EXPECT_NEAR(f.value(a), f.value(b), 1e-6);
      EXPECT_LT((f.gradient(a) - f.gradient(b)).norm(), 1e-5);
    }
  }
  EXPECT_EQ(offsets, 2);
}

// The point test's volume (Monte Carlo, 200000 points in the tube's box)
// against Pappus: A L + 2 pi Mx, L the ellipse's perimeter by quadrature.
TEST(CsgExtrusionConic, EllipseVolumeByMonteCarlo) {
  const Geometry g = parse_string(kHead + kRect + kEllipse + "solid a = extrusion (el; r; 0, 0, 1);\ntlo a;\n", "t.geo");
  const int t = g.tlos[0].node;
  double L = 0;
  constexpr int n = 100000;
  for (int i = 0; i < n; ++i) {
    const double a = (i + 0.5) * 2 * M_PI / n;
    L += std::hypot(3 * std::sin(a), 2 * std::cos(a)) * 2 * M_PI / n;
  }
  const double exact = 0.36 * L + 2 * M_PI * 0.036;
  std::mt19937 rng(11);
  const Vec3 lo(-3.45, -2.45, -0.05), hi(3.45, 2.45, 0.65);
  std::uniform_real_distribution<double> ux(lo.x(), hi.x()), uy(lo.y(), hi.y()), uz(lo.z(), hi.z());
  const int N = 200000;
  int in = 0;
  for (int i = 0; i < N; ++i) in += g.inside(t, Vec3(ux(rng), uy(rng), uz(rng))) == Tri::Yes;
  const double box = (hi - lo).prod(), p = double(in) / N;
  const double vol = box * p, sigma = box * std::sqrt(p * (1 - p) / N);
  EXPECT_NEAR(vol, exact, 4 * sigma) << "sigma " << sigma;
}

// A general conic arc (legs 2 and sqrt 10 at 108 degrees, not about its
// axes) between a quarter ellipse and a line, after a line (the path of
// examples/csg/language/extrusion_arch.geo): the point test against the
// brute-force nearest point, across the joints too.
TEST(CsgExtrusionConic, GeneralArcPointTests) {
  const Geometry g = parse_string(
      kHead + kRect +
          "curve3d p = (7; -3, -5, 0; -3, 0, 0; -3, 2, 0; 1, 2, 0; 3, 2, 0; 4, -1, 0; 5, -4, 0;\n"
          "  4; 2, 1, 2; 3, 2, 3, 4; 3, 4, 5, 6; 2, 6, 7);\n"
          "solid a = extrusion (p; r; 0, 0, 1);\ntlo a;\n",
      "t.geo");
  const int t = g.tlos[0].node;
  // The lines as splines with their midpoints for control points (weight 1).
  const std::vector<std::array<Vec3, 3>> arcs = {{Vec3(-3, -5, 0), Vec3(-3, -2.5, 0), Vec3(-3, 0, 0)},
                                                 {Vec3(-3, 0, 0), Vec3(-3, 2, 0), Vec3(1, 2, 0)},
                                                 {Vec3(1, 2, 0), Vec3(3, 2, 0), Vec3(4, -1, 0)},
                                                 {Vec3(4, -1, 0), Vec3(4.5, -2.5, 0), Vec3(5, -4, 0)}};
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> s(0.02, 0.98), off(-0.5, 0.7), z(-0.2, 0.8);
  int checked = 0, inside = 0;
  for (int i = 0; i < 300; ++i) {
    const auto& q = arcs[size_t(i % 4)];
    const double a = s(rng);
    const Vec3 p = bezier(q, a), tan = (bezier(q, a + 1e-6) - bezier(q, a - 1e-6)).normalized();
    const Vec3 x = p + off(rng) * tan.cross(Vec3::UnitZ()) + Vec3(0, 0, z(rng));
    const Vec2 uv = brute_local(arcs, x);
    const double margin = std::min({std::abs(uv[0] + 0.2), std::abs(uv[0] - 0.4), std::abs(uv[1]),
                                    std::abs(uv[1] - 0.6)});
    if (margin < 1e-3) continue;
    const bool in = uv[0] > -0.2 && uv[0] < 0.4 && uv[1] > 0 && uv[1] < 0.6;
    EXPECT_EQ(g.inside(t, x), in ? Tri::Yes : Tri::No) << x.transpose() << " u " << uv[0];
    ++checked;
    inside += in;
  }
  EXPECT_GT(checked, 250);
  EXPECT_GT(inside, 50);
}

TEST(CsgExtrusionConic, Errors) {
  // A quarter ellipse of semi-axes 1 (x) and 2 (y): its radius of
  // curvature is 1/2 at (0, 2); a profile reaching 0.6 towards the centre.
  const std::string quarter = "curve3d c = (3; 1, 0, 0; 1, 2, 0; 0, 2, 0; 1; 3, 1, 2, 3);\n";
  EXPECT_EQ(error_of(kHead + "curve2d p = (3; -0.6, 0; 0, 0; 0, 1; 3; 2, 1, 2; 2, 2, 3; 2, 3, 1);\n" + quarter +
                     "solid a = extrusion (c; p; 0, 0, 1);\ntlo a;\n"),
            "t.geo:4:25: error: extrusion: curve2d 'p': point 1 lies 0.6 from the path towards a centre of "
            "curvature of its segment 1 (radius of curvature down to 0.5 there): the sweep would cross itself");
  // d not normal to the conic's plane: the profile would twist along an
  // arc of an ellipse (csg/sweep3d.h takes circular arcs only).
  EXPECT_EQ(error_of(kHead + "curve2d p = (3; 0.1, 0; 0.2, 0; 0.1, 0.1; 3; 2, 1, 2; 2, 2, 3; 2, 3, 1);\n" + quarter +
                     "solid a = extrusion (c; p; 1, 0, 1);\ntlo a;\n"),
            "t.geo:4:22: error: extrusion: curve3d 'c': segment 1 is a spline of unequal legs (an arc of an "
            "ellipse): along a path leaving the plane normal to d, only lines and circular arcs (splines of "
            "equal legs) are supported yet");
  // The same along a conic that leaves the plane.
  EXPECT_EQ(error_of(kHead + "curve2d p = (3; 0.1, 0; 0.2, 0; 0.1, 0.1; 3; 2, 1, 2; 2, 2, 3; 2, 3, 1);\n" +
                     "curve3d c = (3; 1, 0, 0; 1, 2, 1; 0, 2, 2; 1; 3, 1, 2, 3);\n"
                     "solid a = extrusion (c; p; 0, 0, 1);\ntlo a;\n"),
            "t.geo:4:22: error: extrusion: curve3d 'c': segment 1 is a spline of unequal legs (an arc of an "
            "ellipse): along a path leaving the plane normal to d, only lines and circular arcs (splines of "
            "equal legs) are supported yet");
}
