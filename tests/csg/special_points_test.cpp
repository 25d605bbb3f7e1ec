// Known answers for crosspoints and extremal points (section 3).
#include <gtest/gtest.h>

#include <cstdio>

#include "csg/parse.h"
#include "csg/special_points.h"

using namespace mg::csg;

namespace {
Geometry example(const std::string& name) {
  return parse_file(std::string(MESHER_SOURCE_DIR) + "/examples/csg/" + name);
}
void print_levels(const char* what, const BisectionStats& st) {
  std::printf("%s boxes per level:", what);
  for (long n : st.boxes_per_level) std::printf(" %ld", n);
  std::printf("  (newton %ld, rejected %ld, unresolved %ld, dup %ld)\n", st.newton_runs,
              st.rejected_ill_conditioned, st.unresolved, st.duplicates);
}
}  // namespace

TEST(CsgSpecialPoints, CubeHasEightCorners) {
  Geometry g = example("cube.geo");
  BisectionStats st;
  auto pts = find_crosspoints(g, 0, {}, &st);
  print_levels("cube cross", st);
  ASSERT_EQ(pts.size(), 8u);
  for (const auto& p : pts)
    for (int k = 0; k < 3; ++k)
      EXPECT_TRUE(std::abs(p.p[k]) < 1e-12 || std::abs(p.p[k] - 10) < 1e-12) << p.p.transpose();
  BisectionStats se;
  EXPECT_EQ(find_extremal_points(g, 0, {}, &se).size(), 0u);
  print_levels("cube extremal", se);
}

TEST(CsgSpecialPoints, PaperSection34) {
  Geometry g = example("p3_cubespheres.geo");
  BisectionStats st;
  auto pts = find_crosspoints(g, 0, {}, &st);
  print_levels("p3 cross", st);
  EXPECT_EQ(pts.size(), 24u);
  BisectionStats se;
  auto ext = find_extremal_points(g, 0, {}, &se);
  print_levels("p3 extremal", se);
  EXPECT_EQ(ext.size(), 24u);
}
