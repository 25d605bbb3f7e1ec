// curve3d and extrusion (README, "CSG language"): the path's curve, the
// two kinds of path (straight: a Slide node; arcs of one circle: a
// revolution about its axis, cut to the path's sector when open), Netgen's
// frame (the profile's y along d made normal to the path, its x along
// t x y), the point tests, the surfaces and the local models.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "csg/curve3d.h"
#include "csg/localize.h"
#include "csg/parse.h"
#include "parse_errors.h"

using namespace mg::csg;
using mg::csg::test::error_of;

namespace {

const std::string kHead = "algebraic3d\n";
// The unit square and a quarter disc of radius 1 about (1, 0): area 1 + pi/4.
const std::string kDshape =
    "curve2d dshape = (5; 0, 0; 0, 1; 1, 1; 2, 1; 2, 0;\n"
    "                  4; 2, 1, 2; 2, 2, 3; 3, 3, 4, 5; 2, 5, 1);\n";
// Along z from (0, 0, 0) to (0, 0, 3), d = x: the profile's y is x, its x
// is z cross x = y.
const std::string kBar = kHead + kDshape +
                         "curve3d line = (2; 0, 0, 0; 0, 0, 3; 1; 2, 1, 2);\n"
                         "solid bar = extrusion (line; dshape; 1, 0, 0);\ntlo bar;\n";
// The same profile shifted by -1 in x along a circle of radius 3 about z.
const std::string kShifted =
    "curve2d dshape = (5; -1, 0; -1, 1; 0, 1; 1, 1; 1, 0;\n"
    "                  4; 2, 1, 2; 2, 2, 3; 3, 3, 4, 5; 2, 5, 1);\n";
// A path of `quarters` quarter circles of radius 3 about z, counterclockwise
// from (3, 0, 0); four make it closed.
std::string circle_path(int quarters) {
  const char* pts[8] = {"3, 0, 0", "3, 3, 0", "0, 3, 0", "-3, 3, 0", "-3, 0, 0", "-3, -3, 0", "0, -3, 0", "3, -3, 0"};
  const int np = quarters == 4 ? 8 : 2 * quarters + 1;
  std::string s = "curve3d path = (" + std::to_string(np);
  for (int i = 0; i < np; ++i) s += std::string("; ") + pts[i];
  s += ";\n  " + std::to_string(quarters);
  for (int q = 0; q < quarters; ++q) {
    const int end = 2 * q + 3 > np ? 1 : 2 * q + 3;
    s += "; 3, " + std::to_string(2 * q + 1) + ", " + std::to_string(2 * q + 2) + ", " + std::to_string(end);
  }
  return s + ");\n";
}

}  // namespace

TEST(CsgExtrusion, Curve3dSegments) {
  Curve3d c;
  ASSERT_EQ(make_curve3d("p", {{3}, {0, 0, 0}, {0, 2, 0}, {2, 2, 1}, {2}, {2, 1, 2}, {3, 1, 2, 3}}, &c), "");
  ASSERT_EQ(c.segments.size(), 2u);
  EXPECT_TRUE(c.segments[0].line);
  EXPECT_FALSE(c.segments[1].line);
  // |P0 P2| = 3, legs 2 and sqrt(5): w = 3 / sqrt(2 (4 + 5)) = sqrt(1/2).
  EXPECT_NEAR(c.segments[1].w, std::sqrt(0.5), 1e-15);
  EXPECT_EQ(c.segments[1].index[1], 2);
  EXPECT_EQ(make_curve3d("p", {{2}, {0, 0, 0}, {1, 1}, {1}, {2, 1, 2}}, &c),
            "point 2 needs three numbers x, y, z: (np; x1, y1, z1; ...; ns; 2, i1, i2; 3, i1, i2, i3; ...)");
  EXPECT_EQ(make_curve3d("p", {{3}, {0, 0, 0}, {1, 1, 1}, {2, 2, 2}, {1}, {3, 1, 2, 3}}, &c),
            "segment 1: its three points are collinear");
  EXPECT_EQ(make_curve3d("p", {{2}, {0, 0, 0}, {0, 0, 0}, {1}, {2, 1, 2}}, &c),
            "segment 1: its two ends are the same point");
  EXPECT_EQ(make_curve3d("p", {{2}, {0, 0, 0}, {1, 0, 0}, {2}, {2, 1, 2}}, &c),
            "expected 2 segments, found 1: (np; x1, y1, z1; ...; ns; 2, i1, i2; 3, i1, i2, i3; ...)");
}

