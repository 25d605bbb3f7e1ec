// The lattice core (lattice_core.h): its tets positive and congruent, its
// boundary closed and outward, nothing of it near the surface or outside the
// domain, none where the size field is not flat; and the front around it
// (mesh_volumes with lattice.min_expected) gives a valid mesh, the same for
// any thread count, with split domains too.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "check/mesh_check.h"
#include "check/quality.h"
#include "front3d/lattice_core.h"
#include "front3d/volume_mesher.h"
#include "geom/predicates.h"
#include "mesh/element_quality.h"
#include "surfaces.h"

namespace mg::front3d {
namespace {

// The domain-1 front of a test surface (normals into the domain).
std::vector<std::array<Index, 3>> front_of(const Mesh& m, int domain = 1) {
  std::vector<std::array<Index, 3>> f;
  for (const Triangle& t : m.triangles()) {
    const FaceDescriptor& fd = m.face_descriptor(t.face);
    if (fd.domain_out == domain) f.push_back({t.v[0], t.v[1], t.v[2]});
    if (fd.domain_in == domain) f.push_back({t.v[0], t.v[2], t.v[1]});
  }
  return f;
}

double dist_to_triangle_box(const Mesh& m, const std::array<Index, 3>& f, const Vec3& x) {
  // Distance from x to the face's bounding box (a lower bound of nothing:
  // the core keeps gap * h from every face's box).
  double d2 = 0;
  for (int k = 0; k < 3; ++k) {
    double lo = 1e300, hi = -1e300;
    for (Index p : f) lo = std::min(lo, m.point(p)[k]), hi = std::max(hi, m.point(p)[k]);
    const double e = x[k] < lo ? lo - x[k] : x[k] > hi ? x[k] - hi : 0;
    d2 += e * e;
  }
  return std::sqrt(d2);
}

struct CoreCheck {
  double volume = 0;
};

// Every tet positive with the volume of a BCC tet (a^3 / 12); the boundary
// closed (each edge in two boundary faces, opposite ways) and outward (its
// divergence volume is the tets' volume).
CoreCheck check_core(const Mesh& m, const LatticeCore& c, double a) {
  CoreCheck out;
  auto X = [&](Index p) -> const double* {
    return p < m.num_points() ? m.point(p).data() : c.points[static_cast<size_t>(p - m.num_points())].data();
  };
  for (const auto& t : c.tets) {
    EXPECT_GT(pred::orient3d(X(t[0]), X(t[1]), X(t[2]), X(t[3])), 0);
    const double* p[4] = {X(t[0]), X(t[1]), X(t[2]), X(t[3])};
    const double u[3] = {p[1][0] - p[0][0], p[1][1] - p[0][1], p[1][2] - p[0][2]};
    const double v[3] = {p[2][0] - p[0][0], p[2][1] - p[0][1], p[2][2] - p[0][2]};
    const double w[3] = {p[3][0] - p[0][0], p[3][1] - p[0][1], p[3][2] - p[0][2]};
    const double vol = std::abs(u[0] * (v[1] * w[2] - v[2] * w[1]) - u[1] * (v[0] * w[2] - v[2] * w[0]) +
                                u[2] * (v[0] * w[1] - v[1] * w[0])) / 6;
    EXPECT_NEAR(vol, a * a * a / 12, 1e-9 * a * a * a);
    out.volume += vol;
  }
  std::map<std::pair<Index, Index>, int> edges;
  double div = 0;
  for (const auto& f : c.front) {
    for (int i = 0; i < 3; ++i) ++edges[{f[i], f[(i + 1) % 3]}];
    const double *A = X(f[0]), *B = X(f[1]), *C = X(f[2]);
    div += (A[0] * (B[1] * C[2] - B[2] * C[1]) + A[1] * (B[2] * C[0] - B[0] * C[2]) +
            A[2] * (B[0] * C[1] - B[1] * C[0])) / 6;
  }
  for (const auto& [e, n] : edges) {
    EXPECT_EQ(n, 1) << "boundary edge used twice the same way";
    EXPECT_EQ(edges.count({e.second, e.first}), 1u) << "open boundary edge";
  }
  EXPECT_NEAR(div, out.volume, 1e-9 * out.volume) << "the boundary faces must point out of the core";
  return out;
}

// gap_plane at its default and at 0.3, where the shell on the cube's faces
// (T 0.79 h and 0.49 h by the grid shift) is thinner than gap allows.
class LatticeCoreCube : public ::testing::TestWithParam<double> {};

TEST_P(LatticeCoreCube, HasACoreAwayFromItsFaces) {
  Mesh m = test::voxel_surface({4, 4, 4}, {2.5, 2.5, 2.5}, [](int, int, int) { return 1; });  // [0,10]^3
  const auto faces = front_of(m);
  LatticeOptions opt;
  if (GetParam() > 0) opt.gap_plane = GetParam();
  const double h = 1;
  const LatticeCore c = lattice_core(m, faces, [h](const Vec3&) { return h; }, opt);
  ASSERT_GT(c.cubes, 0);
  EXPECT_FALSE(c.tets.empty());
  const double a = opt.spacing * h;
  const CoreCheck k = check_core(m, c, a);
  EXPECT_GT(k.volume, 0.3 * 1000);
  EXPECT_LT(k.volume, 1000);
  // The cube's faces lie on grid planes: the core keeps gap_plane from
  // them, and the shell between each face and the core is one layer of
  // cells thick at most, gap_plane <= T < gap_plane + a / 2.
  double T[6] = {1e300, 1e300, 1e300, 1e300, 1e300, 1e300};
  for (const Vec3& x : c.points) {
    for (const auto& f : faces) EXPECT_GE(dist_to_triangle_box(m, f, x), opt.gap_plane * h - 1e-9);
    for (int k = 0; k < 3; ++k) T[2 * k] = std::min(T[2 * k], x[k]), T[2 * k + 1] = std::min(T[2 * k + 1], 10 - x[k]);
  }
  for (double t : T) {
    EXPECT_GE(t, opt.gap_plane * h - 1e-9);
    EXPECT_LT(t, opt.gap_plane * h + a / 2 + 1e-9);
  }
  if (opt.gap_plane < opt.gap) { EXPECT_LT(*std::min_element(T, T + 6), opt.gap * h); }
}

INSTANTIATE_TEST_SUITE_P(GapPlane, LatticeCoreCube, ::testing::Values(0.0, 0.3));

TEST(LatticeCore, NothingInsideAHoleOrWhereTheSizeIsNotFlat) {
  // Domain 1: a 6x6x6 block of cells of size 2 without its central 2x2x2
  // (a hole, outside the domain); the size is 1 for x < 6 and 0.7 beyond.
  Mesh m = test::voxel_surface({6, 6, 6}, {2, 2, 2}, [](int i, int j, int k) {
    const bool hole = i >= 2 && i < 4 && j >= 2 && j < 4 && k >= 2 && k < 4;
    return hole ? 0 : 1;
  });
  const auto faces = front_of(m);
  auto h = [](const Vec3& x) { return x[0] < 6 ? 1.0 : 0.7; };
  const LatticeCore c = lattice_core(m, faces, h, LatticeOptions{});
  ASSERT_GT(c.cubes, 0);
  check_core(m, c, LatticeOptions{}.spacing);
  for (const Vec3& x : c.points) {
    const bool in_hole = x[0] > 4 && x[0] < 8 && x[1] > 4 && x[1] < 8 && x[2] > 4 && x[2] < 8;
    EXPECT_FALSE(in_hole) << x[0] << " " << x[1] << " " << x[2];
    EXPECT_LE(x[0], 6 + 1e-9) << "a core where the size field is 0.7 of the largest";
  }
}

TEST(LatticeCore, NoCoreInAThinSlab) {
  Mesh m = test::voxel_surface({10, 10, 1}, {1, 1, 0.8}, [](int, int, int) { return 1; });
  const LatticeCore c = lattice_core(m, front_of(m), [](const Vec3&) { return 1.0; }, LatticeOptions{});
  EXPECT_EQ(c.cubes, 0);
  EXPECT_TRUE(c.tets.empty());
  EXPECT_TRUE(c.front.empty());
}

// On a curved surface the core follows the surface to within the gap and
// about a cube (the test grid is half a cube), where whole cubes left a
// staircase of up to two cube diagonals: its volume is at least that of the
// ball of radius R - (gap + 1.3 spacing) h. The tets of its boundary were
// checked for a closed manifold (check_core).
TEST(LatticeCore, FollowsACurvedSurfaceClosely) {
  const double R = 10.0;
  const Mesh m = test::sphere_surface(4, R);
  const double h = test::mean_edge(m);
  LatticeOptions opt;
  const LatticeCore c = lattice_core(m, front_of(m), [h](const Vec3&) { return h; }, opt);
  const CoreCheck k = check_core(m, c, opt.spacing * h);
  const double r = R - (opt.gap + 1.3 * opt.spacing) * h;
  const double want = 4.0 / 3 * M_PI * r * r * r;
  std::printf("  h %.3f: core volume %.1f, ball of radius %.2f: %.1f, ball: %.1f\n", h, k.volume, r, want,
              4.0 / 3 * M_PI * R * R * R);
  EXPECT_GT(k.volume, want);
}

// The grid loops side by side (threads): the same points, tets and
// boundary, in the same order, for any thread count, on a core large
// enough for several blocks of its face sort.
TEST(LatticeCore, SameCoreForAnyThreadCount) {
  const Mesh m = test::sphere_surface(4, 10.0);
  const double h = 0.5 * test::mean_edge(m);
  const LatticeOptions opt;
  const auto faces = front_of(m);
  const LatticeCore one = lattice_core(m, faces, [h](const Vec3&) { return h; }, opt, 1);
  ASSERT_GT(one.tets.size(), 50000u);  // two blocks of the face keys' fill (32,768 tets each)
  for (int threads : {2, 3, 8}) {
    const LatticeCore c = lattice_core(m, faces, [h](const Vec3&) { return h; }, opt, threads);
    EXPECT_EQ(c.cubes, one.cubes) << threads;
    EXPECT_TRUE(c.points == one.points) << threads;
    EXPECT_TRUE(c.tets == one.tets) << threads;
    EXPECT_TRUE(c.front == one.front) << threads;
  }
}

// room_for (the domain's expected tets): the same core, its tet array with
// room for the shell's tets, at most as many again as its own, so a split
// domain's cells append to it without moving it.
TEST(LatticeCore, RoomForTheShellsTets) {
  const Mesh m = test::sphere_surface(3, 10.0);
  const double h = 0.7 * test::mean_edge(m);
  const auto faces = front_of(m);
  const LatticeCore plain = lattice_core(m, faces, [h](const Vec3&) { return h; }, LatticeOptions{});
  const size_t n = plain.tets.size();
  ASSERT_GT(n, 1000u);
  for (double room : {1.3 * double(n), 10.0 * double(n), 0.5 * double(n), 1e300 * 1e300}) {
    LatticeOptions opt;
    opt.room_for = room;
    const LatticeCore c = lattice_core(m, faces, [h](const Vec3&) { return h; }, opt);
    EXPECT_TRUE(c.tets == plain.tets) << room;
    EXPECT_TRUE(c.points == plain.points) << room;
    EXPECT_TRUE(c.front == plain.front) << room;
    EXPECT_GE(c.tets.capacity(), size_t(std::min(2.0 * double(n), std::max(double(n), room)))) << room;
    EXPECT_LE(c.tets.capacity(), 2 * n + 16) << room;  // not more than as many again (+ the allocator's rounding)
  }
}

// The flood fill of the test grid's cells, the removal of small parts and
// the numbering of the points side by side (connected sets by union-find
// over ranges of cells or tets, joined across the ranges): the same core
// for any thread count where there are several sets: a hole (a set outside
// the domain, dropped by its parity test), a block apart (a part too small,
// dropped), a region where the size is not flat.
TEST(LatticeCore, SameSetsAndPartsForAnyThreadCount) {
  const Mesh holed = test::voxel_surface({6, 6, 6}, {2, 2, 2}, [](int i, int j, int k) {
    const bool hole = i >= 2 && i < 4 && j >= 2 && j < 4 && k >= 2 && k < 4;
    return hole ? 0 : 1;
  });
  const Mesh blocks = test::voxel_surface({11, 11, 11}, {2, 2, 2}, [](int i, int j, int k) {
    return (i < 7 && j < 7 && k < 7) || (i >= 8 && j >= 8 && k >= 8) ? 1 : 0;
  });
  auto holed_h = [](const Vec3& x) { return x[0] < 6 ? 0.5 : 0.35; };
  auto blocks_h = [](const Vec3&) { return 1.0; };
  for (int c = 0; c < 2; ++c) {
    const Mesh& m = c == 0 ? holed : blocks;
    const auto faces = front_of(m);
    auto core = [&](int threads) {
      return c == 0 ? lattice_core(m, faces, holed_h, LatticeOptions{}, threads)
                    : lattice_core(m, faces, blocks_h, LatticeOptions{}, threads);
    };
    const LatticeCore one = core(1);
    ASSERT_GT(one.tets.size(), 2000u) << c;
    check_core(m, one, LatticeOptions{}.spacing * (c == 0 ? 0.5 : 1.0));
    for (int threads : {2, 3, 8}) {
      const LatticeCore k = core(threads);
      EXPECT_EQ(k.cubes, one.cubes) << c << " " << threads;
      EXPECT_TRUE(k.points == one.points) << c << " " << threads;
      EXPECT_TRUE(k.tets == one.tets) << c << " " << threads;
      EXPECT_TRUE(k.front == one.front) << c << " " << threads;
    }
  }
}

// A part of the core of fewer than ~2000 tets (a block's corner) is
// dropped: it saves few steps and its shell is tight on several sides.
TEST(LatticeCore, NoSmallParts) {
  // A block of 14 x 14 x 14 with h 1 (a core of ~15k tets) and one of
  // 6 x 6 x 6 (at most ~600 tets) apart, one domain.
  Mesh m = test::voxel_surface({11, 11, 11}, {2, 2, 2}, [](int i, int j, int k) {
    const bool big = i < 7 && j < 7 && k < 7;
    const bool small = i >= 8 && j >= 8 && k >= 8;
    return big || small ? 1 : 0;
  });
  const LatticeCore c = lattice_core(m, front_of(m), [](const Vec3&) { return 1.0; }, LatticeOptions{});
  ASSERT_GT(c.tets.size(), 2000u);
  check_core(m, c, LatticeOptions{}.spacing);
  for (const Vec3& x : c.points)
    EXPECT_LT(std::max({x[0], x[1], x[2]}), 15.0) << "a core point in the small block";
}

// The front meshes the shell: a valid mesh whose volume is the enclosed
// one, with the core's tets counted, better on the mean radius ratio than
// the front alone, the same for 1 and 2 threads and with a split domain.
TEST(LatticeCore, FrontAroundTheCoreGivesAValidMesh) {
  const Mesh surface = test::sphere_surface(3, 10.0);
  const double h = test::mean_edge(surface);
  struct Run {
    Mesh m;
    VolumeResult r;
  };
  auto run = [&](bool core, int threads, int regions) {
    Run x{surface, {}};
    VolumeOptions opt;
    opt.threads = threads;
    opt.regions = regions;
    if (core) opt.lattice.min_expected = 1;
    x.r = mesh_volumes(x.m, [h](const Vec3&) { return h; }, opt);
    EXPECT_TRUE(x.r.ok) << x.r.error;
    const check::Report rep = check::check_volume_mesh(x.m);
    EXPECT_TRUE(rep.ok) << rep.to_string();
    double vol = 0;
    for (const Tet& t : x.m.tets()) {
      EXPECT_GT(pred::orient3d(x.m.point(t.v[0]).data(), x.m.point(t.v[1]).data(), x.m.point(t.v[2]).data(),
                               x.m.point(t.v[3]).data()),
                0);
      vol += tet_volume(x.m.point(t.v[0]), x.m.point(t.v[1]), x.m.point(t.v[2]), x.m.point(t.v[3]));
    }
    const double want = test::enclosed_volume(x.m, 1);
    EXPECT_NEAR(vol, want, 1e-9 * want);
    EXPECT_EQ(x.r.stats.tets, x.m.num_tets());
    return x;
  };
  const Run plain = run(false, 1, 1);
  const Run one = run(true, 1, 1);
  EXPECT_EQ(plain.r.stats.core_tets, 0);
  ASSERT_GT(one.r.stats.core_tets, one.m.num_tets() / 10);
  EXPECT_LT(one.r.stats.steps, plain.r.stats.steps);
  const check::TetQuality qp = check::tet_mesh_quality(plain.m), qc = check::tet_mesh_quality(one.m);
  EXPECT_GT(qc.radius_ratio_mean, qp.radius_ratio_mean - 0.01);
  // Before any improvement (the program improves after the front): both have
  // slivers where the shell meets the surface; the quality after improvement is
  // asserted in tests/app/core_test.cpp.
  std::printf("  front alone: min dihedral %.2f, mean radius ratio %.4f, %d tets; with the core: %.2f, %.4f, %d tets (%lld core)\n",
              qp.min_dihedral, qp.radius_ratio_mean, plain.m.num_tets(), qc.min_dihedral, qc.radius_ratio_mean,
              one.m.num_tets(), one.r.stats.core_tets);
  const Run two = run(true, 2, 1);
  EXPECT_EQ(two.m.points(), one.m.points());
  ASSERT_EQ(two.m.num_tets(), one.m.num_tets());
  for (Index i = 0; i < one.m.num_tets(); ++i) EXPECT_EQ(two.m.tet(i).v, one.m.tet(i).v);
  const Run split = run(true, 2, 2);
  EXPECT_EQ(split.r.stats.core_tets, one.r.stats.core_tets);
  EXPECT_GT(split.r.stats.set_aside, 0);
  // The rest of a split domain after its cells takes the cells' tets at
  // once (the points' lists built over ranges of points): the same mesh
  // for 1 and 3 threads.
  const Run split1 = run(true, 1, 2), split3 = run(true, 3, 2);
  EXPECT_EQ(split3.m.points(), split1.m.points());
  ASSERT_EQ(split3.m.num_tets(), split1.m.num_tets());
  for (Index i = 0; i < split1.m.num_tets(); ++i) EXPECT_EQ(split3.m.tet(i).v, split1.m.tet(i).v);
  EXPECT_EQ(split.m.points(), split1.m.points());
}

}  // namespace
}  // namespace mg::front3d
