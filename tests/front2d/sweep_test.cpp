// Sweeps that keep the plane front working across its inputs (issue 3): every
// shipped examples/in2d/*.in2d over mesh sizes and grading factors, and
// random polygons (with holes) under graded size fields of slope 0.1 to 0.8.
// Each run must finish, every domain's mesh must be valid (check/) and cover
// exactly its boundary polygon's area.
//
// ctest runs a fast subset; MG_SWEEP_FULL=1 runs the whole sweep (all seeds,
// finer h), about a minute.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <algorithm>
#include <array>
#include <filesystem>
#include <random>
#include <string>

#include "check/mesh_check.h"
#include "check/quality.h"
#include "in2d_cases.h"
#include "polygons.h"

namespace mg::front2d {
namespace {

bool full_sweep() {
  const char* e = std::getenv("MG_SWEEP_FULL");
  return e && *e && *e != '0';
}

// Valid, and the area of the boundary polygon to 1e-12 relative.
::testing::AssertionResult valid_and_exact(const Input& in, const Result& r) {
  if (!r.ok) return ::testing::AssertionFailure() << r.error;
  Mesh m = to_mesh(in, r);
  check::Options co;
  co.volume_tolerance = 1e-12;
  const check::Report rep = check::check_plane_mesh(m, co);
  if (!rep.ok) return ::testing::AssertionFailure() << rep.to_string();
  double area = 0;
  for (size_t t = 0; t < r.triangles.size() / 3; ++t) {
    const double* a = &r.xy[2 * r.triangles[3 * t]];
    const double* b = &r.xy[2 * r.triangles[3 * t + 1]];
    const double* c = &r.xy[2 * r.triangles[3 * t + 2]];
    area += 0.5 * ((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]));
  }
  const double want = test::boundary_area(in);
  if (!(std::abs(area - want) <= 1e-12 * std::abs(want)))
    return ::testing::AssertionFailure() << "area " << area << " instead of " << want;
  return ::testing::AssertionSuccess();
}

// The h values per file: the file's default (0), and fractions of the
// bounding-box diagonal of its points (the fast subset: default, /8, /16).
std::vector<double> sweep_sizes(const std::string& path) {
  const geom2d::Geometry2D g = geom2d::read_in2d(path);
  double lo[2] = {INFINITY, INFINITY}, hi[2] = {-INFINITY, -INFINITY};
  for (const auto& p : g.points)
    for (int k = 0; k < 2; ++k) lo[k] = std::min(lo[k], p.x[k]), hi[k] = std::max(hi[k], p.x[k]);
  const double d = std::hypot(hi[0] - lo[0], hi[1] - lo[1]);
  if (full_sweep()) return {0, d / 4, d / 8, d / 16, d / 32, d / 64};
  return {0, d / 8, d / 16};
}

TEST(Front2dSweep, ShippedIn2dFilesOverSizesAndGradings) {
  const std::filesystem::path dir = std::filesystem::path(MESHER_SOURCE_DIR) / "examples" / "in2d";
  int files = 0, runs = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".in2d") continue;
    ++files;
    const std::string path = entry.path().string();
    for (double h : sweep_sizes(path))
      for (double grading : {0.1, 0.3, 0.5, 0.8}) {
        const auto domains = test::mesh_in2d(path, h, grading);
        ASSERT_FALSE(domains.empty()) << path;
        for (const auto& d : domains) {
          ++runs;
          EXPECT_TRUE(valid_and_exact(d.in, d.res))
              << entry.path().filename() << " -h " << h << " --grading " << grading << " domain " << d.domain;
        }
      }
  }
  std::printf("in2d sweep: %d files, %d domain runs\n", files, runs);
  EXPECT_GE(files, 7);
}

// The case from the last session's closing note: the constant-h layers could
// not coarsen from 0.05 to 0.2 at grading 0.5 (stuck in class 12 near
// (0.805, 0.62)); the curvilinear system of section 6 grows them with h.
TEST(Front2dSweep, TwoSquaresSteepGrading) {
  const std::string path = std::string(MESHER_SOURCE_DIR) + "/examples/in2d/two_squares_new.in2d";
  for (double grading : {0.5, 0.8}) {
    const auto domains = test::mesh_in2d(path, 0.3, grading);
    ASSERT_EQ(domains.size(), 2u);
    for (const auto& d : domains) EXPECT_TRUE(valid_and_exact(d.in, d.res)) << "grading " << grading;
  }
}

// Random stars with holes under h = h0 + slope * |x - x0| (x0 a random
// point: a cone, the shape of a graded field around a small feature).
struct GradedPolygon {
  Input in;
  SizeFunction h;
  double slope = 0;
};

GradedPolygon graded_polygon(int seed) {
  std::mt19937 rng(5000 + seed);
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  std::vector<test::Loop> loops = {test::random_star(rng, 0, 0, 0.6, 1.0, 5 + seed % 9)};
  if (seed % 3) {
    test::Loop hole = test::random_star(rng, 0.1, 0.05, 0.12, 0.25, 5 + seed % 4);
    std::reverse(hole.begin(), hole.end());
    loops.push_back(hole);
  }
  GradedPolygon g;
  g.slope = std::array<double, 4>{0.1, 0.3, 0.5, 0.8}[seed % 4];
  const double slope = g.slope, h0 = seed % 2 ? 0.01 : 0.025, x0 = u(rng), y0 = u(rng);
  g.h = [=](double x, double y) { return std::min(0.25, h0 + slope * std::hypot(x - x0, y - y0)); };
  g.in = test::graded_polygon_input(loops, g.h);
  return g;
}

TEST(Front2dSweep, RandomPolygonsUnderGradedSizes) {
  const int seeds = full_sweep() ? 400 : 40;
  int failures = 0;
  double worst = 90;
  for (int seed = 0; seed < seeds; ++seed) {
    const GradedPolygon g = graded_polygon(seed);
    const Result r = mesh_domain(g.in, g.h);
    const auto ok = valid_and_exact(g.in, r);
    if (!ok) {
      ++failures;
      ADD_FAILURE() << "seed " << seed << " slope " << g.slope << ": " << ok.message();
      continue;
    }
    worst = std::min(worst, check::triangle_mesh_quality(to_mesh(g.in, r)).min_angle);
  }
  std::printf("graded random polygons: %d seeds, %d failed, worst min angle (before improvement) %.1f\n", seeds,
              failures, worst);
  EXPECT_EQ(failures, 0);
}

// Seed 143 of the full sweep (slope 0.8) ended in a concave 4-segment dart
// that no rule fills and repairs kept recreating; the stuck small loop is
// now closed by cutting off its ears (exact tests).
TEST(Front2dSweep, StuckDartIsClosedByEars) {
  const GradedPolygon g = graded_polygon(143);
  const Result r = mesh_domain(g.in, g.h);
  EXPECT_TRUE(valid_and_exact(g.in, r));
  EXPECT_GT(r.stats.ears, 0);
}

}  // namespace
}  // namespace mg::front2d
