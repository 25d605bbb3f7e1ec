// The size field of `singular edge|face|point` (size3d/singular_sources.cpp):
// on the entity h is the floor q^levels h (within the sampling's 1.5), it
// grows by the slope 1 - q away from it, and far away the usual h returns.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>

#include "csg/parse.h"
#include "csg/special_points.h"
#include "edges/find_edges.h"
#include "size3d/size_field3d.h"
#include "surface/mesh_surfaces.h"

namespace {

using mg::csg::Vec3;

struct Field {
  mg::csg::Geometry g;
  mg::edges::EdgeSet es;
  mg::size3d::SizeField3d f;
};

// A cube [0, 2]^3 at h 0.5 with one singular statement.
// (On the heap: the field points to the geometry.)
std::unique_ptr<Field> field_ptr(const std::string& singular) {
  auto p = std::make_unique<Field>();
  Field& out = *p;
  out.g = mg::csg::parse_string(
      "algebraic3d\nsolid c = orthobrick (0, 0, 0; 2, 2, 2);\nsolid x0 = plane (0, 0, 0; -1, 0, 0);\n"
      "solid y0 = plane (0, 0, 0; 0, -1, 0);\nsolid z0 = plane (0, 0, 0; 0, 0, -1);\n" +
          singular + "\ntlo c;\n",
      "singular.geo");
  const mg::csg::SpecialPoints sp = mg::csg::find_special_points(out.g);
  mg::edges::EdgeOptions eo;
  eo.maxh = 0.5;
  out.es = mg::edges::find_edges(out.g, sp, eo);
  mg::size3d::SizeOptions zo;
  zo.maxh = 0.5;
  out.f = mg::size3d::SizeField3d(out.g, out.es, zo);
  return p;
}
#define field(s) (*field_ptr(s))

}  // namespace

TEST(SingularSize, ParsesNetgenAndManualForms) {
  for (const char* s : {"singular edge x0 y0;", "singular edge 0.25 x0 y0;", "singular edge x0 y0 -factor=0.25;",
                        "singular face z0;", "singular face c z0;", "singular face z0 0.25;",
                        "singular point x0 y0 z0 -levels=2 -maxh=0.01;"}) {
    const auto fp = field_ptr(s);
    const Field& f = *fp;
    ASSERT_EQ(f.g.singulars.size(), 1u) << s;
    EXPECT_GT(f.f.num_singular_sources(), 0) << s;
  }
  EXPECT_EQ(field("singular edge 0.25 x0 y0;").g.singulars[0].factor, 0.25);
  EXPECT_EQ(field("singular edge x0 y0;").g.singulars[0].factor, 0.5);  // our default
  EXPECT_EQ(field("singular face c z0;").g.singulars[0].domain, 1);
}

// Edge x = y = 0 (the z axis), q 0.5, 3 levels: floor 0.5 / 8.
TEST(SingularSize, EdgeGradesGeometrically) {
  const auto fp = field_ptr("singular edge x0 y0;");
  const Field& f = *fp;
  const double floor_h = 0.5 / 8;
  for (double z : {0.1, 0.77, 1.5}) {
    const double on = f.f.h(Vec3(0, 0, z));
    EXPECT_GE(on, floor_h - 1e-12);
    EXPECT_LE(on, 1.5 * floor_h);
    // Distance d: about floor + 0.5 d, until the usual 0.5 returns.
    for (double d : {0.1, 0.3, 0.6}) {
      const double hd = f.f.h(Vec3(d / std::sqrt(2), d / std::sqrt(2), z));
      EXPECT_GE(hd, floor_h + 0.5 * d - 1e-9) << d;
      EXPECT_LE(hd, std::min(0.5, 1.5 * floor_h + 0.5 * d)) << d;
    }
  }
  // Far from the edge, nothing changes: the field of the plain cube.
  EXPECT_DOUBLE_EQ(f.f.h(Vec3(1.5, 1.5, 1)), 0.5);
  // Only the z axis: the edge x = 0, z = 0 is not refined away from it.
  EXPECT_DOUBLE_EQ(f.f.h(Vec3(0, 1.5, 0)), 0.5);
}

// Point (0, 0, 0) with -maxh 0.01 and q 0.25: slope 0.75.
TEST(SingularSize, PointWithFloorAndFactor) {
  const auto fp = field_ptr("singular point 0.25 x0 y0 z0 -maxh=0.01;");
  const Field& f = *fp;
  EXPECT_NEAR(f.f.h(Vec3(0, 0, 0)), 0.01, 1e-12);
  EXPECT_NEAR(f.f.h(Vec3(0.2, 0.2, 0.2)), 0.01 + 0.75 * std::sqrt(0.12), 1e-12);
  EXPECT_DOUBLE_EQ(f.f.h(Vec3(0, 0, 1.5)), 0.5);
}

// Face z = 0: the floor everywhere on it, graded above it.
TEST(SingularSize, FaceGradesAwayFromIt) {
  const auto fp = field_ptr("singular face z0;");
  const Field& f = *fp;
  const double floor_h = 0.5 / 8;
  for (double x : {0.05, 0.93, 1.81}) {
    EXPECT_LE(f.f.h(Vec3(x, 2 - x, 0)), 1.5 * floor_h);
    const double h1 = f.f.h(Vec3(x, 2 - x, 0.4));
    EXPECT_GE(h1, floor_h + 0.5 * 0.4 - 1e-9);
    EXPECT_LE(h1, 1.5 * floor_h + 0.5 * 0.4);
  }
  EXPECT_DOUBLE_EQ(f.f.h(Vec3(1, 1, 1.9)), 0.5);
}

// The edges towards a singular point are subdivided geometrically: the
// segment at the point is about the floor, the far ones about h.
TEST(SingularSize, EdgeSegmentsShrinkTowardsThePoint) {
  const auto fp = field_ptr("singular point x0 y0 z0;");
  Field& f = *fp;
  mg::surface::SurfaceOptions so;
  so.maxh = 0.5;
  const mg::surface::SurfaceResult r = mg::surface::mesh_surfaces(f.g, f.es, f.f, so);
  ASSERT_TRUE(r.ok) << r.error;
  double near = 1e9, far = 0;
  for (const mg::Segment& s : r.mesh.segments()) {
    const auto& pa = r.mesh.point(s.v[0]);
    const auto& pb = r.mesh.point(s.v[1]);
    const Vec3 a(pa[0], pa[1], pa[2]), b(pb[0], pb[1], pb[2]);
    const double len = (a - b).norm();
    if (a.norm() < 1e-12 || b.norm() < 1e-12) near = std::min(near, len);
    if ((0.5 * (a + b)).norm() > 1.5) far = std::max(far, len);
  }
  EXPECT_LE(near, 1.5 * 0.5 / 8);
  EXPECT_GE(far, 0.35);
  EXPECT_LE(far, 0.6);
}