TEST(CsgExtrusion, StraightPathIsAPrism) {
  Geometry g = parse_string(kBar, "t.geo");
  ASSERT_EQ(g.revolutions.size(), 1u);
  const Revolution& r = g.revolutions[0];
  EXPECT_EQ(r.kind, Revolution::Kind::Slide);
  EXPECT_NEAR((r.Y - Vec3::UnitX()).norm(), 0, 1e-15);  // d
  EXPECT_NEAR((r.X - Vec3::UnitY()).norm(), 0, 1e-15);  // t x d
  EXPECT_DOUBLE_EQ(r.length, 3);
  // Four segments and the two caps; the two lines across the profile and
  // the caps are planes; the top line runs into the quarter circle
  // tangentially at (1, 1), so those two are one surface (csg/
  // revolution_chain.h: a plane and a cylinder would touch along a line).
  ASSERT_EQ(r.surface.size(), 6u);
  EXPECT_EQ(g.num_surfaces(), 5);
  for (size_t k : {0, 3, 4, 5}) EXPECT_NE(g.surface(r.surface[k]).describe().find("plane"), std::string::npos) << k;
  EXPECT_EQ(r.surface[1], r.surface[2]);
  EXPECT_NE(g.surface(r.surface[2]).describe().find("joined tangentially"), std::string::npos);
  const int t = g.tlos[0].node;
  // Profile point (u, v) at height z is (v, u, z).
  EXPECT_EQ(g.inside(t, Vec3(0.5, 0.5, 1)), Tri::Yes);
  EXPECT_EQ(g.inside(t, Vec3(0.5, 1.5, 1)), Tri::Yes);   // in the quarter disc
  EXPECT_EQ(g.inside(t, Vec3(0.9, 1.9, 1)), Tri::No);    // beyond it
  EXPECT_EQ(g.inside(t, Vec3(1.5, 0.5, 1)), Tri::No);    // x is the profile's y < 1
  EXPECT_EQ(g.inside(t, Vec3(0.5, 0.5, -0.1)), Tri::No);  // before the start
  EXPECT_EQ(g.inside(t, Vec3(0.5, 0.5, 3.1)), Tri::No);   // after the end
  EXPECT_EQ(g.inside(t, Vec3(0.5, 0.5, 3)), Tri::Maybe);  // on the cap
  // Every surface is zero on its segment's sweep, negative inside next to it.
  for (size_t k = 0; k < 4; ++k) {
    const CurveSegment& s = r.curve.segments[k];
    const Vec2 p = s.eval(0.5), tg = s.tangent(0.5).normalized();
    const Vec3 x = p[0] * r.X + p[1] * r.Y + 1.3 * r.e;
    EXPECT_NEAR(g.surface(r.surface[k]).value(x), 0, 1e-12) << k;
    const Vec2 in = p + 1e-3 * Vec2(tg[1], -tg[0]);  // the right of a clockwise curve
    EXPECT_LT(g.surface(r.surface[k]).value(in[0] * r.X + in[1] * r.Y + 1.3 * r.e), 0) << k;
    EXPECT_EQ(g.inside(t, in[0] * r.X + in[1] * r.Y + 1.3 * r.e), Tri::Yes) << k;
  }
  // The spline's surface is the circular cylinder of radius 1 about the
  // line x = 0, y = 1 (the profile's centre (1, 0)).
  for (double a : {0.1, 0.7, 1.4})
    EXPECT_NEAR(g.surface(r.surface[2]).value(Vec3(std::sin(a), 1 + std::cos(a), 2)), 0, 1e-12);
  EXPECT_NEAR(g.tlos[0].bbox.lo[2], 0, 1e-12);
  EXPECT_NEAR(g.tlos[0].bbox.hi[2], 3, 1e-12);
  EXPECT_NEAR(g.tlos[0].bbox.hi[1], 2, 1e-12);
  // Either orientation of the profile gives the same solid.
  Geometry ccw = parse_string(kHead +
                                  "curve2d dshape = (5; 0, 0; 0, 1; 1, 1; 2, 1; 2, 0;\n"
                                  "  4; 2, 1, 5; 3, 5, 4, 3; 2, 3, 2; 2, 2, 1);\n"
                                  "curve3d line = (2; 0, 0, 0; 0, 0, 3; 1; 2, 1, 2);\n"
                                  "solid bar = extrusion (line; dshape; 1, 0, 0);\ntlo bar;\n",
                              "t.geo");
  for (const Vec3& x : {Vec3(0.5, 0.5, 1), Vec3(0.5, 1.5, 1), Vec3(0.9, 1.9, 1), Vec3(1.5, 0.5, 1)})
    EXPECT_EQ(ccw.inside(ccw.tlos[0].node, x), g.inside(t, x));
}

