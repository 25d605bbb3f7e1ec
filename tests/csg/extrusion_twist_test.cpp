// extrusion along paths that leave every plane normal to d (csg/sweep3d.h:
// the profile twists with Netgen's frame): the point test against a
// brute-force nearest point of the path (dense samples of Netgen's
// rational splines, the frame from the samples' differences), the
// surfaces' gradients and Hessians against differences, the point test's
// volume by Monte Carlo against the tube's volume for a profile off the
// path, and the errors.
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
// examples/csg/language/extrusion_helix.geo's path: a line, four arcs in
// tilted planes climbing one turn, a line.
const std::string kClimb =
    "curve3d climb = (11; -3, -4, 0; 0, -4, 0; 4, -4, 0; 4, -0.8, 2.4; 4, 4, 6; -0.8, 4, 9.6;\n"
    "  -4, 4, 12; -4, 0.8, 14.4; -4, -4, 18; 2, -4, 18; 5, -4, 18;\n"
    "  6; 2, 1, 2; 3, 2, 3, 4; 3, 4, 5, 6; 3, 6, 7, 8; 3, 8, 9, 10; 2, 10, 11);\n";
const std::vector<std::array<Vec3, 3>> kClimbPieces = {
    {Vec3(-3, -4, 0), Vec3(-1.5, -4, 0), Vec3(0, -4, 0)},     {Vec3(0, -4, 0), Vec3(4, -4, 0), Vec3(4, -0.8, 2.4)},
    {Vec3(4, -0.8, 2.4), Vec3(4, 4, 6), Vec3(-0.8, 4, 9.6)},  {Vec3(-0.8, 4, 9.6), Vec3(-4, 4, 12), Vec3(-4, 0.8, 14.4)},
    {Vec3(-4, 0.8, 14.4), Vec3(-4, -4, 18), Vec3(2, -4, 18)}, {Vec3(2, -4, 18), Vec3(3.5, -4, 18), Vec3(5, -4, 18)}};
// A closed loop of four arcs through (+-1.5, +-1.5, 0), their control
// points alternately 1 below and above z = 0: a saddle, no plane.
const std::string kSaddle =
    "curve3d loop = (8; 1.5, 1.5, 0; 0, 3, -1; -1.5, 1.5, 0; -3, 0, 1; -1.5, -1.5, 0; 0, -3, -1; 1.5, -1.5, 0;\n"
    "  3, 0, 1; 4; 3, 1, 2, 3; 3, 3, 4, 5; 3, 5, 6, 7; 3, 7, 8, 1);\n";
const std::vector<std::array<Vec3, 3>> kSaddlePieces = {{Vec3(1.5, 1.5, 0), Vec3(0, 3, -1), Vec3(-1.5, 1.5, 0)},
                                                        {Vec3(-1.5, 1.5, 0), Vec3(-3, 0, 1), Vec3(-1.5, -1.5, 0)},
                                                        {Vec3(-1.5, -1.5, 0), Vec3(0, -3, -1), Vec3(1.5, -1.5, 0)},
                                                        {Vec3(1.5, -1.5, 0), Vec3(3, 0, 1), Vec3(1.5, 1.5, 0)}};
// The hexagon about the path (clockwise), and a rectangle off it.
const std::string kHex =
    "curve2d hex = (6; 0.8, 0; 0.4, -0.7; -0.4, -0.7; -0.8, 0; -0.4, 0.7; 0.4, 0.7;\n"
    "  6; 2, 1, 2; 2, 2, 3; 2, 3, 4; 2, 4, 5; 2, 5, 6; 2, 6, 1);\n";
const std::string kRect = "curve2d r = (4; -0.1, -0.2; 0.5, -0.2; 0.5, 0.3; -0.1, 0.3; 4; 2, 1, 2; 2, 2, 3; 2, 3, 4; 2, 4, 1);\n";

