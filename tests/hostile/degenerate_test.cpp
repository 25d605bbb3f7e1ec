// Geometric degeneracies (issue 9, "Hostile and degenerate input") through
// the mesher program, for the CSG stages that exist (special points and
// edges, --stage edges) and the plane pipeline: each ends in a valid result
// or a clear error within the ctest timeout, never a crash or a hang.
// Touching primitives must give their point of contact as a special point
// (section 2.2: a degenerate point where the surfaces are tangent).
// An h far below the object's size is refused at once with an estimate of
// the element count (app/size_estimate.h) unless --force.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "../app/run_mesher.h"

namespace fs = std::filesystem;
using mesher_test::mesher;
using mesher_test::Result;
using mesher_test::tmp;

namespace {

const std::string kSrc = MESHER_SOURCE_DIR;

fs::path geo(const std::string& name, const std::string& body) {
  const fs::path p = tmp(name + ".geo");
  std::ofstream(p) << "algebraic3d\n" << body;
  return p;
}

// The point lines of a .vtu written by mesher ("x y z" each).
std::vector<std::string> vtu_points(const fs::path& p) {
  const std::string s = mesher_test::slurp(p);
  std::vector<std::string> v;
  const size_t a = s.find("<Points>");
  if (a == std::string::npos) return v;
  size_t i = s.find('>', s.find("<DataArray", a)) + 1;
  const size_t end = s.find("</DataArray>", i);
  while (i < end) {
    size_t j = s.find('\n', i);
    if (j == std::string::npos || j > end) j = end;
    if (j > i) v.push_back(s.substr(i, j - i));
    i = j + 1;
  }
  return v;
}

// Runs the edge stage on the solid; expects success and returns the points.
std::vector<std::string> edge_stage_points(const std::string& name, const std::string& body) {
  const fs::path in = geo(name, body), out = tmp(name + ".vtu");
  const Result r = mesher(in.string() + " --stage edges -q -o " + out.string());
  EXPECT_EQ(r.status, 0) << name << ": " << r.err;
  return vtu_points(out);
}

bool has(const std::vector<std::string>& pts, const std::string& p) {
  for (const std::string& q : pts)
    if (q == p) return true;
  return false;
}

TEST(Degenerate, TangentSpheresMeetInOneSpecialPoint) {
  const auto pts = edge_stage_points("tangent_spheres", "solid s = sphere(0, 0, 0; 1) or sphere(2, 0, 0; 1);\ntlo s;\n");
  EXPECT_TRUE(has(pts, "1 0 0")) << pts.size() << " points";
}

TEST(Degenerate, SphereTouchingAPlane) {
  const auto pts =
      edge_stage_points("sphere_plane", "solid s = sphere(0, 0, 0; 1) and plane(0, 0, 1; 0, 0, 1);\ntlo s;\n");
  EXPECT_TRUE(has(pts, "0 0 1")) << pts.size() << " points";
}

TEST(Degenerate, SphereTouchingABoxFace) {
  const auto pts =
      edge_stage_points("sphere_box", "solid s = orthobrick(-1, -1, -1; 1, 1, 1) or sphere(0, 0, 2; 1);\ntlo s;\n");
  EXPECT_TRUE(has(pts, "0 0 1"));
  EXPECT_TRUE(has(pts, "1 1 1"));
  EXPECT_EQ(pts.size(), 9u);
}

TEST(Degenerate, CoincidentPlanesWithOppositeNormalsGiveAFlatSolid) {
  // z <= 0 and z >= 0 inside a box: a zero-volume solid (the square z = 0)
  const auto pts = edge_stage_points(
      "opposite_planes",
      "solid s = orthobrick(0, 0, -1; 1, 1, 1) and plane(0, 0, 0; 0, 0, 1) and plane(0, 0, 0; 0, 0, -1);\ntlo s;\n");
  for (const char* c : {"0 0 0", "0 1 0", "1 0 0", "1 1 0"}) EXPECT_TRUE(has(pts, c)) << c;
}

TEST(Degenerate, CylinderTangentToABoxFace) {
  // the cylinder (axis y = 1, z = 3, radius 1) touches the top z = 2 of the
  // box along a segment; its ends are special points
  const auto pts = edge_stage_points("cylinder_box",
                                     "solid c = cylinder(-1, 1, 3; 5, 1, 3; 1) and plane(0, 0, 0; -1, 0, 0) and "
                                     "plane(4, 0, 0; 1, 0, 0);\nsolid s = orthobrick(0, 0, 0; 4, 2, 2) or c;\ntlo s;\n");
  EXPECT_TRUE(has(pts, "0 1 2"));
  EXPECT_TRUE(has(pts, "4 1 2"));
}

// Regression: the faces of an edge were sampled at the middle of its curve,
// here (0, 1, 2) on the box edge x = 0, z = 2, exactly where the cylinder's
// end disc touches it; there the top face is no boundary, and the edge got
// the disc's plane on both sides. Every edge must carry a face on each of
// its two surfaces (the report's edge_list).
TEST(Degenerate, EdgeThroughATouchingPointGetsTheFacesOfBothSurfaces) {
  const fs::path in = geo("cylinder_box_faces",
                          "solid c = cylinder(-1, 1, 3; 5, 1, 3; 1) and plane(0, 0, 0; -1, 0, 0) and "
                          "plane(4, 0, 0; 1, 0, 0);\nsolid s = orthobrick(0, 0, 0; 4, 2, 2) or c;\ntlo s;\n");
  const fs::path rep = tmp("cylinder_box_faces.json");
  const Result r = mesher(in.string() + " --stage edges -q -o " + tmp("cbf.vtu").string() + " --report " +
                          rep.string());
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string j = mesher_test::slurp(rep);
  int edges = 0;
  for (size_t at = j.find("{\"surfaces\": ["); at != std::string::npos;) {
    const size_t next = j.find("{\"surfaces\": [", at + 1);
    const std::string e = j.substr(at, next == std::string::npos ? std::string::npos : next - at);
    int a = -1, b = -1;
    ASSERT_EQ(std::sscanf(e.c_str(), "{\"surfaces\": [%d, %d]", &a, &b), 2) << e;
    bool on_a = false, on_b = false;
    for (size_t f = e.find("\"surface\": "); f != std::string::npos; f = e.find("\"surface\": ", f + 1)) {
      const int s = std::atoi(e.c_str() + f + 11);
      on_a = on_a || s == a;
      on_b = on_b || s == b;
    }
    EXPECT_TRUE(on_a && on_b) << e;
    ++edges;
    at = next;
  }
  // The 12 box edges, of which the top ones at x = 0 and x = 4 are split at
  // the points (0, 1, 2), (4, 1, 2) where the end discs touch them (special
  // points since csg::add_touching_crosspoints), and the 2 circles.
  EXPECT_EQ(edges, 16);
}

TEST(Degenerate, ZeroVolumeBrickIsAClearError) {
  const fs::path in = geo("flat_brick", "solid s = orthobrick(0, 0, 0; 1, 1, 0);\ntlo s;\n");
  const Result r = mesher(in.string() + " --stage edges -q -o " + tmp("flat.vtu").string());
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, in.string() + ":2:11: error: orthobrick: needs x1 < x2, y1 < y2 and z1 < z2\n");
}

