// tet_mesh_quality on several threads (issue 18): the figures are found
// side by side but summed in tet order, so they are those of one thread,
// bit for bit, on a mesh of several rounds of blocks.
#include <gtest/gtest.h>

#include <cmath>
#include <utility>

#include "check/quality.h"
#include "mesh/element_quality.h"
#include "mesh/mesh.h"

namespace mg {
namespace {

// An n^3 grid of cubes with jittered corners, each cube as the 6 tets
// around its diagonal from corner 0 to corner 7, each made positive.
Mesh jittered_grid(int n) {
  Mesh m(3);
  auto id = [n](int i, int j, int k) { return Index((k * (n + 1) + j) * (n + 1) + i); };
  for (int k = 0; k <= n; ++k)
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i) {
        // A fixed, smooth jitter: the tets differ, the cubes stay valid.
        const double e = 0.1 * std::sin(1.7 * i + 2.3 * j + 0.7 * k);
        m.add_point({i + e, j - 0.5 * e, k + 0.3 * e});
      }
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        Index c[8];
        for (int b = 0; b < 8; ++b) c[b] = id(i + (b & 1), j + (b >> 1 & 1), k + (b >> 2 & 1));
        // The six tets (0, a, b, 7) along the paths 0 -> a -> b -> 7.
        const int path[6][2] = {{1, 3}, {2, 3}, {2, 6}, {4, 6}, {4, 5}, {1, 5}};
        for (const auto& p : path) {
          Tet t{{c[0], c[p[0]], c[p[1]], c[7]}, 1};
          if (tet_volume(m.point(t.v[0]), m.point(t.v[1]), m.point(t.v[2]), m.point(t.v[3])) < 0)
            std::swap(t.v[2], t.v[3]);
          m.add_tet(t);
        }
      }
  return m;
}

TEST(QualityThreads, SameFiguresForAnyThreadCount) {
  const Mesh m = jittered_grid(40);
  ASSERT_EQ(m.num_tets(), 384000);
  const check::TetQuality one = check::tet_mesh_quality(m);
  EXPECT_GT(one.min_volume, 0);
  for (int threads : {2, 3, 8}) {
    const check::TetQuality q = check::tet_mesh_quality(m, threads);
    EXPECT_EQ(q.tets, one.tets);
    // Exact equality: the same sums in the same order.
    EXPECT_EQ(q.volume, one.volume) << threads;
    EXPECT_EQ(q.min_volume, one.min_volume) << threads;
    EXPECT_EQ(q.min_dihedral, one.min_dihedral) << threads;
    EXPECT_EQ(q.max_dihedral, one.max_dihedral) << threads;
    EXPECT_EQ(q.radius_ratio_mean, one.radius_ratio_mean) << threads;
    EXPECT_EQ(q.radius_ratio_min, one.radius_ratio_min) << threads;
    EXPECT_EQ(q.pct_min_dihedral_below_20, one.pct_min_dihedral_below_20) << threads;
    EXPECT_EQ(q.min_dihedral_hist.count, one.min_dihedral_hist.count) << threads;
    EXPECT_EQ(check::to_json(q), check::to_json(one)) << threads;
  }
}

}  // namespace
}  // namespace mg
