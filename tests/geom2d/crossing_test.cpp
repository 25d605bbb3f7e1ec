// Crossing curves: decided with the exact orient2d on refined polylines.
#include <gtest/gtest.h>

#include <string>

#include "geom2d/in2d_reader.h"

using namespace mg::geom2d;

namespace {

std::string error_of(const std::string& text) {
  try {
    parse_in2d(text, "x.in2d");
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

// Unit square (domain 1) with a circular hole of radius 0.25 around (cx, cy)
// made of four exact spline quarters.
std::string square_with_hole(const std::string& cx, const std::string& cy) {
  auto num = [](double v) {
    char b[64];
    std::snprintf(b, sizeof b, "%.17g", v);
    return std::string(b);
  };
  const double x = std::stod(cx), y = std::stod(cy), r = 0.25;
  auto pt = [&](int n, double px, double py) { return std::to_string(n) + " " + num(px) + " " + num(py) + "\n"; };
  return "splinecurves2dv2\n1\npoints\n" + pt(1, 0, 0) + pt(2, 1, 0) + pt(3, 1, 1) + pt(4, 0, 1) +
         pt(5, x + r, y) + pt(6, x, y - r) + pt(7, x - r, y) + pt(8, x, y + r) + pt(9, x + r, y - r) +
         pt(10, x - r, y - r) + pt(11, x - r, y + r) + pt(12, x + r, y + r) +
         "segments\n"
         "1 0 2 1 2\n1 0 2 2 3\n1 0 2 3 4\n1 0 2 4 1\n"
         "1 0 3 5 9 6\n1 0 3 6 10 7\n1 0 3 7 11 8\n1 0 3 8 12 5\n";
}

}  // namespace

TEST(Crossing, PolygonalHoleThroughTheBoundary) {
  const std::string t =
      "splinecurves2dv2\n1\npoints\n1 0 0\n2 1 0\n3 1 1\n4 0 1\n"
      "5 0.8 0.4\n6 0.8 0.6\n7 1.2 0.6\n8 1.2 0.4\n"
      "segments\n1 0 2 1 2\n1 0 2 2 3\n1 0 2 3 4\n1 0 2 4 1\n"
      "1 0 2 5 6\n1 0 2 6 7\n1 0 2 7 8\n1 0 2 8 5\n";
  EXPECT_EQ(error_of(t), "x.in2d:18:1: error: this segment crosses the segment of line 14 near (1, 0.6)");
}

TEST(Crossing, TouchingAtAPointThatIsNoVertex) {
  // the hole's corner lies exactly on the right side: exact predicates see it
  const std::string t =
      "splinecurves2dv2\n1\npoints\n1 0 0\n2 1 0\n3 1 1\n4 0 1\n"
      "5 0.5 0.5\n6 0.75 0.75\n7 1 0.5\n8 0.75 0.25\n"
      "segments\n1 0 2 1 2\n1 0 2 2 3\n1 0 2 3 4\n1 0 2 4 1\n"
      "1 0 2 5 6\n1 0 2 6 7\n1 0 2 7 8\n1 0 2 8 5\n";
  EXPECT_EQ(error_of(t), "x.in2d:18:1: error: this segment crosses the segment of line 14 near (1, 0.5)");
}

TEST(Crossing, SplineHoleNearMissAndCrossing) {
  EXPECT_EQ(error_of(square_with_hole("0.5", "0.5")), "(no error)");
  // the circle comes within 1e-9 of the bottom side: no crossing
  EXPECT_EQ(error_of(square_with_hole("0.5", "0.250000001")), "(no error)");
  // 1e-9 below: it crosses the bottom side
  const std::string e = error_of(square_with_hole("0.5", "0.249999999"));
  EXPECT_EQ(e.substr(0, e.find(" near")), "x.in2d:22:1: error: this segment crosses the segment of line 17");
  // clearly through the left side
  const std::string f = error_of(square_with_hole("0.1", "0.5"));
  EXPECT_EQ(f.substr(0, f.find(" near")), "x.in2d:23:1: error: this segment crosses the segment of line 20");
}

TEST(Crossing, SelfIntersectingBSpline) {
  // the cubic with control polygon (2,0) (-1,1) (3,1) (0,0) makes a loop
  const std::string t =
      "splinecurves2dv2\n1\npoints\n1 0 0\n2 2 0\n"
      "segments\n1 0 2 1 2\n"
      "1 0 bsplinepoints 4 4 2 0 -1 1 3 1 0 0\n";
  const std::string e = error_of(t);
  EXPECT_EQ(e.substr(0, e.find(" near")), "x.in2d:8:1: error: this segment intersects itself");
}

TEST(Crossing, SharedEndPointsAreNoCrossing) {
  // lens: two arcs with the same two end points; L-shape with an interface
  EXPECT_NO_THROW(read_in2d(std::string(MESHER_SOURCE_DIR) + "/examples/in2d/lens.in2d"));
  EXPECT_NO_THROW(read_in2d(std::string(MESHER_SOURCE_DIR) + "/examples/in2d/lshape_two_materials.in2d"));
  // two squares side by side whose sides overlap on x = 1, 0.5 <= y <= 1,
  // without sharing end points (the corner (1, 1) of the first lies on the
  // side of the second): found exactly
  const std::string t =
      "splinecurves2dv2\n1\npoints\n1 0 0\n2 1 0\n3 1 1\n4 0 1\n5 1 0.5\n6 2 0.5\n7 2 1.5\n8 1 1.5\n"
      "segments\n1 0 2 1 2\n1 0 2 2 3\n1 0 2 3 4\n1 0 2 4 1\n"
      "2 0 2 5 6\n2 0 2 6 7\n2 0 2 7 8\n2 0 2 8 5\n";
  EXPECT_EQ(error_of(t), "x.in2d:20:1: error: this segment crosses the segment of line 15 near (1, 1)");
}