// Netgen's spline (csg/curve2d.h): weight |P0 P2| / sqrt(2 (|P0 P1|^2 + |P1 P2|^2)).
Vec3 bezier(const std::array<Vec3, 3>& q, double t) {
  const double w = (q[2] - q[0]).norm() / std::sqrt(2 * ((q[1] - q[0]).squaredNorm() + (q[2] - q[1]).squaredNorm()));
  const double s = 1 - t;
  return (s * s * q[0] + 2 * w * s * t * q[1] + t * t * q[2]) / (s * s + 2 * w * s * t + t * t);
}

// Dense samples of a path, each with Netgen's frame from the samples'
// differences.
struct Sample {
  Vec3 P, t, X, Y;
};
std::vector<Sample> samples(const std::vector<std::array<Vec3, 3>>& pieces, int n) {
  std::vector<Sample> out;
  const Vec3 d = Vec3::UnitZ();
  for (const auto& q : pieces)
    for (int i = 0; i < n; ++i) {
      const double a = (i + 0.5) / n;
      Sample s;
      s.P = bezier(q, a);
      s.t = (bezier(q, a + 1e-7) - bezier(q, a - 1e-7)).normalized();
      s.Y = (d - d.dot(s.t) * s.t).normalized();
      s.X = s.t.cross(s.Y);
      out.push_back(s);
    }
  return out;
}

// The profile coordinates of x at its nearest sample (the offset's part
// along t dropped), and that sample's index.
Vec2 brute_local(const std::vector<Sample>& path, const Vec3& x, size_t* at) {
  double best = INFINITY;
  size_t k = 0;
  for (size_t i = 0; i < path.size(); ++i) {
    const double d = (x - path[i].P).squaredNorm();
    if (d < best) best = d, k = i;
  }
  *at = k;
  const Vec3 r = x - path[k].P;
  return {path[k].X.dot(r), path[k].Y.dot(r)};
}

// The hexagon's inside, with the distance to its nearest side's line.
bool in_hex(const Vec2& p, double* margin) {
  const std::array<Vec2, 6> c = {Vec2(0.8, 0), Vec2(0.4, 0.7), Vec2(-0.4, 0.7), Vec2(-0.8, 0), Vec2(-0.4, -0.7),
                                 Vec2(0.4, -0.7)};  // counterclockwise
  bool in = true;
  *margin = INFINITY;
  for (size_t i = 0; i < 6; ++i) {
    const Vec2 e = (c[(i + 1) % 6] - c[i]).normalized();
    const double s = e[0] * (p[1] - c[i][1]) - e[1] * (p[0] - c[i][0]);  // > 0 on the left (inside)
    in = in && s > 0;
    *margin = std::min(*margin, std::abs(s));
  }
  return in;
}

}  // namespace

// Points about the climbing path: inside exactly where the brute-force
// coordinates fall in the hexagon (away from its sides and the path's two
// ends, where the samples' error could flip the answer).
TEST(CsgExtrusionTwist, ClimbPointTestsMatchTheNearestPoint) {
  const Geometry g = parse_string(kHead + kHex + kClimb + "solid a = extrusion (climb; hex; 0, 0, 1);\ntlo a;\n", "t.geo");
  const int t = g.tlos[0].node;
  const std::vector<Sample> path = samples(kClimbPieces, 4000);
  std::mt19937 rng(5);
  std::uniform_int_distribution<size_t> at(0, path.size() - 1);
  std::uniform_real_distribution<double> off(-1.1, 1.1);
  int checked = 0, inside = 0;
  for (int i = 0; i < 600; ++i) {
    const Sample& s = path[at(rng)];
    const Vec3 x = s.P + off(rng) * s.X + off(rng) * s.Y;
    size_t k = 0;
    const Vec2 uv = brute_local(path, x, &k);
    double margin;
    const bool in = in_hex(uv, &margin);
    if (margin < 2e-3 || k < 5 || k + 5 >= path.size()) continue;
    EXPECT_EQ(g.inside(t, x), in ? Tri::Yes : Tri::No) << x.transpose() << " uv " << uv.transpose();
    ++checked;
    inside += in;
  }
  EXPECT_GT(checked, 500);
  EXPECT_GT(inside, 150);
  // Beyond the ends (behind the normal planes there): outside.
  EXPECT_EQ(g.inside(t, Vec3(-3.2, -4, 0.1)), Tri::No);
  EXPECT_EQ(g.inside(t, Vec3(-2.9, -4, 0.1)), Tri::Yes);
  EXPECT_EQ(g.inside(t, Vec3(5.2, -4.1, 18)), Tri::No);
  EXPECT_EQ(g.inside(t, Vec3(4.9, -4.1, 18)), Tri::Yes);
}

