// Parser tests: every error with its exact message (file:line:col), the
// shipped examples, and the accepted format variants.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>
#include <set>
#include <string>
#include <vector>

#include "geom2d/geometry_check.h"
#include "geom2d/in2d_reader.h"

using namespace mg::geom2d;

namespace {

std::string error_of(const std::string& text) {
  try {
    parse_in2d(text, "t.in2d");
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

const char* kSquare =
    "splinecurves2dv2\n"
    "2\n"
    "points\n"
    "1 0 0\n"
    "2 1 0\n"
    "3 1 1\n"
    "4 0 1\n"
    "segments\n"
    "1 0 2 1 2\n"
    "1 0 2 2 3\n"
    "1 0 2 3 4\n"
    "1 0 2 4 1\n";

}  // namespace

TEST(Reader, SquareParses) {
  const Geometry2D g = parse_in2d(kSquare, "t.in2d");
  EXPECT_EQ(g.points.size(), 4u);
  ASSERT_EQ(g.curves.size(), 4u);
  EXPECT_EQ(g.num_domains(), 1);
  EXPECT_DOUBLE_EQ(g.grading, 2);
  // default bc: the number of the segment
  for (int i = 0; i < 4; ++i) EXPECT_EQ(g.curves[i].bc, i + 1);
  EXPECT_EQ(g.curves[1].v0, 1);
  EXPECT_EQ(g.curves[1].v1, 2);
  EXPECT_EQ(g.curves[2].loc.line, 11);
  EXPECT_EQ(g.domain(1).name, "default");
}

TEST(Reader, UnknownKeyword) {
  EXPECT_EQ(error_of("splinecurves2dv2\n2\npionts\n1 0 0\n"), "t.in2d:3:1: error: unknown keyword 'pionts'");
  EXPECT_EQ(error_of("splinecurves2dv2\n2\npoints\n1 0 0\n  materails\n"),
            "t.in2d:5:3: error: unknown keyword 'materails'");
}

TEST(Reader, UnknownFileType) {
  EXPECT_EQ(error_of("# comment\nsplinecurves3d\n1\n"),
            "t.in2d:2:1: error: unknown file type 'splinecurves3d', expected 'splinecurves2dv2', "
            "'splinecurves2dnew' or 'splinecurves2d'");
}

TEST(Reader, MissingPoint) {
  std::string t = kSquare;
  t.replace(t.find("1 0 2 3 4"), 9, "1 0 2 3 17");
  EXPECT_EQ(error_of(t), "t.in2d:11:9: error: point 17 does not exist");
}

TEST(Reader, DuplicatePoint) {
  std::string t = kSquare;
  t.replace(t.find("4 0 1"), 5, "2 0 1");
  EXPECT_EQ(error_of(t), "t.in2d:7:1: error: point 2 is defined twice (first at line 5)");
}

TEST(Reader, OpenBoundary) {
  std::string t = kSquare;
  t.erase(t.find("1 0 2 3 4\n"), 10);
  EXPECT_EQ(error_of(t),
            "t.in2d:10:1: error: the boundary of domain 1 is not closed: this segment ends at point 3 (1, 1), "
            "where no other segment of domain 1 continues");
}

TEST(Reader, OpenBoundaryOfSecondDomain) {
  // a separate triangle, domain 2, misses its last side
  const std::string t = std::string(kSquare) +
                        "points\n5 2 0\n6 3 0\n7 2.5 1\n"
                        "segments\n2 0 2 5 6\n2 0 2 6 7\n";
  EXPECT_EQ(error_of(t),
            "t.in2d:19:1: error: the boundary of domain 2 is not closed: this segment ends at point 7 (2.5, 1), "
            "where no other segment of domain 2 continues");
}

TEST(Reader, WrongOrientation) {
  std::string t =
      "splinecurves2dv2\n1\npoints\n1 0 0\n2 1 0\n3 0 1\n"
      "segments\n0 1 2 1 2\n0 1 2 2 3\n0 1 2 3 1\n";
  EXPECT_EQ(error_of(t),
            "t.in2d:8:1: error: domain 1 lies on the right of its boundary (its signed area is -0.5); "
            "the left domain number comes first on a segment line");
}

TEST(Reader, NonPositiveMaxh) {
  std::string t = kSquare;
  t.replace(t.find("2 1 0"), 5, "2 1 0 -maxh=0");
  EXPECT_EQ(error_of(t), "t.in2d:5:7: error: maxh must be positive, got 0");
  t = kSquare;
  t.replace(t.find("1 0 2 2 3"), 9, "1 0 2 2 3 -bc=2 -maxh=-0.5");
  EXPECT_EQ(error_of(t), "t.in2d:10:17: error: maxh must be positive, got -0.5");
  t = std::string(kSquare) + "materials\n1 steel -maxh=-1\n";
  EXPECT_EQ(error_of(t), "t.in2d:14:9: error: maxh must be positive, got -1");
  t = std::string(kSquare) + "materials\n1 steel -maxh=abc\n";
  EXPECT_EQ(error_of(t), "t.in2d:14:9: error: bad number in flag '-maxh=abc'");
}

TEST(Reader, BadNumbers) {
  std::string t = kSquare;
  t.replace(t.find("3 1 1"), 5, "3 1 1.2.5");
  EXPECT_EQ(error_of(t), "t.in2d:6:5: error: bad number '1.2.5', expected the y coordinate of a point");
  t = kSquare;
  t.replace(t.find("3 1 1"), 5, "3 1 y");
  EXPECT_EQ(error_of(t), "t.in2d:6:5: error: bad number 'y', expected the y coordinate of a point");
  t = kSquare;
  t.replace(t.find("1 0 2 2 3"), 9, "1 0 2 2.5 3");
  EXPECT_EQ(error_of(t), "t.in2d:10:7: error: bad integer '2.5', expected a point number");
  EXPECT_EQ(error_of("splinecurves2dv2\nfast\n"),
            "t.in2d:2:1: error: bad number 'fast', expected the grading factor after the file type");
  EXPECT_EQ(error_of("splinecurves2dv2\n1\npoints\n1 0\n"),
            "t.in2d:5:1: error: unexpected end of file, expected the y coordinate of a point");
}

TEST(Reader, UnknownFlagAndType) {
  std::string t = kSquare;
  t.replace(t.find("1 0 2 2 3"), 9, "1 0 2 2 3 -bd=2");
  EXPECT_EQ(error_of(t), "t.in2d:10:11: error: unknown flag '-bd=2' for a segment");
  t = kSquare;
  t.replace(t.find("1 0 2 2 3"), 9, "1 0 spline 2 3");
  EXPECT_EQ(error_of(t),
            "t.in2d:10:5: error: unknown segment type 'spline', expected 2, 3, 4, bsplinepoints or discretepoints");
  t = kSquare;
  t.replace(t.find("1 0 2 2 3"), 9, "1 0 bsplinepoints 3 9 1 0 1 0.5 1 1");
  EXPECT_EQ(error_of(t), "t.in2d:10:21: error: B-spline order must be between 2 and 8, got 9");
  t = kSquare;
  t.replace(t.find("1 0 2 2 3"), 9, "1 0 bsplinepoints 3 4 1 0 1 0.5 1 1");
  EXPECT_EQ(error_of(t), "t.in2d:10:19: error: a B-spline of order 4 needs at least 4 points, got 3");
}

TEST(Reader, DegenerateSegments) {
  std::string t = kSquare;
  t.replace(t.find("1 0 2 2 3"), 9, "1 0 2 2 2");
  EXPECT_EQ(error_of(t), "t.in2d:10:1: error: segment starts and ends at the same point");
  t = kSquare;
  t.replace(t.find("1 0 2 2 3"), 9, "1 1 2 2 3");
  EXPECT_EQ(error_of(t), "t.in2d:10:1: error: segment has domain 1 on both sides");
  t = kSquare;
  t.replace(t.find("1 0 2 2 3"), 9, "1 0 4 2 1 3");  // centre 1: |p2-p1|=1, |p3-p1|=sqrt 2
  EXPECT_EQ(error_of(t),
            "t.in2d:10:11: error: the end point of an arc is at distance 1.41421356237 from the centre, "
            "the start point at 1");
}

TEST(Reader, FlagsAndMaterials) {
  const std::string t =
      "splinecurves2dv2\n3\n"
      "points\n1 0 0 -maxh=0.01\n2 1 0\n3 1 1 -hpref\n4 0 1 2\n"  // "2": old refinement factor
      "segments\n"
      "1 0 2 1 2 -bc=7 -maxh=0.2 -bcname=bottom\n"
      "1 0 2 2 3\n"
      "  -bc=8\n"  // flags may continue on the next line
      "1 0 3 3 4 4\n"  // spline 3 -> 4 with control point 4?? no: control 4, end 4 -> rejected below
      ;
  // (the last line is a spline whose control point is its end point)
  EXPECT_EQ(error_of(t), "t.in2d:12:9: error: the control point of a spline must differ from its end points");

  const std::string ok =
      "splinecurves2dv2\n3\n"
      "points\n1 0 0 -maxh=0.01\n2 1 0\n3 1 1 -hpref\n4 0 1 2\n"
      "segments\n"
      "1 0 2 1 2 -bc=7 -maxh=0.2 -bcname=bottom\n"
      "1 0 2 2 3\n"
      "  -bc=8\n"
      "1 0 2 3 4\n"
      "1 0 2 4 1\n"
      "materials\n1 copper -maxh=0.05\n";
  const Geometry2D g = parse_in2d(ok, "t.in2d");
  EXPECT_DOUBLE_EQ(g.points[0].maxh, 0.01);
  EXPECT_TRUE(g.points[2].hpref);
  EXPECT_DOUBLE_EQ(g.points[3].ref, 2);
  EXPECT_EQ(g.curves[0].bc, 7);
  EXPECT_EQ(g.curves[0].bcname, "bottom");
  EXPECT_DOUBLE_EQ(g.curves[0].maxh, 0.2);
  EXPECT_EQ(g.curves[1].bc, 8);
  EXPECT_EQ(g.curves[2].bc, 3);
  EXPECT_EQ(g.domain(1).name, "copper");
  EXPECT_DOUBLE_EQ(g.domain(1).maxh, 0.05);
}

TEST(Reader, SplineAndArcTypes) {
  const std::string t =
      "splinecurves2dv2\n1\npoints\n1 1 0\n2 1 1\n3 0 1\n4 0 0\n"
      "segments\n"
      "1 0 3 1 2 3\n"       // quarter circle around 4, control point 2
      "1 0 2 3 4\n"
      "1 0 2 4 1\n";
  const Geometry2D g = parse_in2d(t, "t.in2d");
  EXPECT_EQ(g.curves[0].curve.kind(), CurveKind::Spline3);
  EXPECT_NEAR(g.curves[0].curve.weight(), std::sqrt(0.5), 1e-15);
  EXPECT_NEAR(g.curves[0].curve.length(), std::numbers::pi / 2, 1e-12);

  const std::string arc =
      "splinecurves2dv2\n1\npoints\n1 1 0\n2 0 0\n3 0 1\n"
      "segments\n1 0 4 1 2 3\n1 0 2 3 2\n1 0 2 2 1\n";
  const Geometry2D h = parse_in2d(arc, "t.in2d");
  EXPECT_EQ(h.curves[0].curve.kind(), CurveKind::Circle);
  EXPECT_NEAR(h.curves[0].curve.length(), std::numbers::pi / 2, 1e-15);
  EXPECT_NEAR(h.curves[0].curve.eval(0.5).norm(), 1, 1e-15);
}

TEST(Reader, BSplineByCoordinatesJoinsPoints) {
  const std::string t =
      "splinecurves2dv2\n1\npoints\n1 0 0\n2 2 0\n"
      "segments\n1 0 2 1 2\n"
      "1 0 bsplinepoints 4 3\n  2 0  2 1  0 1  0 0\n  -bc=2 -maxh=0.1\n";
  const Geometry2D g = parse_in2d(t, "t.in2d");
  ASSERT_EQ(g.curves.size(), 2u);
  EXPECT_EQ(g.points.size(), 2u);  // the B-spline ends on the points 2 and 1
  EXPECT_EQ(g.curves[1].v0, 1);
  EXPECT_EQ(g.curves[1].v1, 0);
  EXPECT_EQ(g.curves[1].bc, 2);
  EXPECT_DOUBLE_EQ(g.curves[1].maxh, 0.1);
  EXPECT_EQ(g.curves[1].curve.order(), 3);
}

TEST(Reader, CountedFormats) {
  const std::string t =
      "splinecurves2dnew\n1\n3\n1 0 0\n3 0 1 -maxh=0.1\n2 1 0\n"
      "3\n1 0 2 1 2 -bc=1\n1 0 2 2 3 -bc=2\n1 0 2 3 1 -bc=3\n"
      "1\n1 rubber -maxh=0.3\n";
  const Geometry2D g = parse_in2d(t, "t.in2d");
  EXPECT_EQ(g.curves.size(), 3u);
  EXPECT_EQ(g.domain(1).name, "rubber");
  EXPECT_DOUBLE_EQ(g.points[g.point_index(3)].maxh, 0.1);

  const std::string old =
      "splinecurves2d\n1\n3\n0 0 1\n+1 0 1\n0 +1 1\n"
      "3\n1 0 2 1 2 1 -bc=1\n1 0 2 2 3 1\n1 0 2 3 1 1\n";
  const Geometry2D h = parse_in2d(old, "t.in2d");
  EXPECT_EQ(h.curves.size(), 3u);
  EXPECT_EQ(h.curves[1].bc, 2);
  EXPECT_EQ(h.points[1].x, Vec2(1, 0));
}

TEST(Reader, TabsCrLfAndByteOrderMark) {
  std::string t = "\xEF\xBB\xBF" + std::string(kSquare);
  for (std::size_t p = 0; (p = t.find('\n', p)) != std::string::npos; p += 2) t.replace(p, 1, "\r\n");
  for (std::size_t p = 0; (p = t.find(' ', p)) != std::string::npos;) t[p] = '\t';
  const Geometry2D g = parse_in2d(t, "t.in2d");
  EXPECT_EQ(g.curves.size(), 4u);
  std::string bad = t;
  bad.replace(bad.find("1\t0\t2\t3\t4"), 9, "1\t0\t2\t3\t9");
  EXPECT_EQ(error_of(bad), "t.in2d:11:9: error: point 9 does not exist");
}

TEST(Reader, ShippedExamplesParse) {
  const std::filesystem::path dir = std::filesystem::path(MESHER_SOURCE_DIR) / "examples" / "in2d";
  int n = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    if (e.path().extension() != ".in2d") continue;
    SCOPED_TRACE(e.path().string());
    Geometry2D g;
    EXPECT_NO_THROW(g = read_in2d(e.path().string()));
    EXPECT_GE(g.curves.size(), 2u);
    ++n;
  }
  EXPECT_GE(n, 6);
}

TEST(Reader, MissingFile) {
  try {
    read_in2d("/nonexistent/x.in2d");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "/nonexistent/x.in2d:1:1: error: cannot open the file");
  }
}