TEST(CsgExtrusion, StraightLocalModel) {
  Geometry g = parse_string(kBar, "t.geo");
  const Revolution& r = g.revolutions[0];
  const int t = g.tlos[0].node;
  EXPECT_TRUE(localize(g, g.nodes, t, Box::around(Vec3(0.5, 0.5, 1.5), 0.1)).full());
  EXPECT_TRUE(localize(g, g.nodes, t, Box::around(Vec3(0.5, 0.5, 3.5), 0.1)).empty());
  EXPECT_TRUE(localize(g, g.nodes, t, Box::around(Vec3(3, 3, 1.5), 0.1)).empty());
  // On the face x = 0 (the profile's line v = 0, segment 4) mid-way: that
  // surface only, not the other planes nor the caps.
  LocalModel m = localize(g, g.nodes, t, Box::around(Vec3(0, 0.5, 1.5), 0.05));
  ASSERT_EQ(m.state, Tri::Maybe);
  EXPECT_EQ(m.surfaces(), std::vector<int>{r.surface[3]});
  // At a corner of the end cap: the cap and the two faces there.
  m = localize(g, g.nodes, t, Box::around(Vec3(0, 0, 3), 0.05));
  ASSERT_EQ(m.state, Tri::Maybe);
  std::vector<int> want = {r.surface[0], r.surface[3], r.surface[5]};
  std::sort(want.begin(), want.end());
  EXPECT_EQ(m.surfaces(), want);
  // A sub-box of it keeps the whole point test.
  LocalModel c = localize(g, m, Box::around(Vec3(0.02, 0.02, 2.98), 0.01));
  EXPECT_TRUE(c.full());
}

TEST(CsgExtrusion, ClosedCircleIsARevolution) {
  Geometry g = parse_string(kHead + kShifted + circle_path(4) +
                                "solid ring = extrusion (path; dshape; 0, 0, 1);\ntlo ring;\n",
                            "t.geo");
  ASSERT_EQ(g.revolutions.size(), 1u);
  const Revolution& r = g.revolutions[0];
  EXPECT_EQ(r.kind, Revolution::Kind::Turn);
  EXPECT_NEAR((r.e - Vec3::UnitZ()).norm(), 0, 1e-15);
  EXPECT_NEAR(r.p1.norm(), 0, 1e-12);
  ASSERT_EQ(r.surface.size(), 4u);
  // The line x = -1 is the cylinder of radius 2, the spline part of the
  // torus of radii 3 and 1.
  EXPECT_NE(g.surface(r.surface[0]).describe().find("cylinder"), std::string::npos);
  for (double a : {0.3, 2.0, 4.0}) {
    const Vec3 x(3.6 * std::cos(a), 3.6 * std::sin(a), 0.8);  // (3.6 - 3)^2 + 0.8^2 = 1
    EXPECT_NEAR(g.surface(r.surface[2]).value(x), 0, 1e-12);
  }
  const int t = g.tlos[0].node;
  // Counterclockwise about d: the profile's x points away from the centre.
  for (double a : {0.0, 1.0, 2.5, 4.0, 5.5}) {
    const Vec3 dir(std::cos(a), std::sin(a), 0);
    EXPECT_EQ(g.inside(t, 2.5 * dir + Vec3(0, 0, 0.5)), Tri::Yes) << a;   // profile x = -0.5
    EXPECT_EQ(g.inside(t, 3.7 * dir + Vec3(0, 0, 0.5)), Tri::Yes) << a;   // in the quarter disc
    EXPECT_EQ(g.inside(t, 3.9 * dir + Vec3(0, 0, 0.6)), Tri::No) << a;    // beyond it
    EXPECT_EQ(g.inside(t, 1.9 * dir + Vec3(0, 0, 0.5)), Tri::No) << a;    // inside radius 2
    EXPECT_EQ(g.inside(t, 2.5 * dir + Vec3(0, 0, -0.1)), Tri::No) << a;   // below z = 0
  }
  // d = -z: the profile's y is -z and its x points to the centre.
  Geometry m = parse_string(kHead + kShifted + circle_path(4) +
                                "solid ring = extrusion (path; dshape; 0, 0, -1);\ntlo ring;\n",
                            "t.geo");
  EXPECT_EQ(m.inside(m.tlos[0].node, Vec3(3.5, 0, -0.5)), Tri::Yes);
  EXPECT_EQ(m.inside(m.tlos[0].node, Vec3(2.3, 0, -0.5)), Tri::Yes);
  EXPECT_EQ(m.inside(m.tlos[0].node, Vec3(2.3, 0, 0.5)), Tri::No);
  EXPECT_EQ(m.inside(m.tlos[0].node, Vec3(4.1, 0, -0.5)), Tri::No);
  // The circle run clockwise about d = z: the profile's x points to the
  // centre (Netgen 6.2 measured the same: README).
  Geometry cw = parse_string(kHead + kShifted +
                                 "curve3d path = (8; 3, 0, 0; 3, -3, 0; 0, -3, 0; -3, -3, 0; -3, 0, 0; -3, 3, 0;\n"
                                 "  0, 3, 0; 3, 3, 0; 4; 3, 1, 2, 3; 3, 3, 4, 5; 3, 5, 6, 7; 3, 7, 8, 1);\n"
                                 "solid ring = extrusion (path; dshape; 0, 0, 1);\ntlo ring;\n",
                             "t.geo");
  // Height 0.9: the square (x in [-1, 0]) reaches it, the quarter disc
  // not at x = 0.9.
  for (const Geometry* h : {&cw, &g}) {
    const double s = h == &cw ? -1 : 1;  // radius 3 + s x
    EXPECT_EQ(h->inside(h->tlos[0].node, Vec3(3 - s * 0.9, 0, 0.9)), Tri::Yes);   // x = -0.9
    EXPECT_EQ(h->inside(h->tlos[0].node, Vec3(0, -3 - s * 0.9, 0.9)), Tri::No);   // x = 0.9
  }
}

