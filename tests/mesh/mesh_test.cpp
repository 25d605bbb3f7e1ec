#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "mesh/element_quality.h"
#include "mesh/mesh.h"
#include "mesh/mesh_samples.h"

using namespace mg;

namespace {
double total_volume(const Mesh& m) {
  double v = 0;
  for (const Tet& t : m.tets())
    v += tet_volume(m.point(t.v[0]), m.point(t.v[1]), m.point(t.v[2]), m.point(t.v[3]));
  return v;
}
}  // namespace

TEST(Mesh, SampleCountsAndVolumes) {
  Mesh c5 = samples::cube5();
  EXPECT_EQ(c5.num_points(), 8);
  EXPECT_EQ(c5.num_tets(), 5);
  EXPECT_EQ(c5.num_triangles(), 12);
  EXPECT_EQ(c5.num_face_descriptors(), 6);
  EXPECT_DOUBLE_EQ(total_volume(c5), 1.0);
  Mesh c6 = samples::cube6();
  EXPECT_EQ(c6.num_tets(), 6);
  EXPECT_EQ(c6.num_triangles(), 12);
  EXPECT_DOUBLE_EQ(total_volume(c6), 1.0);
  Mesh b = samples::two_domain_block();
  EXPECT_EQ(b.num_points(), 12);
  EXPECT_EQ(b.num_tets(), 12);
  EXPECT_EQ(b.num_triangles(), 22);  // 20 outer + 2 interface
  // sides y/z are split between the domains: 1, 2, interface, 4 x 2
  EXPECT_EQ(b.num_face_descriptors(), 11);
  EXPECT_EQ(b.max_domain(), 2);
  EXPECT_DOUBLE_EQ(total_volume(b), 2.0);
  for (const Tet& t : b.tets())
    EXPECT_GT(tet_volume(b.point(t.v[0]), b.point(t.v[1]), b.point(t.v[2]), b.point(t.v[3])), 0);
}

TEST(Mesh, BoundaryNormalsPointFromDomainInToDomainOut) {
  Mesh b = samples::two_domain_block();
  for (const Triangle& t : b.triangles()) {
    const FaceDescriptor& fd = b.face_descriptor(t.face);
    const Vec3 &p = b.point(t.v[0]), &q = b.point(t.v[1]), &r = b.point(t.v[2]);
    double nx = (q[1] - p[1]) * (r[2] - p[2]) - (q[2] - p[2]) * (r[1] - p[1]);
    if (fd.surface == 7) {  // interface x = 1 from domain 1 (left) to 2 (right)
      EXPECT_EQ(fd.domain_in, 1);
      EXPECT_EQ(fd.domain_out, 2);
      EXPECT_GT(nx, 0);
    }
    if (fd.surface == 1) {
      EXPECT_LT(nx, 0);  // x = 0, outward is -x
    }
  }
}

TEST(Mesh, PlaneSamples) {
  Mesh s = samples::unit_square(3);
  EXPECT_EQ(s.dim(), 2);
  EXPECT_EQ(s.num_points(), 16);
  EXPECT_EQ(s.num_triangles(), 18);
  EXPECT_EQ(s.num_segments(), 12);
  double area = 0;
  for (const Triangle& t : s.triangles()) {
    double a = triangle_area_2d(s.point(t.v[0]), s.point(t.v[1]), s.point(t.v[2]));
    EXPECT_GT(a, 0);
    area += a;
  }
  EXPECT_NEAR(area, 1.0, 1e-15);
  Mesh r = samples::two_domain_rectangle(2);
  EXPECT_EQ(r.num_triangles(), 16);
  EXPECT_EQ(r.num_segments(), 12 + 2);
}

TEST(ElementQuality, RegularTet) {
  Mesh m = samples::regular_tet();
  const Tet& t = m.tet(0);
  auto d = tet_dihedral_angles(m.point(t.v[0]), m.point(t.v[1]), m.point(t.v[2]), m.point(t.v[3]));
  for (double a : d) EXPECT_NEAR(a, std::acos(1.0 / 3.0) * 180 / M_PI, 1e-10);
  EXPECT_NEAR(tet_quality(m, 0), 1.0, 1e-12);
  EXPECT_NEAR(tet_volume(m.point(0), m.point(1), m.point(2), m.point(3)), 1 / (6 * std::sqrt(2.0)), 1e-15);
}

TEST(ElementQuality, RightCornerTet) {
  // Corner tet of the unit cube: dihedral angles 90 (three edges at the
  // corner) and acos(1/sqrt(3)) = 54.7356 (the other three).
  Vec3 a{0, 0, 0}, b{1, 0, 0}, c{0, 1, 0}, d{0, 0, 1};
  auto ang = tet_dihedral_angles(a, b, c, d);
  for (int e = 0; e < 3; ++e) EXPECT_NEAR(ang[e], 90.0, 1e-10);
  for (int e = 3; e < 6; ++e) EXPECT_NEAR(ang[e], std::acos(1 / std::sqrt(3.0)) * 180 / M_PI, 1e-10);
  // r_in = 1/(3+sqrt 3), R = sqrt(3)/2.
  double expect = 3 * (1 / (3 + std::sqrt(3.0))) / (std::sqrt(3.0) / 2);
  EXPECT_NEAR(tet_radius_ratio(a, b, c, d), expect, 1e-12);
  EXPECT_NEAR(tet_radius_ratio(a, c, b, d), -expect, 1e-12);
}

TEST(ElementQuality, Triangles) {
  Vec3 a{0, 0, 0}, b{1, 0, 0}, c{0.5, std::sqrt(3.0) / 2, 0};
  EXPECT_NEAR(triangle_quality(a, b, c), 1.0, 1e-12);
  auto ang = triangle_angles(a, b, c);
  for (double x : ang) EXPECT_NEAR(x, 60.0, 1e-10);
  Vec3 r{0, 1, 0};
  auto ra = triangle_angles(a, b, r);
  EXPECT_NEAR(ra[0], 90.0, 1e-12);
  EXPECT_NEAR(ra[1], 45.0, 1e-12);
  // 4 sqrt3 * 0.5 / (1 + 2 + 1)
  EXPECT_NEAR(triangle_quality(a, b, r), std::sqrt(3.0) / 2, 1e-12);
  EXPECT_LT(triangle_area_2d(a, r, b), 0);
}

TEST(Mesh, GridCube) {
  Mesh g = samples::grid_cube(3, 0.1, 7);
  EXPECT_EQ(g.num_points(), 64);
  EXPECT_EQ(g.num_tets(), 6 * 27);
  EXPECT_EQ(g.num_triangles(), 6 * 9 * 2);
  EXPECT_NEAR(total_volume(g), 1.0, 1e-14);  // the boundary points stay put
  double vmin = 1;
  for (const Tet& t : g.tets())
    vmin = std::min(vmin, tet_volume(g.point(t.v[0]), g.point(t.v[1]), g.point(t.v[2]), g.point(t.v[3])));
  EXPECT_GT(vmin, 0);
  EXPECT_NE(g.point(21)[0], 1.0 / 3);  // an interior point moved
}