TEST(Degenerate, EmptyIntersectionHasNoPoints) {
  const auto pts = edge_stage_points("empty", "solid s = sphere(0, 0, 0; 1) and sphere(5, 0, 0; 1);\ntlo s;\n");
  EXPECT_TRUE(pts.empty()) << pts.size();
}

TEST(Degenerate, HLargerThanTheObject) {
  const fs::path in = geo("unit_cube", "solid s = orthobrick(0, 0, 0; 1, 1, 1);\ntlo s;\n");
  const Result r = mesher(in.string() + " --stage edges -h 1000 -q -o " + tmp("big_h.vtu").string());
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(vtu_points(tmp("big_h.vtu")).size(), 8u);  // the corners; one segment per edge
  const Result p = mesher(kSrc + "/examples/in2d/square_hole.in2d -h 1000 -q -o " + tmp("big_h.vol").string());
  EXPECT_EQ(p.status, 0) << p.err;
}

TEST(Degenerate, HAThousandTimesSmallerIsRefusedWithAnEstimate) {
  // cube.geo is 10 wide: h = 0.01 would be about 1e9 tetrahedra
  const std::string cube = kSrc + "/examples/csg/cube.geo";
  const Result r = mesher(cube + " -h 0.01 -q -o " + tmp("tiny.vol").string());
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, cube + ": error: the mesh would have about 1e+09 tetrahedra (box size / h), more than "
                          "--max-elements 50000000; give a larger -h (or -maxh), --max-elements N or --force\n");
  EXPECT_FALSE(fs::exists(tmp("tiny.vol")));
  // the limit is an option
  const Result s = mesher(cube + " -h 0.01 --stage surface --max-elements 1000 -q -o " + tmp("tiny.vtu").string());
  EXPECT_EQ(s.status, 2);
  EXPECT_NE(s.err.find("about 6e+06 surface triangles"), std::string::npos) << s.err;
  // the plane pipeline: lens.in2d is about 1 x 1
  const std::string lens = kSrc + "/examples/in2d/lens.in2d";
  const Result p = mesher(lens + " -h 1e-5 -q -o " + tmp("tiny2.vol").string());
  EXPECT_EQ(p.status, 2);
  EXPECT_EQ(p.err.rfind(lens + ":1:1: error: the mesh would have about ", 0), 0u) << p.err;
  EXPECT_NE(p.err.find("triangles (box size / h), more than --max-elements 50000000"), std::string::npos);
  // the edge stage alone is small (length / h) and not refused
  const Result e = mesher(cube + " -h 0.01 --stage edges -q -o " + tmp("tiny_edges.vtu").string());
  EXPECT_EQ(e.status, 0) << e.err;
}

}  // namespace