TEST(CsgExtrusion, OpenArcIsCutToItsSector) {
  // 270 degrees from the x axis counterclockwise: the sector is the union
  // of two half spaces; 90 degrees: their intersection.
  for (int quarters : {3, 1}) {
    Geometry g = parse_string(kHead + kShifted + circle_path(quarters) +
                                  "solid arc = extrusion (path; dshape; 0, 0, 1);\ntlo arc;\n",
                              "t.geo");
    SCOPED_TRACE(quarters);
    ASSERT_EQ(g.revolutions.size(), 1u);
    // The ring's three (the top line and the quarter circle, tangent at
    // (0, 1), one surface) and the two half planes.
    EXPECT_EQ(g.num_surfaces(), 5);
    const int t = g.tlos[0].node;
    for (int deg = 5; deg < 360; deg += 10) {
      const double a = deg * M_PI / 180;
      const Vec3 x(2.5 * std::cos(a), 2.5 * std::sin(a), 0.5);
      EXPECT_EQ(g.inside(t, x), deg < 90 * quarters ? Tri::Yes : Tri::No) << deg;
    }
  }
}

TEST(CsgExtrusion, MovedWithItsPath) {
  Geometry g = parse_string(kHead + kDshape +
                                "curve3d line = (2; 0, 0, 0; 0, 0, 3; 1; 2, 1, 2);\n"
                                "solid bar = translate (10, 0, 0; rotate (0, 0, 0; 0, 0, 1.5707963267948966;\n"
                                "    extrusion (line; dshape; 1, 0, 0)));\ntlo bar;\n",
                            "t.geo");
  // rotate by gamma turns clockwise about z: x -> -y, y -> x; then +10 in x.
  const int t = g.tlos[0].node;
  EXPECT_EQ(g.inside(t, Vec3(10.5, -0.5, 1)), Tri::Yes);
  EXPECT_EQ(g.inside(t, Vec3(11.5, -0.5, 1)), Tri::Yes);  // the quarter disc
  EXPECT_EQ(g.inside(t, Vec3(10.5, 0.5, 1)), Tri::No);
}