// Every surface's gradient against central differences of its value and
// its Hessian against differences of the gradient, on the arcs (where the
// frame twists) away from the joints.
TEST(CsgExtrusionTwist, SurfaceDerivatives) {
  const Geometry g = parse_string(kHead + kHex + kClimb + "solid a = extrusion (climb; hex; 0, 0, 1);\ntlo a;\n", "t.geo");
  const std::vector<Sample> path = samples(kClimbPieces, 100);
  int twisted = 0;
  for (int s = 0; s < g.num_surfaces(); ++s) {
    const Surface& f = g.surface(s);
    if (f.is_quadric()) continue;
    ++twisted;
    for (size_t i = 130; i < 500; i += 37) {  // inside the four arcs
      const Sample& p = path[i];
      for (const Vec2& o : {Vec2(0.5, 0.3), Vec2(-0.6, 0.2), Vec2(0.1, -0.7), Vec2(-0.3, -0.4)}) {
        const Vec3 x = p.P + o[0] * p.X + o[1] * p.Y;
        Vec3 fd;
        const Mat3 H = f.hessian(x);
        for (int k = 0; k < 3; ++k) {
          Vec3 e = Vec3::Zero();
          e[k] = 1e-5;
          fd[k] = (f.value(x + e) - f.value(x - e)) / 2e-5;
          const Vec3 col = (f.gradient(x + e) - f.gradient(x - e)) / 2e-5;
          EXPECT_LT((col - H.col(k)).norm(), 1e-6 * (1 + H.norm())) << f.describe() << " at " << x.transpose();
        }
        EXPECT_LT((fd - f.gradient(x)).norm(), 1e-7 * (1 + fd.norm())) << f.describe() << " at " << x.transpose();
        EXPECT_LT((H - H.transpose()).norm(), 1e-12 * (1 + H.norm()));
      }
    }
  }
  EXPECT_EQ(twisted, 7);  // the hexagon's six sides and the cutting tube (the caps' spheres are quadrics)
}

// The rectangle [-0.1, 0.5] x [-0.2, 0.3] (area 0.3, first moments
// Mu = 0.06, Mv = 0.015) along the closed saddle loop: the tube map's
// Jacobian is 1 - u kX - v kY (kX, kY the path's curvature vector in the
// twisting frame), so the volume is A L - Mu int kX - Mv int kY, the
// integrals from the samples' tangent differences. The point test's
// volume by Monte Carlo (400000 points in the tube's box) agrees.
TEST(CsgExtrusionTwist, SaddleVolumeByMonteCarlo) {
  const Geometry g = parse_string(kHead + kRect + kSaddle + "solid a = extrusion (loop; r; 0, 0, 1);\ntlo a;\n", "t.geo");
  const int t = g.tlos[0].node;
  const std::vector<Sample> path = samples(kSaddlePieces, 20000);
  double L = 0, IX = 0, IY = 0;
  for (size_t i = 0; i < path.size(); ++i) {
    const Sample& a = path[i];
    const Sample& b = path[(i + 1) % path.size()];
    L += (b.P - a.P).norm();
    const Vec3 dt = b.t - a.t;  // t' ds
    const Vec3 X = (a.X + b.X).normalized(), Y = (a.Y + b.Y).normalized();
    IX += dt.dot(X);
    IY += dt.dot(Y);
  }
  const double exact = 0.3 * L - 0.06 * IX - 0.015 * IY;
  // The twist matters: the moments' term is several per cent here.
  EXPECT_GT(std::abs(0.06 * IX + 0.015 * IY), 0.03 * exact);
  std::mt19937 rng(13);
  const Vec3 lo(-3.2, -3.2, -1.5), hi(3.2, 3.2, 1.5);
  std::uniform_real_distribution<double> ux(lo.x(), hi.x()), uy(lo.y(), hi.y()), uz(lo.z(), hi.z());
  const int N = 400000;
  int in = 0;
  for (int i = 0; i < N; ++i) in += g.inside(t, Vec3(ux(rng), uy(rng), uz(rng))) == Tri::Yes;
  const double box = (hi - lo).prod(), p = double(in) / N;
  const double vol = box * p, sigma = box * std::sqrt(p * (1 - p) / N);
  EXPECT_NEAR(vol, exact, 4 * sigma) << "sigma " << sigma << " A L " << 0.3 * L;
}

