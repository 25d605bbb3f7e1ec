// The 3D swaps (issue 6, section 7): each kind happens on a configuration
// built for it, and never where it would not improve, cross a domain or
// remove a surface triangle.
#include <gtest/gtest.h>

#include <cmath>

#include "check/mesh_check.h"
#include "improve/volume_swap.h"
#include "volume_meshes.h"

namespace mg::improve {
namespace {

using test::add_oriented;
using test::add_surface;
using test::ring_mesh;

double worst(const VolumeData& d, TetMeasure m) {
  double lo = 1e300;
  for (Index t = 0; t < d.num_slots(); ++t)
    if (d.alive[size_t(t)]) lo = std::min(lo, tet_measure(d, d.t(t), m));
  return lo;
}

// Two flat tets on the equilateral triangle (a, b, c), apices just above and
// below its centre.
Mesh flat_pair(double height) {
  Mesh m(3);
  const double s = std::sqrt(3.0);
  const Index a = m.add_point({1, 0, 0}), b = m.add_point({-0.5, 0.5 * s, 0}), c = m.add_point({-0.5, -0.5 * s, 0});
  const Index d = m.add_point({0, 0, height}), e = m.add_point({0, 0, -height});
  add_oriented(m, {a, b, c, d}, 1);
  add_oriented(m, {a, b, c, e}, 1);
  add_surface(m);
  return m;
}

Index face_opposite(const VolumeData& d, Index t, Index apex) {
  for (int k = 0; k < 4; ++k)
    if (d.t(t)[size_t(k)] == apex) return k;
  return -1;
}

TEST(VolumeSwap, TwoThreeOnTwoFlatTets) {
  for (TetMeasure meas : {TetMeasure::MinSinDihedral, TetMeasure::RadiusRatio}) {
    Mesh m = flat_pair(0.15);
    ASSERT_TRUE(check::check_volume_mesh(m).ok);
    const double vol = test::domain_volumes(m)[1];
    VolumeData d = volume_data(m);
    const double before = worst(d, meas);
    VolumeSwapOptions o;
    o.measure = meas;
    VolumeSwapCounts c;
    ASSERT_TRUE(try_face_swap(d, 0, face_opposite(d, 0, 3), o, c));
    EXPECT_EQ(c.swaps23, 1);
    EXPECT_EQ(d.num_tets(), 3);
    EXPECT_GT(worst(d, meas), before);
    // The new edge is 3-4 (the two apices): in every tet.
    for (Index t = 0; t < d.num_slots(); ++t)
      if (d.alive[size_t(t)]) {
        EXPECT_TRUE(positive(d, d.t(t)));
        int n = 0;
        for (Index x : d.t(t)) n += x == 3 || x == 4;
        EXPECT_EQ(n, 2);
      }
    write_back(d, m);
    const check::Report r = check::check_volume_mesh(m);
    EXPECT_TRUE(r.ok) << r.to_string();
    EXPECT_NEAR(test::domain_volumes(m)[1], vol, 1e-12 * vol);
    // Swapping back is not an improvement: nothing happens.
    VolumeData d2 = volume_data(m);
    EXPECT_EQ(swap_pass(d2, o).total(), 0);
  }
}

TEST(VolumeSwap, NoTwoThreeWhenTheNewEdgeMissesTheFace) {
  // The apices above and below a point outside the triangle: the segment
  // between them misses the face, a new tet would be inverted.
  Mesh m(3);
  const double s = std::sqrt(3.0);
  const Index a = m.add_point({1, 0, 0}), b = m.add_point({-0.5, 0.5 * s, 0}), c = m.add_point({-0.5, -0.5 * s, 0});
  const Index d = m.add_point({1.2, 0.1, 0.1}), e = m.add_point({1.2, 0.1, -0.1});
  add_oriented(m, {a, b, c, d}, 1);
  add_oriented(m, {a, b, c, e}, 1);
  add_surface(m);
  VolumeData vd = volume_data(m);
  VolumeSwapOptions o;
  o.min_gain = -1;  // even a worse result would be taken if it were valid
  VolumeSwapCounts cnt;
  EXPECT_FALSE(try_face_swap(vd, 0, face_opposite(vd, 0, 3), o, cnt));
  EXPECT_EQ(vd.num_tets(), 2);
}

TEST(VolumeSwap, NoTwoThreeAcrossDomainsOrSurfaceFaces) {
  Mesh m = flat_pair(0.15);
  m.tet(1).domain = 2;
  add_surface(m);  // the shared face is now an interface triangle
  ASSERT_TRUE(check::check_volume_mesh(m).ok);
  VolumeData d = volume_data(m);
  VolumeSwapOptions o;
  VolumeSwapCounts c;
  EXPECT_FALSE(try_face_swap(d, 0, face_opposite(d, 0, 3), o, c));
  // Same domain, but the face is declared a surface triangle.
  Mesh m2 = flat_pair(0.15);
  VolumeData d2 = volume_data(m2);
  d2.protected_faces.push_back({0, 1, 2});
  std::sort(d2.protected_faces.begin(), d2.protected_faces.end());
  EXPECT_FALSE(try_face_swap(d2, 0, face_opposite(d2, 0, 3), o, c));
  EXPECT_EQ(c.swaps23, 0);
}

// Ring of n points on the unit circle at height z_i, edge a-b along the axis
// at +-half.
std::vector<Vec3> circle(int n, double wobble = 0) {
  std::vector<Vec3> r;
  for (int i = 0; i < n; ++i) {
    const double t = 2 * M_PI * i / n;
    r.push_back({std::cos(t), std::sin(t), (i % 2 ? wobble : -wobble)});
  }
  return r;
}

TEST(VolumeSwap, ThreeTwoOnThreeTetsAroundALongEdge) {
  Mesh m = ring_mesh({0, 0, 1.2}, {0, 0, -1.2}, circle(3));
  ASSERT_TRUE(check::check_volume_mesh(m).ok);
  const double vol = test::domain_volumes(m)[1];
  VolumeData d = volume_data(m);
  VolumeSwapOptions o;
  const double before = worst(d, o.measure);
  VolumeSwapCounts c;
  ASSERT_TRUE(try_edge_removal(d, 0, 1, o, c));
  EXPECT_EQ(c.swaps32, 1);
  EXPECT_EQ(c.edge_removals, 0);
  EXPECT_EQ(d.num_tets(), 2);
  EXPECT_GT(worst(d, o.measure), before);
  write_back(d, m);
  const check::Report r = check::check_volume_mesh(m);
  EXPECT_TRUE(r.ok) << r.to_string();
  EXPECT_NEAR(test::domain_volumes(m)[1], vol, 1e-12 * vol);
}

TEST(VolumeSwap, EdgeRemovalOnRingsOfFourToSix) {
  for (int n = 4; n <= 6; ++n) {
    // A long edge close to one side of its ring: the ring's tets on that
    // side are flat (their min dihedral sine 0.23-0.34 before, 0.50-0.75
    // after the removal, by the measure's scan of offsets and heights).
    Mesh m = ring_mesh({0.7, 0, 1.5}, {0.7, 0, -1.5}, circle(n, 0.05));
    ASSERT_TRUE(check::check_volume_mesh(m).ok) << n;
    const double vol = test::domain_volumes(m)[1];
    VolumeData d = volume_data(m);
    VolumeSwapOptions o;
    const double before = worst(d, o.measure);
    VolumeSwapCounts c;
    ASSERT_TRUE(try_edge_removal(d, 0, 1, o, c)) << n;
    EXPECT_EQ(c.edge_removals, 1);
    EXPECT_EQ(d.num_tets(), 2 * (n - 2));
    EXPECT_GT(worst(d, o.measure), before);
    write_back(d, m);
    const check::Report r = check::check_volume_mesh(m);
    EXPECT_TRUE(r.ok) << n << r.to_string();
    EXPECT_NEAR(test::domain_volumes(m)[1], vol, 1e-12 * vol);
    // The edge is gone.
    for (const Tet& t : m.tets()) {
      int k = 0;
      for (Index x : t.v) k += x == 0 || x == 1;
      EXPECT_LT(k, 2);
    }
  }
}

TEST(VolumeSwap, NoEdgeRemovalOfABoundaryEdge) {
  // An open ring (half of the six tets): the edge lies on the surface.
  Mesh m(3);
  const Index a = m.add_point({0, 0, 1.5}), b = m.add_point({0, 0, -1.5});
  std::vector<Index> r;
  for (const Vec3& p : circle(6)) r.push_back(m.add_point(p));
  for (int i = 0; i < 3; ++i) add_oriented(m, {a, b, r[size_t(i)], r[size_t(i) + 1]}, 1);
  add_surface(m);
  ASSERT_TRUE(check::check_volume_mesh(m).ok);
  VolumeData d = volume_data(m);
  VolumeSwapOptions o;
  o.min_gain = -1;
  VolumeSwapCounts c;
  EXPECT_FALSE(try_edge_removal(d, a, b, o, c));
  EXPECT_EQ(c.total(), 0);
}

TEST(VolumeSwap, PassOnAPerturbedLatticeKeepsItValid) {
  Mesh m = test::with_flat_tets(test::perturbed(test::kuhn_lattice(5), 0.06), 20, 0.9);
  ASSERT_TRUE(check::check_volume_mesh(m).ok);
  const auto surf = test::surface_points(m);
  const double vol = test::domain_volumes(m)[1];
  VolumeData d = volume_data(m);
  VolumeSwapOptions o;
  o.work_below = 1;
  const double before = worst(d, o.measure);
  const VolumeSwapCounts c = swap_pass(d, o);
  EXPECT_GT(c.total(), 0);
  EXPECT_GE(worst(d, o.measure), before);
  write_back(d, m);
  const check::Report r = check::check_volume_mesh(m);
  EXPECT_TRUE(r.ok) << r.to_string();
  EXPECT_NEAR(test::domain_volumes(m)[1], vol, 1e-12 * vol);
  for (auto& [p, x] : test::surface_points(m)) EXPECT_EQ(x, surf.at(p));
  EXPECT_EQ(test::surface_points(m).size(), surf.size());
}

}  // namespace
}  // namespace mg::improve
