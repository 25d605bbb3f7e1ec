// 3D improvement in parts (volume_improve_split.h, issue 18 "threads inside
// one domain"): the parts' frozen points, the extract/merge round trip, and
// the whole split improvement: valid, volumes and surface kept, as good as
// the unsplit improvement, and the same mesh for any thread count.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <thread>

#include "check/mesh_check.h"
#include "improve/volume_improve_split.h"
#include "mesh/mesh_samples.h"
#include "volume_meshes.h"

namespace mg::improve {
namespace {

constexpr int kN = 10;
const double kH = 1.0 / kN;
const SizeAt kSize = [](const Vec3&) { return kH; };

Mesh hostile_lattice(unsigned seed = 7) {
  return test::with_flat_tets(test::perturbed(test::kuhn_lattice(kN), 0.35 * kH, seed), 60, 0.9, seed);
}

bool same_mesh(const Mesh& a, const Mesh& b) {
  if (a.num_points() != b.num_points() || a.num_tets() != b.num_tets()) return false;
  for (Index i = 0; i < a.num_points(); ++i)
    if (a.point(i) != b.point(i)) return false;
  for (Index i = 0; i < a.num_tets(); ++i)
    if (a.tet(i).v != b.tet(i).v || a.tet(i).domain != b.tet(i).domain) return false;
  return true;
}

TEST(VolumeImproveSplit, FrozenPointsAreExactlyThoseOfSeveralParts) {
  const Mesh m = hostile_lattice();
  const VolumeData d = volume_data(m);
  std::vector<int> label(size_t(d.num_slots()));
  for (Index t = 0; t < d.num_slots(); ++t) {
    double cx = 0;
    for (Index p : d.t(t)) cx += 0.25 * d.p(p)[0];
    label[size_t(t)] = cx < 0.5 ? 0 : 1;
  }
  const std::vector<char> frozen = frozen_points(d, label);
  long long n_frozen = 0;
  for (Index p = 0; p < d.num_points(); ++p) {
    bool in0 = false, in1 = false;
    for (Index t : d.star[size_t(p)]) (label[size_t(t)] == 0 ? in0 : in1) = true;
    EXPECT_EQ(bool(frozen[size_t(p)]), in0 && in1) << "point " << p;
    n_frozen += frozen[size_t(p)];
  }
  EXPECT_GT(n_frozen, (kN + 1) * (kN + 1) / 2);  // the cut plane's points at least

  // Each part: its frozen points fixed, every face of three frozen points
  // protected (the part's outer faces among them), and merging the parts
  // untouched gives the same tets back.
  std::vector<VolumePart> parts;
  for (int r = 0; r < 2; ++r) {
    parts.push_back(extract_part(d, label, r, frozen));
    const VolumePart& pt = parts.back();
    for (Index i = 0; i < pt.d.num_points(); ++i)
      if (frozen[size_t(pt.global[size_t(i)])]) { EXPECT_TRUE(pt.d.fixed[size_t(i)]); }
    for (Index t = 0; t < pt.d.num_slots(); ++t) {
      const TetV& v = pt.d.t(t);
      for (int k = 0; k < 4; ++k) {
        const Index a = v[size_t((k + 1) % 4)], b = v[size_t((k + 2) % 4)], c = v[size_t((k + 3) % 4)];
        if (frozen[size_t(pt.global[size_t(a)])] && frozen[size_t(pt.global[size_t(b)])] &&
            frozen[size_t(pt.global[size_t(c)])]) {
          EXPECT_TRUE(pt.d.is_protected(a, b, c));
        }
      }
    }
  }
  EXPECT_EQ(parts[0].d.num_tets() + parts[1].d.num_tets(), d.num_tets());
  const VolumeData back = merge_parts(d, label, parts);
  ASSERT_EQ(back.num_tets(), d.num_tets());
  std::vector<TetV> x, y;
  for (Index t = 0; t < d.num_slots(); ++t) x.push_back(d.t(t));
  for (Index t = 0; t < back.num_slots(); ++t) y.push_back(back.t(t));
  std::sort(x.begin(), x.end());
  std::sort(y.begin(), y.end());
  EXPECT_EQ(x, y);
  EXPECT_EQ(back.xyz, d.xyz);
  // Every star holds its point's slots in increasing order (what add_tet
  // makes), and the merge on several threads gives the same data.
  for (Index p = 0; p < back.num_points(); ++p) {
    std::vector<Index> want;
    for (Index t = 0; t < back.num_slots(); ++t)
      for (Index q : back.t(t))
        if (q == p) want.push_back(t);
    EXPECT_EQ(back.star[size_t(p)], want) << "point " << p;
  }
  for (int threads : {2, 3, 7}) {
    const VolumeData m = merge_parts(d, label, parts, threads);
    EXPECT_EQ(m.tet, back.tet) << threads;
    EXPECT_EQ(m.domain, back.domain) << threads;
    EXPECT_EQ(m.alive, back.alive) << threads;
    EXPECT_EQ(m.star, back.star) << threads;
    EXPECT_EQ(m.xyz, back.xyz) << threads;
    EXPECT_EQ(m.fixed, back.fixed) << threads;
  }
}

// The merge of a seam (most tets in no part, one part) over several blocks
// of slots on several threads: the tets of no part in slot order, then the
// part's, and the same data for any thread count.
TEST(VolumeImproveSplit, SeamMergeOverBlocksIsTheSameForAnyThreadCount) {
  const VolumeData d = volume_data(samples::grid_cube(25, 0.1));
  ASSERT_GT(d.num_slots(), 2 * 32768);  // three blocks of the merge
  std::vector<int> label(size_t(d.num_slots()), -1);
  for (Index t = 0; t < d.num_slots(); ++t) {
    double x = 0;
    for (Index p : d.t(t)) x += d.p(p)[0] / 4;
    if (x > 0.45 && x < 0.55) label[size_t(t)] = 0;
  }
  std::vector<VolumePart> parts(1);
  parts[0] = extract_part(d, label, 0, frozen_points(d, label));
  ASSERT_GT(parts[0].d.num_tets(), 1000);
  const VolumeData one = merge_parts(d, label, parts, 1);
  ASSERT_EQ(one.num_tets(), d.num_tets());
  size_t at = 0;
  for (Index t = 0; t < d.num_slots(); ++t)
    if (label[size_t(t)] < 0) { EXPECT_EQ(one.t(Index(at++)), d.t(t)); }
  for (Index t = 0; t < parts[0].d.num_slots(); ++t) {
    const TetV& v = parts[0].d.t(t);
    const TetV g{parts[0].global[size_t(v[0])], parts[0].global[size_t(v[1])], parts[0].global[size_t(v[2])],
                 parts[0].global[size_t(v[3])]};
    EXPECT_EQ(one.t(Index(at++)), g);
  }
  for (int threads : {2, 3, 8}) {
    const VolumeData m = merge_parts(d, label, parts, threads);
    EXPECT_EQ(m.tet, one.tet) << threads;
    EXPECT_EQ(m.domain, one.domain) << threads;
    EXPECT_EQ(m.alive, one.alive) << threads;
    EXPECT_EQ(m.star, one.star) << threads;
    EXPECT_EQ(m.xyz, one.xyz) << threads;
  }
}

// The arrays of a mesh with their stars built side by side, and the frozen
// points over blocks of points: what one thread makes.
TEST(VolumeImproveSplit, DataAndFrozenPointsAreTheSameForAnyThreadCount) {
  const Mesh m = samples::grid_cube(25, 0.1);
  const VolumeData one = volume_data(m);
  std::vector<int> label(size_t(one.num_slots()));
  for (Index t = 0; t < one.num_slots(); ++t) label[size_t(t)] = int(t % 7 == 0);
  const std::vector<char> frozen = frozen_points(one, label);
  ASSERT_GT(std::count(frozen.begin(), frozen.end(), 1), 1000);
  for (int threads : {2, 3, 8}) {
    const VolumeData d = volume_data(m, threads);
    EXPECT_EQ(d.xyz, one.xyz) << threads;
    EXPECT_EQ(d.tet, one.tet) << threads;
    EXPECT_EQ(d.domain, one.domain) << threads;
    EXPECT_EQ(d.alive, one.alive) << threads;
    EXPECT_EQ(d.fixed, one.fixed) << threads;
    EXPECT_EQ(d.star, one.star) << threads;
    EXPECT_EQ(d.protected_faces, one.protected_faces) << threads;
    EXPECT_TRUE(d.free_slots.empty());
    EXPECT_EQ(frozen_points(one, label, threads), frozen) << threads;
  }
}

// The slabs along the longest axis: equal counts, in order along it, dead
// slots in none, and the same labels for any thread count on a mesh of
// several blocks (32,768 slots or points each) of the key and box loops.
TEST(VolumeImproveSplit, SlabLabelsAreTheSameForAnyThreadCount) {
  VolumeData d = volume_data(samples::grid_cube(25, 0.1));
  for (Index p = 0; p < d.num_points(); ++p) d.p(p)[1] *= 2;  // y the longest axis
  ASSERT_GT(d.num_slots(), 2 * 32768);
  for (Index t = 0; t < d.num_slots(); t += 101) d.remove_tet(t);
  for (int k : {2, 3}) {
    const std::vector<int> one = slab_labels(d, k, 1);
    std::vector<long long> count(size_t(k), 0);
    std::vector<double> lo(size_t(k), 1e300), hi(size_t(k), -1e300);
    for (Index t = 0; t < d.num_slots(); ++t) {
      const int l = one[size_t(t)];
      ASSERT_EQ(l < 0, !d.alive[size_t(t)]) << t;
      if (l < 0) continue;
      ++count[size_t(l)];
      double y = 0;
      for (Index p : d.t(t)) y += d.p(p)[1];
      lo[size_t(l)] = std::min(lo[size_t(l)], y), hi[size_t(l)] = std::max(hi[size_t(l)], y);
    }
    for (int j = 0; j < k; ++j) EXPECT_LE(std::abs(count[size_t(j)] - d.num_tets() / k), 1) << k << " " << j;
    for (int j = 0; j + 1 < k; ++j) EXPECT_LE(hi[size_t(j)], lo[size_t(j) + 1]) << k << " " << j;
    for (int threads : {2, 3, 8}) EXPECT_EQ(slab_labels(d, k, threads), one) << k << " " << threads;
  }
}

// The slabs' merge before the seam is built without stars (nothing reads
// them); its seam's frozen points come from a scan of the tets: the same
// as from the stars, dead slots skipped, and the merge's other arrays are
// those of the merge with stars.
TEST(VolumeImproveSplit, MergeWithoutStarsAndFrozenPointsByTets) {
  VolumeData d = volume_data(samples::grid_cube(12, 0.1));
  std::vector<int> label(size_t(d.num_slots()));
  for (Index t = 0; t < d.num_slots(); ++t) {
    double x = 0;
    for (Index p : d.t(t)) x += d.p(p)[0] / 4;
    label[size_t(t)] = x < 0.5 ? 0 : 1;
  }
  for (Index t = 0; t < d.num_slots(); t += 97) d.remove_tet(t);  // dead slots, out of the stars
  std::vector<int> mixed(size_t(d.num_slots()));
  for (Index t = 0; t < d.num_slots(); ++t) mixed[size_t(t)] = int(t / 200 % 3) - 1;  // -1 among the labels
  for (const std::vector<int>* l : {&label, &mixed}) {
    const std::vector<char> want = frozen_points(d, *l);
    EXPECT_GT(std::count(want.begin(), want.end(), 1), 100);
    EXPECT_LT(std::count(want.begin(), want.end(), 1), d.num_points());
    EXPECT_EQ(frozen_points_by_tets(d, *l), want);
  }
  const std::vector<char> frozen = frozen_points(d, label);
  std::vector<VolumePart> parts;
  for (int r = 0; r < 2; ++r) parts.push_back(extract_part(d, label, r, frozen));
  const VolumeData with = merge_parts(d, label, parts, 2);
  const VolumeData without = merge_parts(d, label, parts, 2, false);
  EXPECT_EQ(without.tet, with.tet);
  EXPECT_EQ(without.domain, with.domain);
  EXPECT_EQ(without.alive, with.alive);
  EXPECT_EQ(without.xyz, with.xyz);
  EXPECT_EQ(without.fixed, with.fixed);
  EXPECT_EQ(without.protected_faces, with.protected_faces);
  EXPECT_TRUE(std::all_of(without.star.begin(), without.star.end(), [](const auto& s) { return s.empty(); }));
  // A seam taken from either is the same part.
  std::vector<int> zone(size_t(with.num_slots()), -1);
  for (Index t = 0; t < with.num_slots(); ++t)
    for (Index p : with.t(t))
      if (std::abs(with.p(p)[0] - 0.5) < 0.1) zone[size_t(t)] = 0;
  const VolumePart a = extract_part(with, zone, 0, frozen_points(with, zone));
  const VolumePart b = extract_part(without, zone, 0, frozen_points_by_tets(without, zone));
  ASSERT_GT(a.d.num_tets(), 100);
  EXPECT_EQ(b.global, a.global);
  EXPECT_EQ(b.d.tet, a.d.tet);
  EXPECT_EQ(b.d.fixed, a.d.fixed);
  EXPECT_EQ(b.d.star, a.d.star);
  EXPECT_EQ(b.d.protected_faces, a.d.protected_faces);
}

// The seam's scans over blocks of tets side by side (issue 18: they were
// serial work over the whole mesh on the caller's thread): the frozen points
// from the tets, dead slots skipped, for any label set and thread count,
// the part's extraction, and the merge into another mesh's arrays (their
// room reused, their contents not seen).
TEST(VolumeImproveSplit, SeamScansOnThreadsAndMergeIntoUsedArrays) {
  VolumeData d = volume_data(samples::grid_cube(25, 0.1));
  ASSERT_GT(d.num_slots(), 2 * 32768);  // three blocks of the scans
  for (Index t = 0; t < d.num_slots(); t += 89) d.remove_tet(t);
  std::vector<int> zone(size_t(d.num_slots()), -1), mixed(size_t(d.num_slots()));
  for (Index t = 0; t < d.num_slots(); ++t) {
    double x = 0;
    for (Index p : d.t(t)) x += d.p(p)[0] / 4;
    if (x > 0.4 && x < 0.6) zone[size_t(t)] = 0;
    mixed[size_t(t)] = int(t / 300 % 4) - 1;
  }
  for (const std::vector<int>* l : {&zone, &mixed}) {
    const std::vector<char> want = frozen_points(d, *l);
    ASSERT_GT(std::count(want.begin(), want.end(), 1), 100);
    ASSERT_LT(std::count(want.begin(), want.end(), 1), d.num_points());
    for (int threads : {1, 2, 3, 8}) EXPECT_EQ(frozen_points_by_tets(d, *l, threads), want) << threads;
  }
  const std::vector<char> frozen = frozen_points(d, zone);
  const VolumePart one = extract_part(d, zone, 0, frozen, 1);
  ASSERT_GT(one.d.num_tets(), 5000);
  for (int threads : {2, 3, 8}) {
    const VolumePart p = extract_part(d, zone, 0, frozen, threads);
    EXPECT_EQ(p.global, one.global) << threads;
    EXPECT_EQ(p.d.xyz, one.d.xyz) << threads;
    EXPECT_EQ(p.d.tet, one.d.tet) << threads;
    EXPECT_EQ(p.d.domain, one.d.domain) << threads;
    EXPECT_EQ(p.d.fixed, one.d.fixed) << threads;
    EXPECT_EQ(p.d.star, one.d.star) << threads;
    EXPECT_EQ(p.d.protected_faces, one.d.protected_faces) << threads;
  }
  // The part's tets are those of the zone, in slot order.
  std::vector<TetV> want;
  for (Index t = 0; t < d.num_slots(); ++t)
    if (d.alive[size_t(t)] && zone[size_t(t)] == 0) want.push_back(d.t(t));
  ASSERT_EQ(size_t(one.d.num_slots()), want.size());
  for (Index t = 0; t < one.d.num_slots(); ++t) {
    const TetV& v = one.d.t(t);
    const TetV g{one.global[size_t(v[0])], one.global[size_t(v[1])], one.global[size_t(v[2])],
                 one.global[size_t(v[3])]};
    EXPECT_EQ(g, want[size_t(t)]);
  }
  std::vector<VolumePart> seam{one};
  Index moved = 0;  // a free point of the part, moved: it goes back too
  while (moved < one.d.num_points() && one.d.fixed[size_t(moved)]) ++moved;
  ASSERT_LT(moved, one.d.num_points());
  seam[0].d.p(moved)[0] += 1e-3 * kH;
  const VolumeData ref = merge_parts(d, zone, seam, 1);
  // Arrays of a larger and of a smaller mesh as the room to merge into.
  for (int n : {30, 8}) {
    for (int threads : {1, 2, 3}) {
      const VolumeData other = volume_data(samples::grid_cube(n, 0.1));
      VolumeData out;
      out.xyz = other.xyz, out.tet = other.tet, out.domain = other.domain;
      out.alive = other.alive, out.fixed = other.fixed, out.star = other.star;
      merge_parts_into(out, d, zone, seam, threads);
      EXPECT_EQ(out.xyz, ref.xyz) << n << " " << threads;
      EXPECT_EQ(out.tet, ref.tet) << n << " " << threads;
      EXPECT_EQ(out.domain, ref.domain) << n << " " << threads;
      EXPECT_EQ(out.alive, ref.alive) << n << " " << threads;
      EXPECT_EQ(out.fixed, ref.fixed) << n << " " << threads;
      EXPECT_EQ(out.star, ref.star) << n << " " << threads;
      EXPECT_EQ(out.protected_faces, ref.protected_faces) << n << " " << threads;
    }
  }
  EXPECT_EQ(ref.p(one.global[size_t(moved)])[0], seam[0].d.p(moved)[0]);
  EXPECT_NE(ref.p(one.global[size_t(moved)])[0], d.p(one.global[size_t(moved)])[0]);
}

// On a small hostile lattice the worst tet of any greedy pass depends on
// the order of its steps (over seeds, the unsplit pass ends between 26.5
// and 28.1 degrees, the split one between 20 and 28): the parts' quality
// against the unsplit pass is asserted on real meshes, in
// tests/app/improve_regions_test.cpp; here that the split pass improves.
TEST(VolumeImproveSplit, KeepsTheMeshValidAndImprovesIt) {
  const Mesh base = hostile_lattice();
  ASSERT_TRUE(check::check_volume_mesh(base).ok);
  Mesh whole = base;
  const VolumeImproveStats sw = improve_volume(whole, kSize);
  for (int regions : {2, 3, 5}) {
    Mesh m = base;
    VolumeImproveOptions o;
    o.regions = regions;
    const VolumeImproveStats st = improve_volume(m, kSize, o);
    const check::Report r = check::check_volume_mesh(m);
    EXPECT_TRUE(r.ok) << regions << " regions: " << r.to_string();
    // The surface is where it was, bit for bit, and the volume is kept.
    ASSERT_EQ(m.num_triangles(), base.num_triangles());
    for (Index i = 0; i < base.num_triangles(); ++i)
      for (Index p : base.triangle(i).v) EXPECT_EQ(m.point(p), base.point(p));
    EXPECT_NEAR(test::domain_volumes(m)[1], test::domain_volumes(base)[1], 1e-12);
    // A different mesh from the whole pass (the parts did the work), much
    // better than before, and of the whole pass's mean quality.
    EXPECT_FALSE(same_mesh(m, whole)) << regions;
    EXPECT_GT(st.min_dihedral_after, st.min_dihedral_before + 10) << regions;
    EXPECT_GT(st.radius_ratio_mean_after, sw.radius_ratio_mean_after - 0.005) << regions;
    EXPECT_EQ(st.pct_below_20_after, 0.0) << regions;
    EXPECT_LT(st.functional_after, st.functional_before) << regions;
  }
}

TEST(VolumeImproveSplit, TheSameMeshForAnyThreadCount) {
  const Mesh base = hostile_lattice(11);
  for (int regions : {2, 4}) {
    Mesh ref = base;
    VolumeImproveOptions o;
    o.regions = regions;
    o.threads = 1;
    const VolumeImproveStats sr = improve_volume(ref, kSize, o);
    for (int threads : {2, 3, 8}) {
      Mesh m = base;
      o.threads = threads;
      const VolumeImproveStats st = improve_volume(m, kSize, o);
      EXPECT_TRUE(same_mesh(m, ref)) << regions << " regions, " << threads << " threads";
      // The figures before (on another thread beside the seam with more
      // than one thread) and the counts are those of one thread.
      EXPECT_EQ(st.min_dihedral_before, sr.min_dihedral_before) << threads;
      EXPECT_EQ(st.max_dihedral_before, sr.max_dihedral_before) << threads;
      EXPECT_EQ(st.radius_ratio_mean_before, sr.radius_ratio_mean_before) << threads;
      EXPECT_EQ(st.radius_ratio_min_before, sr.radius_ratio_min_before) << threads;
      EXPECT_EQ(st.pct_below_20_before, sr.pct_below_20_before) << threads;
      EXPECT_EQ(st.moves, sr.moves) << threads;
      EXPECT_EQ(st.swaps23 + st.swaps32 + st.edge_removals, sr.swaps23 + sr.swaps32 + sr.edge_removals) << threads;
      EXPECT_EQ(st.splits, sr.splits) << threads;
    }
    EXPECT_GT(sr.min_dihedral_before, 0);
  }
}

// The progress callback is the caller's (a library caller's display and
// cancel, app/run_control.h): called on the calling thread only, it does
// not change the mesh, and when it throws the run stops with that
// exception, every worker joined and the mesh as it was.
TEST(VolumeImproveSplit, ProgressOnTheCallingThreadAndAThrowStopsCleanly) {
  const Mesh base = hostile_lattice(5);
  VolumeImproveOptions o;
  o.regions = 4;
  o.threads = 3;
  Mesh ref = base;
  improve_volume(ref, kSize, o);
  const std::thread::id caller = std::this_thread::get_id();
  int calls = 0, elsewhere = 0, last = 0;
  o.progress = [&](int sweeps) {
    ++calls;
    if (std::this_thread::get_id() != caller) ++elsewhere;
    last = sweeps;
  };
  Mesh m = base;
  improve_volume(m, kSize, o);
  EXPECT_GT(calls, 0);
  EXPECT_EQ(elsewhere, 0);
  EXPECT_GT(last, 0);
  EXPECT_TRUE(same_mesh(m, ref));

  struct Stop {};
  // The first call, and one in the middle (the seam's passes alone make
  // more than 3 calls on the calling thread).
  for (int after : {1, 3}) {
    int n = 0;
    o.progress = [&](int) {
      if (++n >= after) throw Stop{};
    };
    Mesh c = base;
    EXPECT_THROW(improve_volume(c, kSize, o), Stop) << after;
    EXPECT_TRUE(same_mesh(c, base)) << after;  // nothing written back
  }
}

TEST(VolumeImproveSplit, TwoDomainsAndMoreRegionsThanTets) {
  Mesh m = test::with_flat_tets(
      test::perturbed(test::kuhn_lattice(4, [](const Vec3& g) { return g[0] < 0.5 ? 1 : 2; }), 0.3 / 4), 10, 0.9);
  const auto before = test::domain_volumes(m);
  VolumeImproveOptions o;
  o.regions = 1000;  // most parts empty
  o.threads = 2;
  improve_volume(m, kSize, o);
  EXPECT_TRUE(check::check_volume_mesh(m).ok);
  const auto after = test::domain_volumes(m);
  ASSERT_EQ(after.size(), before.size());
  for (size_t k = 1; k < after.size(); ++k) EXPECT_NEAR(after[k], before[k], 1e-12) << k;
  for (const Tet& t : m.tets()) {
    double cx = 0;
    for (Index p : t.v) cx += 0.25 * m.point(p)[0];
    EXPECT_EQ(t.domain, cx < 0.5 ? 1 : 2);
  }
}

}  // namespace
}  // namespace mg::improve
