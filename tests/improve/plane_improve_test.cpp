// The whole 2D improvement on front meshes and perturbed grids.
#include <gtest/gtest.h>

#include <cmath>

#include "check/quality.h"
#include "improve/plane_improve.h"
#include "improve_meshes.h"

namespace mg::improve {
namespace {

using test::valid;

void expect_boundary_kept(const Mesh& before, const Mesh& after) {
  ASSERT_EQ(before.num_points(), after.num_points());
  const PlaneData d = plane_data(before);
  for (Index p = 0; p < before.num_points(); ++p)
    if (d.fixed[size_t(p)]) {
      EXPECT_EQ(before.point(p), after.point(p)) << "point " << p;
    }
  ASSERT_EQ(before.num_segments(), after.num_segments());
}

TEST(PlaneImprove, FrontMeshesGetBetter) {
  const std::vector<std::vector<front2d::test::Loop>> shapes = {
      {front2d::test::rectangle(0, 0, 1, 1), front2d::test::rectangle(0.3, 0.3, 0.7, 0.6, false)},
      {{{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}}},
      {front2d::test::regular_polygon(0, 0, 1, 17), front2d::test::regular_polygon(0.2, 0.1, 0.3, 9, false)},
  };
  for (size_t i = 0; i < shapes.size(); ++i) {
    const Mesh m = test::front_mesh(shapes[i], 0.09);
    ASSERT_GT(m.num_triangles(), 50) << "shape " << i;
    ASSERT_TRUE(valid(m));
    Mesh out = m;
    const PlaneImproveStats st = improve_plane(out, [](double, double) { return 0.09; });
    EXPECT_TRUE(valid(out)) << check::check_plane_mesh(out).to_string();
    expect_boundary_kept(m, out);
    EXPECT_LT(st.functional_after, st.functional_before);
    EXPECT_GE(st.min_angle_after, st.min_angle_before);
    EXPECT_NEAR(st.min_angle_after, check::triangle_mesh_quality(out).min_angle, 1e-9);
    EXPECT_NEAR(check::triangle_mesh_quality(out).area, check::triangle_mesh_quality(m).area,
                1e-12 * check::triangle_mesh_quality(m).area);
    EXPECT_GE(st.min_angle_after, 30.0) << "shape " << i;
  }
}

TEST(PlaneImprove, EachStepAloneKeepsValidity) {
  const Mesh grid = test::jittered(samples::two_domain_rectangle(8), 0.3 / 8, 21);
  const Mesh jack = test::jittered(test::union_jack(8), 0.3 / 8, 22);  // valences 4 and 8
  for (int step = 0; step < 5; ++step) {
    const Mesh& m = step == 0 ? jack : grid;
    PlaneImproveOptions o;
    o.swap_valence = step == 0;
    o.swap_angle = step == 1;
    o.laplace = step == 2;
    o.jacobi = step == 3;
    o.optimize = step == 4;
    Mesh out = m;
    const PlaneImproveStats st = improve_plane(out, [](double, double, int d) { return d == 1 ? 0.1 : 0.15; }, o);
    EXPECT_TRUE(valid(out)) << "step " << step;
    expect_boundary_kept(m, out);
    EXPECT_GT(st.moves + st.swaps, 0) << "step " << step;
    if (step == 1) {
      EXPECT_GT(st.min_angle_after, st.min_angle_before);
    }
    if (step == 4) {
      EXPECT_LT(st.functional_after, st.functional_before);
    }
  }
}

// A sequence repeats steps within a sweep; the functional keeps falling.
TEST(PlaneImprove, SequenceOfSteps) {
  const Mesh m = test::front_mesh({front2d::test::regular_polygon(0, 0, 1, 11)}, 0.12);
  ASSERT_GT(m.num_triangles(), 50);
  PlaneImproveOptions o;
  o.sequence = "oooo";
  o.sweeps = 1;
  Mesh a = m;
  const PlaneImproveStats one = improve_plane(a, [](double, double) { return 0.12; }, o);
  o.sequence = "oooooooo";
  Mesh b = m;
  const PlaneImproveStats two = improve_plane(b, [](double, double) { return 0.12; }, o);
  EXPECT_EQ(one.swaps + two.swaps, 0);
  EXPECT_LT(one.functional_after, one.functional_before);
  EXPECT_LE(two.functional_after, one.functional_after);
  EXPECT_TRUE(valid(a) && valid(b));
  o.sequence = "vajlo";
  Mesh c = m;
  const PlaneImproveStats all = improve_plane(c, [](double, double) { return 0.12; }, o);
  EXPECT_TRUE(valid(c));
  expect_boundary_kept(m, c);
  EXPECT_GT(all.moves, 0);
}

// Property: on strongly perturbed grids (near-degenerate triangles) every
// step, in any order, keeps the mesh valid and the boundary in place.
TEST(PlaneImprove, RandomPerturbedMeshesStayValid) {
  int tried = 0;
  for (unsigned seed = 1; seed <= 60; ++seed) {
    const Mesh m = test::jittered(samples::two_domain_rectangle(7), 0.4 / 7, seed);
    if (!valid(m)) continue;  // the jitter may invert a triangle; such starts are skipped
    ++tried;
    PlaneImproveOptions o;
    o.sequence = seed % 2 ? "jlovaoa" : "avojl";
    o.sweeps = 2;
    o.jacobi_damping = 1.0;
    Mesh out = m;
    improve_plane(out, [](double x, double, int) { return 0.05 + 0.1 * x; }, o);
    EXPECT_TRUE(valid(out)) << "seed " << seed << ": " << check::check_plane_mesh(out).to_string();
    expect_boundary_kept(m, out);
  }
  EXPECT_GE(tried, 10);
}

TEST(PlaneImprove, ZeroSweepsChangeNothing) {
  const Mesh m = test::jittered(samples::unit_square(5), 0.05);
  Mesh out = m;
  PlaneImproveOptions o;
  o.sweeps = 0;
  const PlaneImproveStats st = improve_plane(out, [](double, double) { return 0.2; }, o);
  EXPECT_EQ(st.moves + st.swaps, 0);
  EXPECT_EQ(st.functional_before, st.functional_after);
  for (Index p = 0; p < m.num_points(); ++p) EXPECT_EQ(m.point(p), out.point(p));
}

}  // namespace
}  // namespace mg::improve
