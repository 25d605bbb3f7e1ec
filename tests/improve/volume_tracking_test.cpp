// What the 3D improvement skips (issue 18, volume_data.h "change tracking",
// volume_improve.h settle_lattice): tracked passes give exactly the
// untracked passes' mesh, and a lattice core's inner points stay where they
// are while the shell around them is improved.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "check/mesh_check.h"
#include "check/quality.h"
#include "improve/volume_improve.h"
#include "volume_meshes.h"

namespace mg::improve {
namespace {

// Cubes [0, n)^3 of side 1/n filled by the body-centred cubic lattice (as
// front3d/lattice_core.h: for each pair of face-adjacent cubes, the two
// centres with each edge of their common face), the outer faces as surface
// triangles; then every free point within one cube of the surface moved at
// random by up to 0.15 of a cube (a "shell" to improve).
Mesh perturbed_bcc_block(int n, unsigned seed) {
  Mesh m(3);
  const double s = 1.0 / n;
  auto corner = [&](int i, int j, int k) { return Index((i * (n + 1) + j) * (n + 1) + k); };
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j)
      for (int k = 0; k <= n; ++k) m.add_point({i * s, j * s, k * s});
  const Index c0 = m.num_points();
  auto centre = [&](int i, int j, int k) { return c0 + Index((i * n + j) * n + k); };
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k) m.add_point({(i + 0.5) * s, (j + 0.5) * s, (k + 0.5) * s});
  for (int a = 0; a < 3; ++a)
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j)
        for (int k = 0; k + 1 < n; ++k) {
          // Cubes x and x + e_a (x_a = k), their common face at x_a = k + 1.
          int x[3] = {i, j, k}, y[3] = {i, j, k};
          std::swap(x[a], x[2]), std::swap(y[a], y[2]);
          y[a] += 1;
          const Index c1 = centre(x[0], x[1], x[2]), c2 = centre(y[0], y[1], y[2]);
          // The face's four corners in order around it.
          const int b = (a + 1) % 3, c = (a + 2) % 3;
          Index q[4];
          for (int r = 0; r < 4; ++r) {
            int p[3] = {x[0], x[1], x[2]};
            p[a] += 1;
            p[b] += (r == 1 || r == 2);
            p[c] += (r >= 2);
            q[r] = corner(p[0], p[1], p[2]);
          }
          for (int r = 0; r < 4; ++r) test::add_oriented(m, {c1, c2, q[r], q[(r + 1) % 4]}, 1);
        }
  test::add_surface(m);
  std::vector<char> on_surface(size_t(m.num_points()), 0);
  for (const Triangle& t : m.triangles())
    for (Index p : t.v) on_surface[size_t(p)] = 1;
  std::vector<std::vector<Index>> star(size_t(m.num_points()));
  for (Index t = 0; t < m.num_tets(); ++t)
    for (Index p : m.tets()[size_t(t)].v) star[size_t(p)].push_back(t);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-0.15 * s, 0.15 * s);
  for (Index p = 0; p < m.num_points(); ++p) {
    Vec3& x = m.point(p);
    const double depth = std::min({x[0], x[1], x[2], 1 - x[0], 1 - x[1], 1 - x[2]});
    if (on_surface[size_t(p)] || depth > 1.01 * s) continue;
    const Vec3 old = x;
    for (int tries = 0; tries < 20; ++tries) {
      x = {old[0] + u(rng), old[1] + u(rng), old[2] + u(rng)};
      bool ok = true;
      for (Index t : star[size_t(p)]) ok = ok && test::tet_positive(m, m.tets()[size_t(t)].v);
      if (ok) break;
      x = old;
    }
  }
  return m;
}

