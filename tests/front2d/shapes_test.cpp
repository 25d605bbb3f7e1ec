// The plane front on the shapes of issue 3: every mesh valid (check/), the
// boundary kept, the area exact to 1e-12; min angles printed.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "check/mesh_check.h"
#include "check/quality.h"
#include "front2d/mesher2d.h"
#include "polygons.h"

namespace mg::front2d {
namespace {

using test::Loop;

struct Outcome {
  Result res;
  double min_angle = 0;
  bool ok = false;
};

Outcome mesh_and_check(const Input& in, const SizeFunction& h, const Options& opt = {}) {
  Outcome o;
  o.res = mesh_domain(in, h, opt);
  EXPECT_TRUE(o.res.ok) << o.res.error;
  if (!o.res.ok) return o;
  Mesh m = to_mesh(in, o.res);
  check::Options co;
  co.volume_tolerance = 1e-12;
  const check::Report rep = check::check_plane_mesh(m, co);
  EXPECT_TRUE(rep.ok) << rep.to_string();
  double area = 0;
  for (size_t t = 0; t < o.res.triangles.size() / 3; ++t) {
    const double* a = &o.res.xy[2 * o.res.triangles[3 * t]];
    const double* b = &o.res.xy[2 * o.res.triangles[3 * t + 1]];
    const double* c = &o.res.xy[2 * o.res.triangles[3 * t + 2]];
    area += 0.5 * ((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]));
  }
  const double want = test::boundary_area(in);
  EXPECT_NEAR(area, want, 1e-12 * std::abs(want));
  o.min_angle = check::triangle_mesh_quality(m).min_angle;
  o.ok = rep.ok && std::abs(area - want) <= 1e-12 * std::abs(want);
  return o;
}

SizeFunction constant(double h) {
  return [h](double, double) { return h; };
}

void report(const char* what, double h, const Outcome& o) {
  std::printf("%-22s h=%-6g %6zu triangles  min angle %5.1f  class %d  repairs %lld\n", what, h,
              o.res.triangles.size() / 3, o.min_angle, o.res.stats.highest_class,
              o.res.stats.repairs);
}

TEST(Front2dShapes, UnitSquare) {
  for (double h : {0.5, 0.2, 0.1, 0.05, 0.025}) {
    const Input in = test::polygon_input({test::rectangle(0, 0, 1, 1)}, constant(h));
    const Outcome o = mesh_and_check(in, constant(h));
    report("unit square", h, o);
    EXPECT_GE(o.min_angle, 20.0);
  }
}

TEST(Front2dShapes, Rectangle3x1) {
  for (double h : {0.3, 0.1, 0.05}) {
    const Input in = test::polygon_input({test::rectangle(0, 0, 3, 1)}, constant(h));
    const Outcome o = mesh_and_check(in, constant(h));
    report("rectangle 3x1", h, o);
    EXPECT_GE(o.min_angle, 20.0);
  }
}

TEST(Front2dShapes, LShape) {
  const Loop l = {{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}};
  for (double h : {0.25, 0.1, 0.05}) {
    const Input in = test::polygon_input({l}, constant(h));
    const Outcome o = mesh_and_check(in, constant(h));
    report("L-shape", h, o);
    EXPECT_GE(o.min_angle, 20.0);
  }
}

TEST(Front2dShapes, SquareWithSquareHole) {
  for (double h : {0.2, 0.1, 0.05}) {
    const Input in = test::polygon_input(
        {test::rectangle(0, 0, 1, 1), test::rectangle(0.3, 0.3, 0.7, 0.7, false)}, constant(h));
    const Outcome o = mesh_and_check(in, constant(h));
    report("square with hole", h, o);
    EXPECT_GE(o.min_angle, 20.0);
  }
}

TEST(Front2dShapes, Circle64) {
  // 64 sides of length 2 sin(pi/64) ~ 0.098 on the unit circle.
  const Loop c = test::regular_polygon(0, 0, 1, 64);
  for (double h : {0.098, 0.05}) {
    const Input in = test::polygon_input({c}, constant(h));
    const Outcome o = mesh_and_check(in, constant(h));
    report("circle 64", h, o);
    EXPECT_GE(o.min_angle, 20.0);
  }
}

// Sharp corners and a slit one element wide: still valid and complete; the
// min angle is bounded by the input's angle.
TEST(Front2dShapes, SharpWedgesAndASlit) {
  for (double deg : {10.0, 20.0, 30.0}) {
    const double a = deg * M_PI / 180;
    const Input in = test::polygon_input({{{0, 0}, {1, 0}, {std::cos(a), std::sin(a)}}}, constant(0.05));
    const Outcome o = mesh_and_check(in, constant(0.05));
    report(deg == 10 ? "wedge 10" : deg == 20 ? "wedge 20" : "wedge 30", 0.05, o);
    EXPECT_GE(o.min_angle, 0.5 * deg);
  }
  const Loop slit = {{0, 0}, {1, 0}, {1, 1}, {0.55, 1}, {0.55, 0.2}, {0.45, 0.2}, {0.45, 1}, {0, 1}};
  for (double h : {0.1, 0.05}) {
    const Input in = test::polygon_input({slit}, constant(h));
    const Outcome o = mesh_and_check(in, constant(h));
    report("slit", h, o);
    EXPECT_GE(o.min_angle, 15.0);
  }
}

TEST(Front2dShapes, GradedSquare) {
  // h from 0.02 at x = 0 to 0.12 at x = 1: |grad h| = 0.1 < 0.3, locally
  // constant h per step is enough (section 6).
  const SizeFunction h = [](double x, double) { return 0.02 + 0.1 * x; };
  const Input in = test::graded_polygon_input({test::rectangle(0, 0, 1, 1)}, h);
  const Outcome o = mesh_and_check(in, h);
  report("graded square", 0.02, o);
  EXPECT_GE(o.min_angle, 18.0);  // measured: 20.2
}

TEST(Front2dShapes, RandomStars) {
  int worst_seed = -1;
  double worst = 90, sum = 0;
  int failures = 0;
  for (int seed = 0; seed < 100; ++seed) {
    std::mt19937 rng(seed);
    const int n = 5 + seed % 8;
    const Loop star = test::random_star(rng, 0, 0, 0.5, 1.0, n);
    const double h = seed % 2 ? 0.1 : 0.06;
    const Input in = test::polygon_input({star}, constant(h));
    const Outcome o = mesh_and_check(in, constant(h));
    if (!o.ok) {
      ++failures;
      ADD_FAILURE() << "seed " << seed;
      continue;
    }
    sum += o.min_angle;
    if (o.min_angle < worst) worst = o.min_angle, worst_seed = seed;
  }
  std::printf("random stars: 100 seeds, %d failed, min angle worst %.1f (seed %d), mean %.1f\n",
              failures, worst, worst_seed, sum / 100);
  EXPECT_EQ(failures, 0);
  // Measured with the shipped rules and defaults: worst 16.1, mean 23.
  EXPECT_GE(worst, 12.0);
  EXPECT_GE(sum / 100, 22.0);
}

TEST(Front2dShapes, RandomStarsWithHoles) {
  int failures = 0;
  double worst = 90;
  for (int seed = 0; seed < 40; ++seed) {
    std::mt19937 rng(1000 + seed);
    const Loop outer = test::random_star(rng, 0, 0, 0.7, 1.0, 6 + seed % 5);
    std::vector<Loop> loops = {outer};
    // One or two holes: a small square and a small random star, clockwise.
    loops.push_back(test::rectangle(-0.35, -0.15, -0.05, 0.15, false));
    if (seed % 2) {
      Loop hole = test::random_star(rng, 0.3, 0.0, 0.12, 0.2, 5);
      std::reverse(hole.begin(), hole.end());
      loops.push_back(hole);
    }
    const double h = seed % 3 == 0 ? 0.05 : 0.08;
    const Input in = test::polygon_input(loops, constant(h));
    const Outcome o = mesh_and_check(in, constant(h));
    if (!o.ok) {
      ++failures;
      ADD_FAILURE() << "seed " << seed;
      continue;
    }
    worst = std::min(worst, o.min_angle);
  }
  std::printf("random stars with holes: 40 seeds, %d failed, worst min angle %.1f\n", failures, worst);
  EXPECT_EQ(failures, 0);
  EXPECT_GE(worst, 14.0);  // measured: 16.2
}

}  // namespace
}  // namespace mg::front2d