TEST(CsgExtrusion, Errors) {
  const std::string prof = "curve2d p = (3; 1, 0; 1, 1; 0, 1; 3; 2, 1, 2; 2, 2, 3; 2, 3, 1);\n";
  const std::string path = "curve3d c = (2; 0, 0, 0; 0, 0, 1; 1; 2, 1, 2);\n";
  EXPECT_EQ(error_of(kHead + prof + path + "solid a = extrusion (c; q; 1, 0, 0);\ntlo a;\n"),
            "t.geo:4:25: error: undefined curve2d 'q'");
  EXPECT_EQ(error_of(kHead + "curve2d prof = (3; 1, 0; 1, 1; 0, 1; 3; 2, 1, 2; 2, 2, 3; 2, 3, 1);\n" + path +
                     "solid a = extrusion (c; prf; 1, 0, 0);\ntlo a;\n"),
            "t.geo:4:25: error: undefined curve2d 'prf'; did you mean 'prof'?");
  EXPECT_EQ(error_of(kHead + prof + path + path + "solid a = extrusion (c; p; 1, 0, 0);\ntlo a;\n"),
            "t.geo:4:9: error: redefinition of curve3d 'c' (first defined at 3:9)");
  EXPECT_EQ(error_of(kHead + prof + path + "solid a = extrusion (c; p; 1, 0);\ntlo a;\n"),
            "t.geo:4:11: error: wrong number of arguments for extrusion: expected (path; profile; dx, dy, dz)");
  EXPECT_EQ(error_of(kHead + prof + path + "solid a = extrusion (c; p; 0, 0, 0);\ntlo a;\n"),
            "t.geo:4:22: error: extrusion: curve3d 'c': d is the zero vector");
  // A profile crossing itself.
  EXPECT_EQ(error_of(kHead + "curve2d p = (4; 0, 0; 1, 1; 1, 0; 0, 1; 4; 2, 1, 2; 2, 2, 3; 2, 3, 4; 2, 4, 1);\n" +
                     path + "solid a = extrusion (c; p; 1, 0, 0);\ntlo a;\n"),
            "t.geo:4:25: error: extrusion: curve2d 'p': segments 1 and 3 cross: the curve must not cross itself");
  // Two arcs of different circles.
  // (Open and turning back below its start plane y = 0.)
  EXPECT_EQ(error_of(kHead + "curve2d p = (3; 0.1, 0; 0.3, 0; 0.1, 0.2; 3; 2, 1, 2; 2, 2, 3; 2, 3, 1);\n" +
                     "curve3d c = (5; 1, 0, 0; 1, 1, 0; 0, 1, 0; -2, 1, 0; -2, -1, 0; 2; 3, 1, 2, 3; 3, 3, 4, 5);\n"
                     "solid a = extrusion (c; p; 0, 0, 1);\ntlo a;\n"),
            "t.geo:4:25: error: extrusion: curve2d 'p': the path turns back across the plane at one of its ends: "
            "an open path's tube must lie between its end planes");
  // (A spline with unequal legs, an arc of an ellipse: extrusion_conic_test.cpp.)
  // Five quarters of a circle would sweep the profile over itself.
  EXPECT_EQ(error_of(kHead + prof +
                     "curve3d c = (9; 3, 0, 0; 3, 3, 0; 0, 3, 0; -3, 3, 0; -3, 0, 0; -3, -3, 0; 0, -3, 0; 3, -3, 0; 3, 3, 0;\n"
                     "  5; 3, 1, 2, 3; 3, 3, 4, 5; 3, 5, 6, 7; 3, 7, 8, 1; 3, 1, 9, 3);\n"
                     "solid a = extrusion (c; p; 0, 0, 1);\ntlo a;\n"),
            "t.geo:5:22: error: extrusion: curve3d 'c': the path turns by 450 degrees about its circle's centre: "
            "it would sweep the profile over itself");
  // The old catalogue entry: Netgen's arguments are names, not points.
  EXPECT_EQ(error_of(kHead + "solid a = extrusion (0, 0, 0; 0, 0, 1; 1, 0, 0; prof);\ntlo a;\n"),
            "t.geo:2:22: error: syntax error, unexpected number, expecting name");
}

// A closed stadium of lines and arcs (csg/sweep.h): the stadium of
// examples/csg/language/extrusion_stadium.geo (lines y = +-2 of length 3,
// half circles of radius 2 about (+-1.5, 0)), counterclockwise about d = z.
namespace {

const std::string kStadium =
    "curve3d st = (10; -1.5, -2, 0; 1.5, -2, 0; 3.5, -2, 0; 3.5, 0, 0; 3.5, 2, 0; 1.5, 2, 0;\n"
    "  -1.5, 2, 0; -3.5, 2, 0; -3.5, 0, 0; -3.5, -2, 0;\n"
    "  6; 2, 1, 2; 3, 2, 3, 4; 3, 4, 5, 6; 2, 6, 7; 3, 7, 8, 9; 3, 9, 10, 1);\n";

// f's gradient and Hessian at x against central differences of its values
// and of its gradient.
void expect_derivatives(const Surface& f, const Vec3& x, double hess_tol) {
  Vec3 fd;
  for (int k = 0; k < 3; ++k) {
    Vec3 e = Vec3::Zero();
    e[k] = 1e-6;
    fd[k] = (f.value(x + e) - f.value(x - e)) / 2e-6;
  }
  EXPECT_LT((fd - f.gradient(x)).norm(), 1e-6) << x.transpose();
  for (int k = 0; k < 3; ++k) {
    Vec3 e = Vec3::Zero();
    e[k] = 1e-6;
    const Vec3 col = (f.gradient(x + e) - f.gradient(x - e)) / 2e-6;
    EXPECT_LT((col - f.hessian(x).col(k)).norm(), hess_tol) << x.transpose();
  }
}

}  // namespace

