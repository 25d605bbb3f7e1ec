#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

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
};

// Meshes, then asserts validity, the kept boundary and the exact area.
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
  // The area of the triangles equals the polygon's (relative 1e-12).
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
  return o;
}

SizeFunction constant(double h) {
  return [h](double, double) { return h; };
}

TEST(Front2d, UnitSquare) {
  for (double h : {0.5, 0.2, 0.1, 0.05}) {
    const Input in = test::polygon_input({test::rectangle(0, 0, 1, 1)}, constant(h));
    const Outcome o = mesh_and_check(in, constant(h));
    std::printf("square h=%g: %zu triangles, min angle %.1f, highest class %d\n", h,
                o.res.triangles.size() / 3, o.min_angle, o.res.stats.highest_class);
  }
}

}  // namespace
}  // namespace mg::front2d