// Free points whose star is 24 tets of the BCC lattice tet's shape and
// whose neighbours' stars are too (what improve_volume leaves out).
std::vector<Index> inner_lattice_points(const Mesh& m) {
  VolumeData d = volume_data(m);
  const double a[3] = {0, 0, 0}, b[3] = {1, 0, 0}, c[3] = {0.5, 0.5, 0.5}, e[3] = {0.5, 0.5, -0.5};
  const double q = std::max(tet_measure(a, b, c, e, TetMeasure::MinSinDihedral),
                            tet_measure(b, a, c, e, TetMeasure::MinSinDihedral));
  std::vector<char> lattice(size_t(d.num_points()), 0);
  for (Index p = 0; p < d.num_points(); ++p) {
    if (d.fixed[size_t(p)] || d.star[size_t(p)].size() != 24) continue;
    bool all = true;
    for (Index t : d.star[size_t(p)])
      all = all && std::abs(tet_measure(d, d.t(t), TetMeasure::MinSinDihedral) - q) < 1e-9;
    lattice[size_t(p)] = all;
  }
  std::vector<Index> out;
  for (Index p = 0; p < d.num_points(); ++p) {
    bool inner = lattice[size_t(p)];
    for (Index t : d.star[size_t(p)])
      for (Index x : d.t(t)) inner = inner && lattice[size_t(x)];
    if (inner) out.push_back(p);
  }
  return out;
}

TEST(VolumeTracking, TrackedPassesGiveTheSameMesh) {
  const Mesh m = test::with_flat_tets(test::perturbed(test::kuhn_lattice(6), 0.3 / 6, 11), 20, 0.9, 5);
  VolumeData plain = volume_data(m), tracked = plain;
  tracked.track(TetMeasure::MinSinDihedral);
  const auto h = [](const Vec3& p) { return 0.15 + 0.05 * p[0]; };
  VolumeSmoothOptions so;
  VolumeSwapOptions wo;
  VolumeSplitOptions po;
  long long changes = 0;
  for (int round = 0; round < 3; ++round)
    for (VolumeData* d : {&plain, &tracked}) {
      const std::vector<double> node_h = node_sizes(*d, h);
      const long long n = swap_pass(*d, wo).total() + swap_pass(*d, wo).total() + smooth_gauss_seidel(*d, node_h, so) +
                          smooth_gauss_seidel(*d, node_h, so) + polish_worst(*d, so, 0.5) + split_worst(*d, po);
      if (d == &plain) changes += n;
    }
  EXPECT_GT(changes, 100);  // the passes did work, most of it repeated on settled parts
  EXPECT_EQ(plain.xyz, tracked.xyz);
  EXPECT_EQ(plain.tet, tracked.tet);
  EXPECT_EQ(plain.alive, tracked.alive);
}

TEST(VolumeTracking, LatticeCorePointsStayWhileTheShellImproves) {
  const Mesh start = perturbed_bcc_block(10, 3);
  ASSERT_TRUE(check::check_volume_mesh(start).ok);
  const std::vector<Index> inner = inner_lattice_points(start);
  ASSERT_GT(inner.size(), 50u);
  const auto h = [](const Vec3&) { return 0.11; };
  Mesh on = start, off = start;
  const auto st_on = improve_volume(on, h);
  VolumeImproveOptions o;
  o.settle_lattice = false;
  const auto st_off = improve_volume(off, h, o);
  for (const Mesh* m : {&on, &off}) EXPECT_TRUE(check::check_volume_mesh(*m).ok);
  long long moved_off = 0;
  for (Index p : inner) {
    EXPECT_EQ(on.point(p), start.point(p)) << p;  // bit-identical
    moved_off += off.point(p) != start.point(p);
  }
  // Without settling, the smoothing wave from the shell moves them.
  EXPECT_GT(moved_off, 0);
  EXPECT_GT(st_on.moves, 0);
  EXPECT_LT(st_on.moves, st_off.moves);
  EXPECT_GT(st_on.min_dihedral_after, st_on.min_dihedral_before + 5);
  EXPECT_GT(st_on.min_dihedral_after, st_off.min_dihedral_after - 1.0);
  EXPECT_GT(st_on.radius_ratio_mean_after, st_off.radius_ratio_mean_after - 0.01);
}

}  // namespace
}  // namespace mg::improve