// The profile's x points away from the enclosed region, its y along z, all
// along the path: the point tests across lines, arcs and the joints.
TEST(CsgExtrusion, StadiumPointTests) {
  // The square [0, 0.5] x [0, 1] outside the path: |u| in [0, 0.5] outwards.
  const Geometry g = parse_string(
      kHead + "curve2d sq = (4; 0, 0; 0, 1; 0.5, 1; 0.5, 0; 4; 2, 1, 2; 2, 2, 3; 2, 3, 4; 2, 4, 1);\n" +
          kStadium + "solid a = extrusion (st; sq; 0, 0, 1);\ntlo a;\n",
      "t.geo");
  const int t = g.tlos[0].node;
  EXPECT_EQ(g.inside(t, Vec3(0, -2.25, 0.5)), Tri::Yes);   // outside the line y = -2
  EXPECT_EQ(g.inside(t, Vec3(0, 2.25, 0.5)), Tri::Yes);    // and y = 2
  EXPECT_EQ(g.inside(t, Vec3(0, -1.75, 0.5)), Tri::No);    // inside the path
  EXPECT_EQ(g.inside(t, Vec3(3.75, 0, 0.5)), Tri::Yes);    // on the half circle's far side
  EXPECT_EQ(g.inside(t, Vec3(3.25, 0, 0.5)), Tri::No);
  EXPECT_EQ(g.inside(t, Vec3(4.25, 0, 0.5)), Tri::No);
  EXPECT_EQ(g.inside(t, Vec3(3.75, 0, 1.25)), Tri::No);    // above
  const Vec3 diag = Vec3(1.5, 0, 0) + 2.25 * Vec3(1, 1, 0).normalized();
  EXPECT_EQ(g.inside(t, Vec3(diag.x(), diag.y(), 0.5)), Tri::Yes);
  EXPECT_EQ(g.inside(t, Vec3(1.5, -2.25, 0.5)), Tri::Yes);  // at a joint's normal plane
  EXPECT_EQ(g.inside(t, Vec3(0, 0, 0.5)), Tri::No);         // the centre
  // Four surfaces: the planes z = 0, z = 1 and the offsets u = 0, u = 0.5.
  EXPECT_EQ(g.num_surfaces(), 4);
}

// A surface along the whole path: continuous with its gradient across the
// joints, the gradient that of f (central differences) on lines and arcs,
// and the offset surface's zero set at distance 0.5 from the path.
TEST(CsgExtrusion, StadiumSurfaceAcrossJoints) {
  const Geometry g = parse_string(
      kHead + "curve2d tr = (4; -0.25, 0; 0, 1; 0.5, 1; 0.75, 0; 4; 2, 1, 2; 2, 2, 3; 2, 3, 4; 2, 4, 1);\n" +
          kStadium + "solid a = extrusion (st; tr; 0, 0, 1);\ntlo a;\n",
      "t.geo");
  int slanted = -1;
  for (int s = 0; s < g.num_surfaces(); ++s)
    if (!g.surface(s).is_quadric()) slanted = s;
  ASSERT_GE(slanted, 0);
  const Surface& f = g.surface(slanted);
  // Across the joint at (1.5, -2): the line's side and the arc's side.
  for (double z : {0.1, 0.5, 0.9})
    for (double r : {1.5, 2.3, 2.8}) {
      const Vec3 a(1.5 - 1e-7, -r, z), b(1.5 + 1e-7, -r, z);
      EXPECT_NEAR(f.value(a), f.value(b), 1e-6);
      EXPECT_LT((f.gradient(a) - f.gradient(b)).norm(), 1e-5);
    }
  for (const Vec3& x : {Vec3(0.3, -2.4, 0.6), Vec3(3.1, 1.7, 0.2), Vec3(-3.6, 0.4, 0.8)}) expect_derivatives(f, x, 1e-5);
  // The bottom's corners: the line x from -0.25 (inside the path) to 0.75.
  for (const Vec3& x : {Vec3(0, -1.75, 0), Vec3(0, 2.75, 0), Vec3(3.75, 0, 0), Vec3(-5.25, 0, 0)}) {
    double best = INFINITY;
    for (int s = 0; s < g.num_surfaces(); ++s) best = std::min(best, std::abs(g.surface(s).value(x)));
    EXPECT_LT(best, 1e-12) << x.transpose();
  }
}

// A polygon that is not convex (the rectangle [0, 0.5] x [0, 1] with a V
// notch from its top side down to (0.2, 0.5)): its sides' half planes by
// the polyhedron's partition, each swept along the path.
TEST(CsgExtrusion, StadiumNotConvexPolygon) {
  const Geometry g = parse_string(
      kHead + "curve2d p = (5; 0, 0; 0, 1; 0.2, 0.5; 0.5, 1; 0.5, 0; 5; 2, 1, 2; 2, 2, 3; 2, 3, 4; 2, 4, 5; 2, 5, 1);\n" +
          kStadium + "solid a = extrusion (st; p; 0, 0, 1);\ntlo a;\n",
      "t.geo");
  const int t = g.tlos[0].node;
  EXPECT_EQ(g.num_surfaces(), 5);  // the plane z = 0, the offsets x = 0 and 0.5, the notch's two sides
  // Outside the line y = -2 the profile's x is -y - 2; along the half
  // circle about (1.5, 0) it is r - 2.
  for (const Vec3& base : {Vec3(0, -2, 0), Vec3(3.5, 0, 0)}) {
    const Vec3 out = base.y() < 0 ? Vec3(0, -1, 0) : Vec3(1, 0, 0);
    auto at = [&](double x, double y) { return Vec3(base + x * out + Vec3(0, 0, y)); };
    EXPECT_EQ(g.inside(t, at(0.3, 0.5)), Tri::Yes);
    EXPECT_EQ(g.inside(t, at(0.2, 0.8)), Tri::No);    // in the notch (x in (0.08, 0.38) at y 0.8)
    EXPECT_EQ(g.inside(t, at(0.02, 0.9)), Tri::Yes);  // the teeth beside it
    EXPECT_EQ(g.inside(t, at(0.47, 0.9)), Tri::Yes);
    EXPECT_EQ(g.inside(t, at(0.2, 0.3)), Tri::Yes);   // below its tip
    EXPECT_EQ(g.inside(t, at(0.6, 0.5)), Tri::No);
    EXPECT_EQ(g.inside(t, at(0.25, 1.1)), Tri::No);
  }
}

