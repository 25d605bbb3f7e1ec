// End to end, every shipped example of examples/csg at its listed h (the
// table in README.md), checked by check_volume_mesh (csg_mesh.h). (Its own
// folder so that it links all stages; tests/front3d links only mg_front3d.)
#include <gtest/gtest.h>

#include "csg_mesh.h"

namespace {

using mg::test::Meshed;
using mg::test::mesh_file;

void expect_meshed(const char* name, double h, long long min_tets) {
  const Meshed r = mesh_file(name, h);
  ASSERT_TRUE(r.vol.ok) << name;
  EXPECT_TRUE(r.report.ok);
  EXPECT_GT(r.q.tets, min_tets);
  EXPECT_GT(r.q.min_dihedral, 0);
}

TEST(CsgVolume, Cube) { expect_meshed("cube.geo", 2, 100); }
TEST(CsgVolume, Cone) { expect_meshed("cone.geo", 2, 500); }
TEST(CsgVolume, Ellipsoid) { expect_meshed("ellipsoid.geo", 2, 1000); }
TEST(CsgVolume, TwoCylinders) { expect_meshed("two_cylinders.geo", 2, 1000); }
TEST(CsgVolume, TorusCut) { expect_meshed("torus_cut.geo", 1, 2000); }
TEST(CsgVolume, EllipticCylinder) { expect_meshed("elliptic_cylinder.geo", 1, 1000); }
// The paper's three examples at the paper's h (section 5.3).
TEST(CsgVolume, P1CylSphere) { expect_meshed("p1_cylsphere.geo", 25, 100); }
TEST(CsgVolume, P2Tool) { expect_meshed("p2_tool.geo", 20, 500); }
TEST(CsgVolume, P3CubeSpheres) { expect_meshed("p3_cubespheres.geo", 8, 1000); }

// The larger shipped examples at their listed h (10-13 s CPU each in
// Release). ball_in_block has two domains (the ball's maxh 1 sets the size,
// so a coarser -h does not make it smaller).
TEST(CsgVolumeSlow, BallInBlock) {
  const Meshed r = mesh_file("ball_in_block.geo", 2);
  ASSERT_TRUE(r.vol.ok);
  EXPECT_TRUE(r.report.ok);
  EXPECT_EQ(r.vol.domains.size(), 2u);
  EXPECT_GT(r.q.tets, 5000);
}
TEST(CsgVolumeSlow, CylinderPlanes) { expect_meshed("cylinder_planes.geo", 1, 5000); }
TEST(CsgVolumeSlow, Torus) { expect_meshed("torus.geo", 1, 5000); }

}  // namespace
