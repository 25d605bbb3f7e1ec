// The 3D improvement in parts (improve/volume_improve_split.h, issue 18
// "threads inside one domain") against the unsplit improvement, on the
// unimproved front meshes the program writes (`--optimize-steps 0`) of
// shipped examples: each mesh is improved whole and in 2 parts (on 1 and
// 2 threads) from the same start, and the parts must give the same mesh
// for both thread counts, a valid mesh with the surface and the volumes
// kept, and the unsplit pass's quality within the slack (1 degree
// of min dihedral, 0.01 of mean radius ratio, no tet below 20 degrees
// where the unsplit pass has none).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <string>

#include "check/mesh_check.h"
#include "check/quality.h"
#include "improve/volume_improve.h"
#include "io/read_mesh.h"
#include "mesh/element_quality.h"
#include "run_mesher.h"

namespace {

using mesher_test::mesher;
using mesher_test::Result;
using mesher_test::tmp;

const std::string kSrc = std::string(MESHER_SOURCE_DIR) + "/";

std::map<int, double> volumes(const mg::Mesh& m) {
  std::map<int, double> v;
  for (const mg::Tet& t : m.tets())
    v[t.domain] += mg::tet_volume(m.point(t.v[0]), m.point(t.v[1]), m.point(t.v[2]), m.point(t.v[3]));
  return v;
}

void expect_parts_as_good(const std::string& name, const std::string& h) {
  const std::string vol = tmp(name + ".front.vol").string();
  const Result r = mesher(kSrc + "examples/csg/" + name + ".geo -h " + h + " --optimize-steps 0 -q -o " + vol);
  ASSERT_EQ(r.status, 0) << name << ": " << r.err;
  const mg::Mesh base = mg::io::read_mesh(vol);
  // The size the improvement sees: constant h (only the edge term uses it).
  const double hh = std::stod(h);
  const mg::improve::SizeAt size = [hh](const mg::Vec3&) { return hh; };

  mg::Mesh whole = base;
  mg::improve::improve_volume(whole, size);
  const mg::check::TetQuality qw = mg::check::tet_mesh_quality(whole);

  mg::improve::VolumeImproveOptions o;
  o.regions = 2;
  mg::Mesh parts = base, parts2 = base;
  mg::improve::improve_volume(parts, size, o);
  o.threads = 2;
  mg::improve::improve_volume(parts2, size, o);
  EXPECT_EQ(parts.points(), parts2.points()) << name << ": the thread count changed the points";
  ASSERT_EQ(parts.num_tets(), parts2.num_tets()) << name;
  for (mg::Index i = 0; i < parts.num_tets(); ++i)
    ASSERT_EQ(parts.tet(i).v, parts2.tet(i).v) << name << ": the thread count changed tet " << i;

  const mg::check::Report chk = mg::check::check_volume_mesh(parts);
  EXPECT_TRUE(chk.ok) << name << ": " << chk.to_string();
  ASSERT_EQ(parts.num_triangles(), base.num_triangles());
  for (const mg::Triangle& t : base.triangles())
    for (mg::Index p : t.v) EXPECT_EQ(parts.point(p), base.point(p)) << name << ": a surface point moved";
  const auto v0 = volumes(base), v1 = volumes(parts);
  ASSERT_EQ(v0.size(), v1.size());
  for (auto& [d, v] : v0) EXPECT_NEAR(v1.at(d), v, 1e-9 * std::abs(v)) << name << " domain " << d;

  const mg::check::TetQuality qp = mg::check::tet_mesh_quality(parts);
  std::printf("  %s h %s: %lld tets; whole: min dihedral %.2f, mean radius ratio %.4f, %.2f%% below 20; "
              "2 parts: %.2f, %.4f, %.2f%%\n",
              name.c_str(), h.c_str(), qp.tets, qw.min_dihedral, qw.radius_ratio_mean, qw.pct_min_dihedral_below_20,
              qp.min_dihedral, qp.radius_ratio_mean, qp.pct_min_dihedral_below_20);
  EXPECT_FALSE(parts.points() == whole.points()) << name << ": the parts gave the unsplit mesh (nothing split?)";
  EXPECT_GE(qp.min_dihedral, qw.min_dihedral - 1.0) << name;
  EXPECT_GE(qp.radius_ratio_mean, qw.radius_ratio_mean - 0.01) << name;
  if (qw.pct_min_dihedral_below_20 == 0) { EXPECT_EQ(qp.pct_min_dihedral_below_20, 0.0) << name; }
}

TEST(ImproveRegions, CylinderPlanes) { expect_parts_as_good("cylinder_planes", "1"); }
TEST(ImproveRegions, BallInBlockTwoDomains) { expect_parts_as_good("ball_in_block", "2"); }
TEST(ImproveRegions, P3CubeSpheres) { expect_parts_as_good("p3_cubespheres", "5"); }
TEST(ImproveRegions, TorusCut) { expect_parts_as_good("torus_cut", "1"); }

}  // namespace