TEST(CsgExtrusion, StadiumErrors) {
  // A profile reaching the arcs' centres, and a profile that is not convex.
  EXPECT_EQ(error_of(kHead + "curve2d p = (4; -2, 0; -2, 1; 0, 1; 0, 0; 4; 2, 1, 2; 2, 2, 3; 2, 3, 4; 2, 4, 1);\n" +
                     kStadium + "solid a = extrusion (st; p; 0, 0, 1);\ntlo a;\n"),
            "t.geo:6:26: error: extrusion: curve2d 'p': point 1 lies 2 from the path towards the centre of an "
            "arc of radius 2: the sweep would cross itself");
  // Not convex, with an arc (an arc bulging inward into the square): a
  // Path node along a plane path (StadiumNotConvexArc), not yet along a
  // twisting one (d not normal to the path's plane).
  const std::string notch =
      "curve2d p = (5; 0, 0; 0, 1; 0.5, 1; 0.25, 0.5; 0.5, 0; 4; 2, 1, 2; 2, 2, 3; 3, 3, 4, 5; 2, 5, 1);\n";
  EXPECT_EQ(error_of(kHead + notch + kStadium + "solid a = extrusion (st; p; 0, 0, 1);\ntlo a;\n"), "(no error)");
  EXPECT_EQ(error_of(kHead + notch + kStadium + "solid a = extrusion (st; p; 0, 0.3, 1);\ntlo a;\n"),
            "t.geo:6:26: error: extrusion: curve2d 'p': segment 3 bulges inward: along a twisting path only "
            "convex profiles and polygons are supported yet");
  // d not normal to the path's plane: the profile twists (csg/sweep3d.h),
  // but d along the path where the half circles turn through y.
  EXPECT_EQ(error_of(kHead + "curve2d p = (4; 0, 0; 0, 1; 0.5, 1; 0.5, 0; 4; 2, 1, 2; 2, 2, 3; 2, 3, 4; 2, 4, 1);\n" +
                     kStadium + "solid a = extrusion (st; p; 0, 1, 1);\ntlo a;\n"),
            "(no error)");
  EXPECT_EQ(error_of(kHead + "curve2d p = (4; 0, 0; 0, 1; 0.5, 1; 0.5, 0; 4; 2, 1, 2; 2, 2, 3; 2, 3, 4; 2, 4, 1);\n" +
                     kStadium + "solid a = extrusion (st; p; 0, 1, 0);\ntlo a;\n"),
            "t.geo:6:22: error: extrusion: curve3d 'st': d (0, 1, 0) is parallel to the path at (3.5, 0, 0) "
            "(segment 2): it fixes no direction of the profile there");
}

// A profile with an arc bulging inward (the rectangle [0, 0.5] x [0, 1]
// whose right side is a notch through (0.25, 0.5)) along the stadium: one
// Path node (csg/revolution.h), the profile's point test in the path's
// coordinates, a surface per segment along the whole path.
TEST(CsgExtrusion, StadiumNotConvexArc) {
  const Geometry g = parse_string(
      kHead + "curve2d p = (5; 0, 0; 0, 1; 0.5, 1; 0.25, 0.5; 0.5, 0; 4; 2, 1, 2; 2, 2, 3; 3, 3, 4, 5; 2, 5, 1);\n" +
          kStadium + "solid a = extrusion (st; p; 0, 0, 1);\ntlo a;\n",
      "t.geo");
  ASSERT_EQ(g.revolutions.size(), 1u);
  EXPECT_EQ(g.revolutions[0].kind, Revolution::Kind::Path);
  const int t = g.tlos[0].node;
  // The notch's arc (a circle: equal legs) reaches x = (1 + 2 w 0.25) /
  // (2 + 2 w) = 0.382 at its middle (Netgen's weight w = 1 / sqrt 1.25).
  for (const Vec3& base : {Vec3(0, -2, 0), Vec3(3.5, 0, 0), Vec3(-3.5, 0, 0)}) {
    const Vec3 out = base.y() < 0 ? Vec3(0, -1, 0) : base.x() > 0 ? Vec3(1, 0, 0) : Vec3(-1, 0, 0);
    auto at = [&](double x, double y) { return Vec3(base + x * out + Vec3(0, 0, y)); };
    EXPECT_EQ(g.inside(t, at(0.1, 0.5)), Tri::Yes);
    EXPECT_EQ(g.inside(t, at(0.45, 0.5)), Tri::No);   // in the notch
    EXPECT_EQ(g.inside(t, at(0.45, 0.05)), Tri::Yes);  // the corners beside it
    EXPECT_EQ(g.inside(t, at(0.45, 0.95)), Tri::Yes);
    EXPECT_EQ(g.inside(t, at(-0.05, 0.5)), Tri::No);
    EXPECT_EQ(g.inside(t, at(0.2, 1.05)), Tri::No);
  }
  // A local model far from the notch's arc leaves its surface out (every
  // part of a Path node is box-tested: its control polygon reaches x 0.25).
  const Box b(Vec3(-0.01, -2.31, 0.49), Vec3(0.01, -2.29, 0.51));  // (x, y) = (0.3, 0.5): inside
  const LocalModel m = localize(g, g.nodes, t, b);
  EXPECT_EQ(m.state, Tri::Yes);
}