TEST(CsgExtrusionTwist, Errors) {
  // A quarter circle from (1, 0, 0) up to (0, 0, 1): its tangent at the
  // end is -x, along d.
  EXPECT_EQ(error_of(kHead + kHex + "curve3d q = (3; 1, 0, 0; 1, 0, 1; 0, 0, 1; 1; 3, 1, 2, 3);\n" +
                     "solid a = extrusion (q; hex; 1, 0, 0);\ntlo a;\n"),
            "t.geo:5:22: error: extrusion: curve3d 'q': d (1, 0, 0) is parallel to the path at (0, 0, 1) "
            "(segment 1): it fixes no direction of the profile there");
  // A spline of unequal legs (an arc of an ellipse) leaving the plane.
  EXPECT_EQ(error_of(kHead + kHex + "curve3d c = (3; 1, 0, 0; 1, 2, 1; 0, 2, 2; 1; 3, 1, 2, 3);\n" +
                     "solid a = extrusion (c; hex; 0, 0, 1);\ntlo a;\n"),
            "t.geo:5:22: error: extrusion: curve3d 'c': segment 1 is a spline of unequal legs (an arc of an "
            "ellipse): along a path leaving the plane normal to d, only lines and circular arcs (splines of "
            "equal legs) are supported yet");
  // The hexagon (radius 0.8) along an arc of radius 0.7.
  EXPECT_EQ(error_of(kHead + kHex + "curve3d a = (3; 0.35, 0, 0; 0.35, 0.35, 0.15; 0, 0.35, 0.3; 1; 3, 1, 2, 3);\n" +
                     "solid s = extrusion (a; hex; 0, 0, 1);\ntlo s;\n"),
            "t.geo:5:25: error: extrusion: curve2d 'hex': the profile reaches 0.806226 from the path, as far as "
            "the radius 0.44527 of its segment 1: the sweep would cross itself");
}

namespace {

// examples/csg/language/extrusion_stadium_tilted.geo: a plane stadium with
// d = (0, 0.3, 1), not normal to its plane, so the frame twists along the
// half circles.
const std::string kTrapezoid =
    "curve2d trap = (4; -0.25, 0; 0, 1; 0.5, 1; 0.75, 0; 4; 2, 1, 2; 2, 2, 3; 2, 3, 4; 2, 4, 1);\n";
const std::string kStadium =
    "curve3d stadium = (10; -1.5, -2, 0; 1.5, -2, 0; 3.5, -2, 0; 3.5, 0, 0; 3.5, 2, 0; 1.5, 2, 0; -1.5, 2, 0;\n"
    "  -3.5, 2, 0; -3.5, 0, 0; -3.5, -2, 0; 6; 2, 1, 2; 3, 2, 3, 4; 3, 4, 5, 6; 2, 6, 7; 3, 7, 8, 9; 3, 9, 10, 1);\n";

}  // namespace

