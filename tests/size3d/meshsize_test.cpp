// The mesh-size file (Netgen's -meshsizefile) and its sources in the size
// field: parsing with file:line:col errors, h at a point source and along a
// segment, graded like the other sources; segments per edge.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>

#include "csg/parse.h"
#include "csg/parse_error.h"
#include "edges/subdivide.h"
#include "size3d/meshsize_file.h"
#include "size3d/size_field3d.h"

namespace {

using mg::size3d::MeshSizeFile;
using mg::size3d::parse_meshsize_file;

std::string error_of(const std::string& text) {
  try {
    parse_meshsize_file(text, "f.msz");
  } catch (const mg::csg::ParseError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(MeshSizeFile, ParsesPointsAndSegments) {
  const MeshSizeFile m = parse_meshsize_file("2  # points\n1 2 3 0.5\n-4e-1 5 6 .25\n1\n0 0 0 1 1 1 0.1\n", "f.msz");
  ASSERT_EQ(m.points.size(), 2u);
  ASSERT_EQ(m.segments.size(), 1u);
  EXPECT_EQ(m.points[1].p, mg::csg::Vec3(-0.4, 5, 6));
  EXPECT_EQ(m.points[1].h, 0.25);
  EXPECT_EQ(m.segments[0].b, mg::csg::Vec3(1, 1, 1));
  EXPECT_EQ(m.segments[0].h, 0.1);
  // The segment count may be missing when there are none.
  EXPECT_EQ(parse_meshsize_file("1\n0 0 0 1\n", "f.msz").points.size(), 1u);
  EXPECT_TRUE(parse_meshsize_file("0\n0\n", "f.msz").empty());
}

TEST(MeshSizeFile, ErrorsNameLineAndColumn) {
  EXPECT_EQ(error_of(""), "f.msz:1:1: error: expected the number of points, found the end of the file");
  EXPECT_EQ(error_of("1.5\n"),
            "f.msz:1:1: error: expected the number of points (an integer from 0 to 100000000), found '1.5'");
  EXPECT_EQ(error_of("1\n  0 0 zero 1\n"), "f.msz:2:7: error: expected z (a number), found 'zero'");
  EXPECT_EQ(error_of("1\n0 0 0 -2\n"), "f.msz:2:7: error: the mesh size h must be > 0");
  EXPECT_EQ(error_of("0\n2\n0 0 0 1 1 1 0.5\n"), "f.msz:4:1: error: expected x1, found the end of the file");
  EXPECT_EQ(error_of("0\n0\nextra"), "f.msz:3:1: error: unexpected 'extra' after the 0 segments");
}

TEST(MeshSizeFile, SourcesAreGradedLikeTheOthers) {
  const mg::csg::Geometry g =
      mg::csg::parse_string("algebraic3d\nsolid b = orthobrick (0, 0, 0; 10, 10, 10);\ntlo b;\n", "box.geo");
  mg::edges::EdgeSet es;
  mg::size3d::SizeOptions opt;
  opt.maxh = 2;
  opt.grading = 0.3;
  auto m = std::make_shared<MeshSizeFile>();
  m->points.push_back({{5, 5, 5}, 0.2});
  m->points.push_back({{1, 1, 1}, 3});  // above the global h: no effect
  m->segments.push_back({{1, 9, 9}, {9, 9, 9}, 0.1});
  opt.meshsize = m;
  const mg::size3d::SizeField3d f(g, es, opt);
  EXPECT_DOUBLE_EQ(f.h({5, 5, 5}), 0.2);
  EXPECT_NEAR(f.h({5, 5, 6}), 0.2 + 0.3 * 1, 1e-12);
  EXPECT_DOUBLE_EQ(f.h({1, 1, 1}), 2);
  // Along the segment within 0.25 g h of its h (samples h / 2 apart).
  for (double x = 1; x <= 9; x += 0.37) {
    EXPECT_GE(f.h({x, 9, 9}), 0.1 - 1e-12);
    EXPECT_LE(f.h({x, 9, 9}), 0.1 + 0.25 * 0.3 * 0.1 + 1e-12) << x;
  }
  EXPECT_NEAR(f.h({5, 9, 8}), 0.1 + 0.3, 0.01);
  mg::size3d::SizeOptions po;
  po.maxh = 2;
  const mg::size3d::SizeField3d plain(g, es, po);
  EXPECT_DOUBLE_EQ(plain.h({5, 5, 5}), 2);
}

TEST(MeshSizeFile, SegmentsPerEdgeLimitsAnEdgesH) {
  mg::edges::SizeRules r;
  r.global = 20;
  r.surface_maxh = {INFINITY, INFINITY};
  mg::edges::Edge e;
  e.surfaces = {0, 1};
  e.length = 10;
  EXPECT_EQ(r.edge_limit(e), 20);
  r.segments_per_edge = 4;
  EXPECT_EQ(r.edge_limit(e), 2.5);
  r.segments_per_edge = 0.3;  // Netgen's very coarse: h up to 33
  EXPECT_EQ(r.edge_limit(e), 20);
}