// A rounded rectangle (sides running into quarter circles tangentially)
// along the stadium: the whole closed profile is one surface (the signed
// distance to it in the path's coordinates), C1 everywhere, its gradient
// and Hessian those of its values, zero on the profile.
TEST(CsgExtrusion, StadiumRoundedProfileIsOneSurface) {
  const std::string rounded =
      "curve2d r = (12; -0.3, 0.2; -0.3, 0.4; -0.3, 0.6; -0.1, 0.6; 0.3, 0.6; 0.5, 0.6; 0.5, 0.4; 0.5, 0.2;\n"
      "  0.5, 0; 0.3, 0; -0.1, 0; -0.3, 0;\n"
      "  8; 2, 1, 2; 3, 2, 3, 4; 2, 4, 5; 3, 5, 6, 7; 2, 7, 8; 3, 8, 9, 10; 2, 10, 11; 3, 11, 12, 1);\n";
  const Geometry g = parse_string(kHead + rounded + kStadium + "solid a = extrusion (st; r; 0, 0, 1);\ntlo a;\n", "t.geo");
  ASSERT_EQ(g.num_surfaces(), 1);
  ASSERT_EQ(g.revolutions.size(), 1u);
  EXPECT_EQ(g.revolutions[0].kind, Revolution::Kind::Path);
  const Surface& f = g.surface(0);
  const int t = g.tlos[0].node;
  // Along the line y = -2 the profile's x is -y - 2; along the half circle
  // about (1.5, 0) it is r - 2.
  const double s = std::sqrt(0.5);
  for (const Vec3& base : {Vec3(0, -2, 0), Vec3(3.5, 0, 0), Vec3(1.5 + 2 * s, 2 * s, 0)}) {
    const Vec3 out = base.y() < -1 ? Vec3(0, -1, 0) : Vec3(base - Vec3(1.5, 0, 0)).normalized();
    auto at = [&](double x, double y) { return Vec3(base + x * out + Vec3(0, 0, y)); };
    // On the profile: a side, a corner arc's middle (centre (0.3, 0.4)).
    EXPECT_NEAR(f.value(at(0.5, 0.3)), 0, 1e-12);
    EXPECT_NEAR(f.value(at(0.3 + 0.2 * s, 0.4 + 0.2 * s)), 0, 1e-12);
    EXPECT_NEAR(f.value(at(0.1, 0.6)), 0, 1e-12);
    EXPECT_EQ(g.inside(t, at(0.1, 0.3)), Tri::Yes);
    EXPECT_EQ(g.inside(t, at(0.49, 0.59)), Tri::No);  // beyond the corner's arc
    EXPECT_EQ(g.inside(t, at(0.4, 0.5)), Tri::Yes);
    // Gradient and Hessian against central differences, inside and outside,
    // next to the sides and the corners.
    for (const Vec3& x : {at(0.45, 0.3), at(0.42, 0.52), at(0.55, 0.65), at(-0.25, 0.05), at(0.1, 0.65)}) {
      expect_derivatives(f, x, 1e-4);
      // The bounds hold at the point (a small box about it).
      const Box b = Box::around(x, 1e-3);
      EXPECT_GE(f.hessian_bound(b) + 1e-9, f.hessian(x).norm()) << x.transpose();
    }
  }
  // Its box: the stadium grown by the profile's reach, z in [0, 0.6].
  const Box bb = f.bounding_box();
  EXPECT_LE(bb.lo.z(), 0);
  EXPECT_GE(bb.hi.z(), 0.6);
  EXPECT_LE(bb.hi.x(), 4.5);
  EXPECT_GE(bb.hi.x(), 4.0);
}