// The bounds the special points' bisection and the box tests rest on, for
// boxes about the tilted stadium (their m and radius taken per box,
// csg/sweep3d.cpp's in_tube): each surface's Hessian bound over a box is
// above its Hessian's norm at points of the box, and no point nearer to x
// than |distance_bound(x)| lies on the other side of the surface.
TEST(CsgExtrusionTwist, TiltedStadiumBoundsHold) {
  const Geometry g =
      parse_string(kHead + kTrapezoid + kStadium + "solid a = extrusion (stadium; trap; 0, 0.3, 1);\ntlo a;\n", "t.geo");
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> ux(-4.5, 4.5), uy(-3.2, 3.2), uz(-1.2, 1.5), unit(-1, 1);
  // The ball test within the cutting tube only: beyond the reach the
  // surfaces are torn, which distance_bound leaves out (sweep3d.h).
  const Surface* tube = nullptr;
  for (int s = 0; s < g.num_surfaces(); ++s)
    if (g.surface(s).describe().find("cutting tube") != std::string::npos) tube = &g.surface(s);
  ASSERT_NE(tube, nullptr);
  int twisted = 0, boxes = 0, balls = 0;
  for (int s = 0; s < g.num_surfaces(); ++s) {
    const Surface& f = g.surface(s);
    if (f.is_quadric()) continue;
    ++twisted;
    for (int i = 0; i < 400; ++i) {
      const Vec3 c(ux(rng), uy(rng), uz(rng));
      const double rad = std::pow(10.0, -3 + 2.5 * (unit(rng) + 1) / 2);  // 1e-3 .. 10^-0.5
      Box b;
      b.lo = c - Vec3::Constant(rad);
      b.hi = c + Vec3::Constant(rad);
      const double H = f.hessian_bound(b);
      if (H < 1e100) {
        ++boxes;
        for (int j = 0; j < 20; ++j) {
          const Vec3 y = c + rad * Vec3(unit(rng), unit(rng), unit(rng));
          const double n = f.hessian(y).operatorNorm();
          EXPECT_LE(n, H * (1 + 1e-9) + 1e-12) << f.describe() << " at " << y.transpose() << " box radius " << rad;
        }
      }
      const double d = f.distance_bound(c), v = f.value(c);
      if (std::abs(d) > 1e-6 && tube->value(c) + std::abs(d) < 0) {
        ++balls;
        for (int j = 0; j < 20; ++j) {
          Vec3 e(unit(rng), unit(rng), unit(rng));
          if (!(e.norm() > 0)) continue;
          const Vec3 y = c + 0.999 * std::abs(d) * unit(rng) * e.normalized();
          EXPECT_GT(f.value(y) * v, 0) << f.describe() << " from " << c.transpose() << " bound " << d;
        }
      }
    }
  }
  EXPECT_EQ(twisted, 5);  // the trapezoid's four sides and the cutting tube
  EXPECT_GT(boxes, 500);
  EXPECT_GT(balls, 500);
}

// A circle profile along the closed saddle loop: one surface without
// edges, which the faces seed from its bounding box (surface/faces.cpp):
// the box is finite and holds the tube's circles.
TEST(CsgExtrusionTwist, CircleProfileSurfaceIsBounded) {
  const std::string circle =
      "curve2d c = (8; 0.3, 0; 0.3, 0.3; 0, 0.3; -0.3, 0.3; -0.3, 0; -0.3, -0.3; 0, -0.3; 0.3, -0.3;\n"
      "  4; 3, 1, 2, 3; 3, 3, 4, 5; 3, 5, 6, 7; 3, 7, 8, 1);\n";
  const Geometry g = parse_string(kHead + circle + kSaddle + "solid a = extrusion (loop; c; 0, 0, 1);\ntlo a;\n", "t.geo");
  int tubes = 0;
  for (int s = 0; s < g.num_surfaces(); ++s) {
    const Surface& f = g.surface(s);
    if (f.is_quadric() || f.describe().find("segment") == std::string::npos) continue;
    ++tubes;
    const Box b = f.bounding_box();
    ASSERT_TRUE(b.lo.array().isFinite().all() && b.hi.array().isFinite().all()) << f.describe();
    for (const Sample& p : samples(kSaddlePieces, 50))
      for (int a = 0; a < 16; ++a) {
        const Vec3 x = p.P + 0.3 * (std::cos(a * M_PI / 8) * p.X + std::sin(a * M_PI / 8) * p.Y);
        EXPECT_LT(std::abs(f.value(x)), 1e-6);
        EXPECT_TRUE(b.contains(x, 0)) << x.transpose();
      }
  }
  EXPECT_EQ(tubes, 1);  // the four quarter circles are one surface
}