// Points at one place merge into the first one defined, also among many
// points on one vertical line (equal x: the case the old x-sweep handled in
// quadratic time). A 4000-gon on x = 0 and x = 1 with every left point
// written twice (the copy 1e-14 off) keeps exactly one vertex per place.
TEST(Reader, CoincidentPointsMergeOnAVerticalLine) {
  const int n = 2000;
  std::string t = "splinecurves2dv2\n2\npoints\n";
  int id = 1;
  std::vector<int> left, copy;
  char buf[128];
  for (int i = 0; i <= n; ++i) {
    std::snprintf(buf, sizeof buf, "%d 0 %.17g\n%d 1e-14 %.17g\n", id, 1.0 - double(i) / n, id + 1,
                  1.0 - double(i) / n);
    t += buf;
    left.push_back(id);
    copy.push_back(id + 1);
    id += 2;
  }
  std::snprintf(buf, sizeof buf, "%d 1 0\n%d 1 1\n", id, id + 1);
  t += buf;
  t += "segments\n";
  // Down the left side alternating original and copy, then right and back.
  std::vector<int> loop;
  for (int i = 0; i <= n; ++i) loop.push_back(i % 2 ? copy[i] : left[i]);
  loop.push_back(id);
  loop.push_back(id + 1);
  for (size_t k = 0; k < loop.size(); ++k) {
    std::snprintf(buf, sizeof buf, "1 0 2 %d %d\n", loop[k], loop[(k + 1) % loop.size()]);
    t += buf;
  }
  const Geometry2D g = parse_in2d(t, "t.in2d");
  ASSERT_EQ(g.curves.size(), loop.size());
  std::set<int> used;
  for (const auto& c : g.curves) used.insert(c.v0), used.insert(c.v1);
  EXPECT_EQ(used.size(), loop.size());
  // Every left curve vertex is an original (the copies merged into them).
  for (size_t k = 0; k + 2 < loop.size(); ++k) {
    const int v = g.curves[k].v0;
    EXPECT_EQ(g.points[v].x.x(), 0.0) << "curve " << k;
  }
}
