// Point moves: Laplace (Gauss-Seidel, Jacobi) and the minimisation of err.
#include <gtest/gtest.h>

#include <cmath>

#include "geom/predicates.h"
#include "improve/plane_smooth.h"
#include "improve_meshes.h"

namespace mg::improve {
namespace {

using test::jittered;
using test::valid;

// Max distance of the points from where they were in `ref`.
double max_shift(const PlaneData& d, const Mesh& ref) {
  double s = 0;
  for (Index p = 0; p < d.num_points(); ++p)
    s = std::max(s, std::hypot(d.p(p)[0] - ref.point(p)[0], d.p(p)[1] - ref.point(p)[1]));
  return s;
}

void expect_fixed_points_kept(const PlaneData& d, const Mesh& before) {
  for (Index p = 0; p < d.num_points(); ++p)
    if (d.fixed[size_t(p)]) {
      EXPECT_EQ(d.p(p)[0], before.point(p)[0]) << "point " << p;
      EXPECT_EQ(d.p(p)[1], before.point(p)[1]) << "point " << p;
    }
}

Mesh to_mesh(const PlaneData& d, Mesh m) {
  write_back(d, m);
  return m;
}

TEST(PlaneSmooth, FixedPointsAreTheBoundary) {
  const Mesh m = samples::two_domain_rectangle(4);
  const PlaneData d = plane_data(m);
  for (Index p = 0; p < m.num_points(); ++p) {
    const double x = m.point(p)[0], y = m.point(p)[1];
    const bool boundary = x == 0 || x == 2 || y == 0 || y == 1 || x == 1;  // x = 1: the interface
    EXPECT_EQ(bool(d.fixed[size_t(p)]), boundary) << x << " " << y;
  }
}

TEST(PlaneSmooth, GaussSeidelLowersSpringEnergyKeepsValidityAndBoundary) {
  const Mesh m = jittered(samples::unit_square(12), 0.3 / 12);
  ASSERT_TRUE(valid(m));
  PlaneData d = plane_data(m);
  const PlaneTopology topo = build_topology(d);
  double e = spring_energy(d);
  for (int sweep = 0; sweep < 3; ++sweep) {
    EXPECT_GT(laplace_gauss_seidel(d, topo), 0);
    const double e2 = spring_energy(d);
    EXPECT_LT(e2, e);
    e = e2;
    EXPECT_TRUE(valid(to_mesh(d, m)));
  }
  expect_fixed_points_kept(d, m);
}

TEST(PlaneSmooth, JacobiLowersSpringEnergyKeepsValidityAndBoundary) {
  const Mesh m = jittered(test::front_mesh({front2d::test::rectangle(0, 0, 1, 1),
                                            front2d::test::rectangle(0.3, 0.3, 0.6, 0.7, false)},
                                           0.08),
                          0.01);
  ASSERT_GT(m.num_triangles(), 50);
  ASSERT_TRUE(valid(m));
  PlaneData d = plane_data(m);
  double e = spring_energy(d);
  for (int sweep = 0; sweep < 3; ++sweep) {
    EXPECT_GT(laplace_jacobi(d, 0.5), 0);
    const double e2 = spring_energy(d);
    EXPECT_LT(e2, e);
    e = e2;
    EXPECT_TRUE(valid(to_mesh(d, m)));
  }
  expect_fixed_points_kept(d, m);
}

// The regular grid is the fixed point of Laplace smoothing on unit_square
// (every interior point is the centre of its six neighbours); both variants
// find it back from a perturbed start.
TEST(PlaneSmooth, GaussSeidelAndJacobiBothConverge) {
  const Mesh grid = samples::unit_square(6);
  const Mesh start = jittered(grid, 0.3 / 6, 3);
  PlaneData gs = plane_data(start), ja = plane_data(start);
  const PlaneTopology topo = build_topology(gs);
  const double initial = max_shift(gs, grid);
  ASSERT_GT(initial, 0.01);
  int gs_sweeps = 0, ja_sweeps = 0;
  while (max_shift(gs, grid) > 1e-8 && gs_sweeps < 500) laplace_gauss_seidel(gs, topo), ++gs_sweeps;
  while (max_shift(ja, grid) > 1e-8 && ja_sweeps < 500) laplace_jacobi(ja, 0.5), ++ja_sweeps;
  EXPECT_LT(max_shift(gs, grid), 1e-8);
  EXPECT_LT(max_shift(ja, grid), 1e-8);
  // Gauss-Seidel uses the new positions at once and needs fewer sweeps.
  EXPECT_LT(gs_sweeps, ja_sweeps);
}

TEST(PlaneSmooth, NonConvexStarIsNotInverted) {
  const Mesh m = test::nonconvex_star();
  ASSERT_TRUE(valid(m));
  PlaneData d = plane_data(m);
  ASSERT_FALSE(d.fixed[0]);
  // The unguarded step would invert triangle (p, R, F1).
  const double centre[2] = {3.62, 0};
  EXPECT_LT(pred::orient2d(centre, d.p(1), d.p(2)), 0);

  const PlaneTopology topo = build_topology(d);
  laplace_gauss_seidel(d, topo);
  EXPECT_TRUE(valid(to_mesh(d, m)));
  PlaneData j = plane_data(m);
  laplace_jacobi(j, 1.0);
  EXPECT_TRUE(valid(to_mesh(j, m)));
  PlaneData o = plane_data(m);
  optimize_points(o, topo, std::vector<double>(6, 1.0), FunctionalOptions{ShapeTerm::ScaleFree, 1, 1});
  EXPECT_TRUE(valid(to_mesh(o, m)));
  EXPECT_LT(o.p(0)[0], 0.1);  // never crossed the reflex corner
  PlaneData pm = plane_data(m);
  polish_min_angle(pm, topo, 60);
  EXPECT_TRUE(valid(to_mesh(pm, m)));
  EXPECT_GE(min_angle(pm), min_angle(plane_data(m)));
}

TEST(PlaneSmooth, PolishRaisesTheMinimumAngle) {
  const Mesh grid = jittered(samples::unit_square(10), 0.35 / 10, 13);
  const Mesh front = jittered(test::front_mesh({front2d::test::regular_polygon(0, 0, 1, 15)}, 0.1), 0.02, 14);
  for (const Mesh* m : {&grid, &front}) {
    ASSERT_TRUE(valid(*m));
    PlaneData d = plane_data(*m);
    const PlaneTopology topo = build_topology(d);
    const double start = min_angle(d);
    ASSERT_LT(start, 30);
    EXPECT_GT(polish_min_angle(d, topo, 34), 0);
    EXPECT_GT(min_angle(d), start);
    for (int sweep = 0; sweep < 3; ++sweep) {  // never falls
      const double before = min_angle(d);
      polish_min_angle(d, topo, 34);
      EXPECT_GE(min_angle(d), before);
    }
    EXPECT_TRUE(valid(to_mesh(d, *m)));
    expect_fixed_points_kept(d, *m);
  }
  // Points whose stars are all good enough stay.
  PlaneData d = plane_data(samples::unit_square(4));
  EXPECT_EQ(polish_min_angle(d, build_topology(d), 44.0), 0);  // the grid's angles: 45, 45, 90
}

TEST(PlaneFunctional, StarGradientMatchesDifferences) {
  const Mesh m = jittered(samples::unit_square(5), 0.25 / 5, 11);
  const PlaneData d = plane_data(m);
  const PlaneTopology topo = build_topology(d);
  std::vector<double> h(size_t(d.num_points()));
  for (Index p = 0; p < d.num_points(); ++p) h[size_t(p)] = 0.15 + 0.1 * d.p(p)[0];
  for (ShapeTerm shape : {ShapeTerm::Paper, ShapeTerm::ScaleFree})
    for (double power : {1.0, 2.0}) {
      const FunctionalOptions o{shape, power, 0.7};
      for (Index p = 0; p < d.num_points(); ++p) {
        if (d.fixed[size_t(p)]) continue;
        double g[2];
        const double* q = d.p(p);
        star_functional(d, topo, h, o, p, q, g);
        const double eps = 1e-7;
        for (int k = 0; k < 2; ++k) {
          double qp[2] = {q[0], q[1]}, qm[2] = {q[0], q[1]};
          qp[k] += eps;
          qm[k] -= eps;
          const double fd = (star_functional(d, topo, h, o, p, qp, nullptr) -
                             star_functional(d, topo, h, o, p, qm, nullptr)) / (2 * eps);
          EXPECT_NEAR(g[k], fd, 1e-5 * (1 + std::abs(fd))) << "point " << p;
        }
      }
    }
}

// The star functionals add up to the total: moving one point changes the
// total by exactly the change of its star's part.
TEST(PlaneFunctional, StarPartIsTheTotalsChange) {
  const Mesh m = jittered(samples::unit_square(4), 0.2 / 4, 5);
  PlaneData d = plane_data(m);
  const PlaneTopology topo = build_topology(d);
  const std::vector<double> h(size_t(d.num_points()), 0.3);
  const FunctionalOptions o{ShapeTerm::ScaleFree, 1, 0.5};
  const Index p = 6;  // interior in a 5 x 5 grid of points
  ASSERT_FALSE(d.fixed[size_t(p)]);
  const double t0 = total_functional(d, topo, h, o), s0 = star_functional(d, topo, h, o, p, d.p(p), nullptr);
  const double q[2] = {d.p(p)[0] + 0.01, d.p(p)[1] - 0.02};
  const double s1 = star_functional(d, topo, h, o, p, q, nullptr);
  d.p(p)[0] = q[0], d.p(p)[1] = q[1];
  EXPECT_NEAR(total_functional(d, topo, h, o) - t0, s1 - s0, 1e-10 * t0);
}

TEST(PlaneSmooth, OptimizeLowersTheFunctionalInEveryForm) {
  const Mesh grid = jittered(samples::unit_square(10), 0.3 / 10, 9);
  const Mesh front = test::front_mesh({{{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}}}, 0.12);
  ASSERT_GT(front.num_triangles(), 100);
  for (const Mesh* m : {&grid, &front})
    for (ShapeTerm shape : {ShapeTerm::Paper, ShapeTerm::ScaleFree})
      for (double w : {0.0, 1.0}) {
        const FunctionalOptions o{shape, 1, w};
        PlaneData d = plane_data(*m);
        const PlaneTopology topo = build_topology(d);
        std::vector<double> h(size_t(d.num_points()), 0.11);
        double f = total_functional(d, topo, h, o);
        for (int sweep = 0; sweep < 3; ++sweep) {
          optimize_points(d, topo, h, o);
          const double f2 = total_functional(d, topo, h, o);
          EXPECT_LT(f2, f);
          f = f2;
        }
        EXPECT_TRUE(valid(to_mesh(d, *m)));
        expect_fixed_points_kept(d, *m);
      }
}

}  // namespace
}  // namespace mg::improve
