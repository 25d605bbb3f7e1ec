// The 3D improvement driver (issue 6, section 7) on perturbed Kuhn lattices
// with one and two domains and deliberately flattened tets: valid before
// and after, volumes per domain kept, surface points bit-identical, quality
// up, functional down.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "check/mesh_check.h"
#include "check/quality.h"
#include "improve/volume_improve.h"
#include "mesh/mesh_samples.h"
#include "volume_meshes.h"

namespace mg::improve {
namespace {

struct Before {
  std::vector<double> volumes;
  std::map<Index, Vec3> surface;
  long long triangles;
};

Before record(const Mesh& m) {
  return {test::domain_volumes(m), test::surface_points(m), m.num_triangles()};
}

void expect_kept(const Mesh& m, const Before& b) {
  const check::Report r = check::check_volume_mesh(m);
  EXPECT_TRUE(r.ok) << r.to_string();
  const auto v = test::domain_volumes(m);
  ASSERT_EQ(v.size(), b.volumes.size());
  for (size_t k = 1; k < v.size(); ++k) EXPECT_NEAR(v[k], b.volumes[k], 1e-12 * b.volumes[k]) << "domain " << k;
  EXPECT_EQ(m.num_triangles(), b.triangles);
  for (auto& [p, x] : b.surface) {
    EXPECT_EQ(m.point(p)[0], x[0]);  // bit-identical
    EXPECT_EQ(m.point(p)[1], x[1]);
    EXPECT_EQ(m.point(p)[2], x[2]);
  }
}

void print(const char* name, const VolumeImproveStats& s) {
  std::printf("%s: min dihedral %.2f -> %.2f, rr mean %.3f -> %.3f, below 20: %.2f%% -> %.2f%%, err %.4g -> %.4g, "
              "moves %lld, 2-3 %lld, 3-2 %lld, removals %lld, tets %lld -> %lld\n",
              name, s.min_dihedral_before, s.min_dihedral_after, s.radius_ratio_mean_before, s.radius_ratio_mean_after,
              s.pct_below_20_before, s.pct_below_20_after, s.functional_before, s.functional_after, s.moves, s.swaps23,
              s.swaps32, s.edge_removals, s.tets_before, s.tets_after);
}

constexpr int kN = 6;
const double kH = 1.0 / kN;

Mesh hostile_lattice(unsigned seed = 7) {
  return test::with_flat_tets(test::perturbed(test::kuhn_lattice(kN), 0.35 * kH, seed), 30, 0.9, seed);
}

TEST(VolumeImprove, PerturbedLatticeGetsBetter) {
  Mesh m = hostile_lattice();
  ASSERT_TRUE(check::check_volume_mesh(m).ok);
  const Before b = record(m);
  const auto st = improve_volume(m, [](const Vec3&) { return kH; });
  print("lattice", st);
  expect_kept(m, b);
  EXPECT_GT(st.min_dihedral_after, st.min_dihedral_before + 10);
  EXPECT_GT(st.radius_ratio_mean_after, st.radius_ratio_mean_before + 0.05);
  EXPECT_LT(st.pct_below_20_after, st.pct_below_20_before);
  EXPECT_LT(st.functional_after, st.functional_before);
  EXPECT_GT(st.moves, 0);
  EXPECT_GT(st.swaps23 + st.swaps32 + st.edge_removals, 0);
}

TEST(VolumeImprove, TwoDomainsKeepTheirInterface) {
  Mesh m = test::with_flat_tets(
      test::perturbed(test::kuhn_lattice(kN, [](const Vec3& g) { return g[0] < 0.5 ? 1 : 2; }), 0.35 * kH), 30, 0.9);
  ASSERT_TRUE(check::check_volume_mesh(m).ok);
  const Before b = record(m);
  ASSERT_EQ(b.volumes.size(), 3u);
  const auto st = improve_volume(m, [](const Vec3&) { return kH; });
  print("two domains", st);
  expect_kept(m, b);
  // Every tet stays on its side of the interface plane x = 0.5.
  for (const Tet& t : m.tets()) {
    double cx = 0;
    for (Index p : t.v) cx += 0.25 * m.point(p)[0];
    EXPECT_EQ(t.domain, cx < 0.5 ? 1 : 2);
  }
  EXPECT_GT(st.min_dihedral_after, st.min_dihedral_before + 10);
  EXPECT_GT(st.radius_ratio_mean_after, st.radius_ratio_mean_before + 0.05);
}

TEST(VolumeImprove, JacobiVariantLowersTheFunctional) {
  Mesh m = test::perturbed(test::kuhn_lattice(kN), 0.35 * kH);
  const Before b = record(m);
  VolumeImproveOptions o;
  o.swap = false;
  o.jacobi = true;
  o.sweeps = 4;
  const auto st = improve_volume(m, [](const Vec3&) { return kH; }, o);
  print("jacobi", st);
  expect_kept(m, b);
  EXPECT_LT(st.functional_after, st.functional_before);
  EXPECT_GT(st.radius_ratio_mean_after, st.radius_ratio_mean_before);
  EXPECT_EQ(st.swaps23 + st.swaps32 + st.edge_removals, 0);
  EXPECT_EQ(st.tets_after, st.tets_before);
}

TEST(VolumeImprove, EachStepAlone) {
  for (const char* seq : {"g", "j", "m", "s", "sgsgm"}) {
    Mesh m = hostile_lattice(11);
    const Before b = record(m);
    VolumeImproveOptions o;
    o.sequence = seq;
    o.sweeps = 2;
    const auto st = improve_volume(m, [](const Vec3&) { return kH; }, o);
    print(seq, st);
    expect_kept(m, b);
    const bool swaps = std::string(seq).find('s') != std::string::npos;
    EXPECT_EQ(st.moves > 0, std::string(seq) != "s") << seq;
    EXPECT_EQ(st.swaps23 + st.swaps32 + st.edge_removals > 0, swaps) << seq;
    EXPECT_GE(st.min_dihedral_after, st.min_dihedral_before) << seq;
  }
}

TEST(VolumeImprove, HostileSettingsNeverInvert) {
  // Huge Jacobi damping, a huge edge weight, no floor, every tet a swap
  // candidate, no required gain: the exact orientation tests still hold.
  for (unsigned seed : {1u, 2u, 3u}) {
    Mesh m = test::with_flat_tets(test::perturbed(test::kuhn_lattice(4), 0.45 / 4, seed), 40, 0.99, seed);
    ASSERT_TRUE(check::check_volume_mesh(m).ok);
    const Before b = record(m);
    VolumeImproveOptions o;
    o.sequence = "jgsjsg";
    o.sweeps = 3;
    o.jacobi_damping = 20;
    o.edge_weight = 50;
    o.shape_power = 3;
    o.quality_floor = 0;
    o.swap_options.work_below = 1;
    o.swap_options.min_gain = 0;
    improve_volume(m, [](const Vec3& p) { return 0.01 + p[0]; }, o);
    expect_kept(m, b);
  }
}

TEST(VolumeImprove, ZeroSweepsChangeNothing) {
  Mesh m = hostile_lattice(5);
  const Mesh before = m;
  VolumeImproveOptions o;
  o.sweeps = 0;
  const auto st = improve_volume(m, [](const Vec3&) { return kH; }, o);
  EXPECT_EQ(st.min_dihedral_after, st.min_dihedral_before);
  EXPECT_EQ(st.moves + st.swaps23 + st.swaps32 + st.edge_removals, 0);
  EXPECT_EQ(m.points(), before.points());
  ASSERT_EQ(m.num_tets(), before.num_tets());
  for (Index t = 0; t < m.num_tets(); ++t) EXPECT_EQ(m.tet(t).v, before.tet(t).v);
}

TEST(VolumeImprove, BadSizesAndEmptyMeshesAreHarmless) {
  // h = 0, negative or NaN makes err infinite or undefined: no point moves
  // on its account, swaps (which do not use h) still keep the mesh valid.
  for (double h : {0.0, -1.0, std::nan("")}) {
    Mesh m = hostile_lattice(9);
    const Before b = record(m);
    improve_volume(m, [h](const Vec3&) { return h; });
    expect_kept(m, b);
  }
  Mesh surface_only = test::kuhn_lattice(2);
  while (surface_only.num_tets() > 0) surface_only.remove_tet(surface_only.num_tets() - 1);
  const auto pts = surface_only.points();
  const auto st = improve_volume(surface_only, [](const Vec3&) { return 0.5; });
  EXPECT_EQ(st.tets_after, 0);
  EXPECT_EQ(surface_only.points(), pts);
}

// Random seeds and strengths: always valid, never worse at the worst tet.
TEST(VolumeImprove, RandomLatticesNeverGetWorse) {
  for (unsigned seed = 20; seed < 26; ++seed) {
    const double amount = 0.1 + 0.05 * (seed % 6);
    Mesh m = test::with_flat_tets(
        test::perturbed(test::kuhn_lattice(4, [seed](const Vec3& g) { return (seed % 2 && g[2] > 0.5) ? 2 : 1; }),
                        amount / 4, seed),
        int(seed % 4) * 10, 0.95, seed);
    ASSERT_TRUE(check::check_volume_mesh(m).ok) << seed;
    const Before b = record(m);
    const auto st = improve_volume(m, [](const Vec3& p) { return 0.2 + 0.1 * p[1]; });
    expect_kept(m, b);
    EXPECT_GE(st.min_dihedral_after, st.min_dihedral_before) << seed;
    EXPECT_GT(st.min_dihedral_after, 15.0) << seed;
  }
}

// write_back over blocks side by side (issue 18): the points in place, then
// the live tets in slot order, into a mesh with more tets than live ones
// (slots removed) and with fewer (tets added), the same for any count.
TEST(VolumeImprove, WriteBackOnThreadsKeepsSlotOrder) {
  const Mesh base = samples::grid_cube(25, 0.1);
  ASSERT_GT(base.num_tets(), 2 * 32768);  // three blocks of slots
  for (int grow : {0, 1}) {
    VolumeData d = volume_data(base);
    for (Index t = 0; t < d.num_slots(); t += 53) d.remove_tet(t);
    if (grow) {  // more live tets than the mesh has (the new ones need not be a valid mesh here)
      for (Index t = 0; t < 40000; ++t) {
        const TetV v = d.t(t + 1);  // a copy: add_tet may move the array
        d.add_tet(v, 2);
      }
    }
    for (Index p = 0; p < d.num_points(); p += 7) d.p(p)[1] += 1e-4;
    std::vector<Tet> want;
    for (Index t = 0; t < d.num_slots(); ++t)
      if (d.alive[size_t(t)]) want.push_back(Tet{d.t(t), d.domain[size_t(t)]});
    ASSERT_EQ(want.size() > size_t(base.num_tets()), bool(grow));
    for (int threads : {1, 2, 3, 8}) {
      Mesh m = base;
      write_back(d, m, threads);
      ASSERT_EQ(size_t(m.num_tets()), want.size()) << grow << " " << threads;
      for (size_t i = 0; i < want.size(); ++i) {
        EXPECT_EQ(m.tet(Index(i)).v, want[i].v) << i;
        EXPECT_EQ(m.tet(Index(i)).domain, want[i].domain) << i;
      }
      ASSERT_EQ(m.num_points(), d.num_points());
      for (Index p = 0; p < d.num_points(); ++p)
        EXPECT_TRUE(m.point(p)[0] == d.p(p)[0] && m.point(p)[1] == d.p(p)[1] && m.point(p)[2] == d.p(p)[2]) << p;
    }
  }
}

}  // namespace
}  // namespace mg::improve
