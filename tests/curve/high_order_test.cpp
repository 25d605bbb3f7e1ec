// The quadratic elements themselves (mesh/high_order.h) and the fold repair
// (curve/fold_repair.h) on hand-made elements whose answers are known.
#include <gtest/gtest.h>

#include <cmath>

#include "curve/fold_repair.h"
#include "mesh/element_quality.h"
#include "mesh/high_order.h"

namespace {

mg::Mesh one_tet(const mg::Vec3& apex) {
  mg::Mesh m(3);
  m.add_point({0, 0, 0});
  m.add_point({1, 0, 0});
  m.add_point({0, 1, 0});
  m.add_point(apex);
  m.add_tet({{0, 1, 2, 3}, 1});
  return m;
}

// The mid node of edge (a, b) of m's only tet.
mg::Index mid_of(const mg::Mesh& m, const mg::SecondOrder& so, int a, int b) {
  for (int e = 0; e < 6; ++e)
    if ((mg::kTetEdges[e][0] == a && mg::kTetEdges[e][1] == b) || (mg::kTetEdges[e][0] == b && mg::kTetEdges[e][1] == a))
      return so.tet[0][size_t(e)] - m.num_points();
  return -1;
}

TEST(HighOrder, StraightTetHasRatioOneAndItsOwnVolume) {
  const mg::Mesh m = one_tet({0.2, 0.3, 0.9});
  const mg::SecondOrder so = mg::make_second_order(m);
  ASSERT_EQ(so.num_nodes(), 6);
  const auto x = mg::tet_nodes(m, so, 0);
  EXPECT_NEAR(mg::min_tet_jacobian_ratio(x), 1.0, 1e-13);
  EXPECT_NEAR(mg::curved_tet_volume(x), mg::tet_volume(x[0], x[1], x[2], x[3]), 1e-15);
}

TEST(HighOrder, NeighboursShareTheirEdgesMidNodes) {
  mg::Mesh m = one_tet({0, 0, 1});
  m.add_point({0.4, 0.4, -1});
  m.add_tet({{0, 2, 1, 4}, 1});  // below the shared face (0, 1, 2)
  m.add_triangle({{0, 1, 3}, -1, 0});
  const mg::SecondOrder so = mg::make_second_order(m);
  EXPECT_EQ(so.num_nodes(), 9);  // 6 + 3 new edges; the triangle adds none
  for (int e = 0; e < 3; ++e) EXPECT_LT(so.triangle[0][size_t(e)], m.num_points() + 9);
}

// Nodes placed by the quadratic map F(x, y, z) = (x + 0.2 x^2, y, z): the P2
// interpolation of a quadratic map is the map, so the element's volume is
// the integral of det F' = 1 + 0.4 x over the unit tet, 1/6 + 0.4/24.
TEST(HighOrder, CurvedVolumeIsExactForAQuadraticMap) {
  mg::Mesh m = one_tet({0, 0, 1});
  mg::SecondOrder so = mg::make_second_order(m);
  auto F = [](mg::Vec3 p) { return mg::Vec3{p[0] + 0.2 * p[0] * p[0], p[1], p[2]}; };
  for (mg::Index i = 0; i < m.num_points(); ++i) m.point(i) = F(m.point(i));
  for (mg::Vec3& p : so.nodes) p = F(p);
  const auto x = mg::tet_nodes(m, so, 0);
  EXPECT_NEAR(mg::curved_tet_volume(x), 1.0 / 6 + 0.4 / 24, 1e-14);
  // det F' / det of the straight image: (1 + 0.4 x) / 1.2 at x = 0 and 1.
  const double at_origin = mg::tet_jacobian_ratio(x, {1, 0, 0, 0});
  const double at_x1 = mg::tet_jacobian_ratio(x, {0, 1, 0, 0});
  EXPECT_NEAR(at_origin, 1 / 1.2, 1e-13);
  EXPECT_NEAR(at_x1, 1.4 / 1.2, 1e-13);
}

TEST(FoldRepair, PullsBackTheMidNodesOfAFoldedTet) {
  // A flat tet (height 0.1) whose base edges bend up past the apex.
  const mg::Mesh m = one_tet({0.25, 0.25, 0.1});
  mg::SecondOrder so = mg::make_second_order(m);
  const int base[3][2] = {{0, 1}, {1, 2}, {0, 2}};
  for (const auto& e : base) so.nodes[size_t(mid_of(m, so, e[0], e[1]))][2] += 0.3;
  const mg::SecondOrder bent = so;
  ASSERT_LT(mg::min_tet_jacobian_ratio(mg::tet_nodes(m, so, 0)), 0.0);
  mg::curve::CurveStats st;
  mg::curve::repair_folds(m, so, st);
  EXPECT_GT(mg::min_tet_jacobian_ratio(mg::tet_nodes(m, so, 0)), mg::curve::kMinJacobianRatio);
  EXPECT_GT(st.min_jacobian_ratio, mg::curve::kMinJacobianRatio);
  EXPECT_EQ(st.corrected_tets, 1);
  EXPECT_EQ(st.pulled_back_nodes, 3);
  EXPECT_GE(st.rounds, 1);
  for (const auto& e : base) {
    // Still on the way from the straight midpoint to where it was bent, and
    // some of the bend kept unless the tet had to be made straight.
    const size_t k = size_t(mid_of(m, so, e[0], e[1]));
    const double s = (so.nodes[k][2] - 0.0) / (bent.nodes[k][2] - 0.0);
    EXPECT_GE(s, 0.0);
    EXPECT_LT(s, 1.0);
    EXPECT_DOUBLE_EQ(so.nodes[k][0], bent.nodes[k][0]);
  }
  EXPECT_EQ(st.straightened_tets, 0) << "a bend of 0.3 over a height of 0.1 can keep 1/4 of it";
}

TEST(FoldRepair, LeavesAValidCurvedTetAlone) {
  const mg::Mesh m = one_tet({0.25, 0.25, 1});
  mg::SecondOrder so = mg::make_second_order(m);
  so.nodes[size_t(mid_of(m, so, 0, 1))][2] -= 0.05;  // bulging out of the base
  const mg::SecondOrder before = so;
  mg::curve::CurveStats st;
  mg::curve::repair_folds(m, so, st);
  EXPECT_EQ(st.corrected(), 0);
  EXPECT_EQ(st.rounds, 0);
  EXPECT_EQ(so.nodes, before.nodes);
  EXPECT_GT(st.volume, mg::tet_volume(m.point(0), m.point(1), m.point(2), m.point(3)));
}

TEST(FoldRepair, PlaneTriangleFoldIsRepaired) {
  mg::Mesh m(2);
  m.add_point({0, 0, 0});
  m.add_point({1, 0, 0});
  m.add_point({0.5, 0.2, 0});
  m.add_triangle({{0, 1, 2}, -1, 1});
  m.add_segment({{0, 1}, 1, 1, 0});
  mg::SecondOrder so = mg::make_second_order(m);
  so.nodes[size_t(so.segment[0] - m.num_points())][1] = 0.5;  // beyond the opposite corner
  ASSERT_LT(mg::min_triangle_jacobian_ratio(mg::triangle_nodes(m, so, 0), true), 0.0);
  mg::curve::CurveStats st;
  mg::curve::repair_folds(m, so, st);
  EXPECT_EQ(st.corrected_triangles, 1);
  EXPECT_GT(mg::min_triangle_jacobian_ratio(mg::triangle_nodes(m, so, 0), true), mg::curve::kMinJacobianRatio);
  EXPECT_GT(st.volume, 0.0);  // the curved area
  EXPECT_LT(st.volume, 0.1);  // below the straight triangle's: the curve bends into it
}

}  // namespace
