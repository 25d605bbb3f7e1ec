// Edge splitting of slivers whose points are all fixed (volume_split.h):
// the split happens where it raises the worst measure, only on interior
// edges, and leaves a valid mesh with the same surface and volume.
#include <gtest/gtest.h>

#include <cmath>

#include "check/mesh_check.h"
#include "improve/volume_improve.h"
#include "improve/volume_split.h"
#include "volume_meshes.h"

namespace mg::improve {
namespace {

double worst(const VolumeData& d, TetMeasure m) {
  double lo = 1e300;
  for (Index t = 0; t < d.num_slots(); ++t)
    if (d.alive[size_t(t)]) lo = std::min(lo, tet_measure(d, d.t(t), m));
  return lo;
}

// Four needles around the long axis a-b (length 2, ring of radius 0.3):
// every point is on the surface, so smoothing cannot help, and no swap
// removes the long edge; a point on it halves the needles.
Mesh needles() {
  return test::ring_mesh({0, 0, -1}, {0, 0, 1}, {{0.3, 0, 0}, {0, 0.3, 0}, {-0.3, 0, 0}, {0, -0.3, 0}});
}

TEST(VolumeSplit, SplitsTheInteriorEdgeOfSlivers) {
  const Mesh m0 = needles();
  VolumeData d = volume_data(m0);
  const double before = worst(d, TetMeasure::MinSinDihedral);
  VolumeSplitOptions o;
  o.below = 0.9;
  EXPECT_EQ(split_worst(d, o), 1);
  EXPECT_EQ(d.num_points(), m0.num_points() + 1);
  EXPECT_EQ(d.num_tets(), 8);
  EXPECT_FALSE(d.fixed[size_t(d.num_points() - 1)]);
  EXPECT_GT(worst(d, TetMeasure::MinSinDihedral), before + o.min_gain);
  for (Index t = 0; t < d.num_slots(); ++t)
    if (d.alive[size_t(t)]) { EXPECT_TRUE(positive(d, d.t(t))); }
  Mesh m = m0;
  write_back(d, m);
  const check::Report r = check::check_volume_mesh(m);
  EXPECT_TRUE(r.ok) << r.to_string();
  EXPECT_EQ(m.num_triangles(), m0.num_triangles());
  EXPECT_EQ(m.num_points(), m0.num_points() + 1);
}

// One tet: every edge lies on a surface triangle, nothing is split.
TEST(VolumeSplit, NeverSplitsASurfaceEdge) {
  Mesh m(3);
  const Index a = m.add_point({0, 0, 0}), b = m.add_point({1, 0, 0}), c = m.add_point({0, 1, 0}),
              e = m.add_point({0.3, 0.3, 0.02});
  test::add_oriented(m, {a, b, c, e}, 1);
  test::add_surface(m);
  VolumeData d = volume_data(m);
  VolumeSplitOptions o;
  o.below = 1;
  EXPECT_EQ(split_worst(d, o), 0);
  EXPECT_EQ(d.num_points(), m.num_points());
}

// Through improve_volume: the slivers go, the surface and the volume stay.
TEST(VolumeSplit, ImproveVolumeSplitsAndStaysValid) {
  Mesh m = needles();
  const double vol0 = test::domain_volumes(m)[1];
  VolumeImproveOptions o;
  o.split_options.below = 0.9;
  o.swap = false;  // an edge removal would take the axis out first
  const VolumeImproveStats st = improve_volume(m, [](const Vec3&) { return 1.0; }, o);
  EXPECT_GE(st.splits, 1);
  EXPECT_GT(st.radius_ratio_min_after, st.radius_ratio_min_before);  // shorter needles
  EXPECT_GE(st.min_dihedral_after, st.min_dihedral_before);
  const check::Report r = check::check_volume_mesh(m);
  EXPECT_TRUE(r.ok) << r.to_string();
  EXPECT_NEAR(test::domain_volumes(m)[1], vol0, 1e-12);
  o.split = false;
  Mesh n = needles();
  EXPECT_EQ(improve_volume(n, [](const Vec3&) { return 1.0; }, o).splits, 0);
}

}  // namespace
}  // namespace mg::improve
