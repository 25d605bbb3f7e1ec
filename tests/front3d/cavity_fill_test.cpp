// The grown star (cavity_fill.h, grow_star_fill) against a plain reference
// written here: every apex of every tier grown in full (a std::map as the
// cavity, scanned every round, the tet behind a face found by a walk), the
// answer the first tier with a fill, in it the fewest removed tets, then the
// best worst tet, the first apex on ties. The library stops growths early
// (budgets from the best so far, the tets behind a round's bad faces, the
// lowest floor first as a bound) and must give the same fill: the same
// apex, the same removed tets in the same order, the same faces, while
// growing less (its counters).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <set>
#include <vector>

#include "front3d/cavity_fill.h"
#include "front3d/volume_mesher.h"
#include "geom/predicates.h"
#include "mesh/element_quality.h"
#include "surfaces.h"

namespace mg::front3d {
namespace {

constexpr int kIn[4][3] = {{0, 1, 2}, {0, 2, 3}, {0, 3, 1}, {1, 3, 2}};  // inward faces

std::array<Index, 3> sorted(std::array<Index, 3> f) {
  std::sort(f.begin(), f.end());
  return f;
}

// The meshed tets a cavity may absorb: all tets but the hole's.
struct Kept {
  const Mesh* m;
  std::vector<std::array<Index, 4>> tets;
  std::vector<char> alive;
  std::vector<std::vector<int>> at;  // per point, its alive tets
  void tets_with(Index a, Index b, Index c, std::vector<int>& out) const {
    for (int t : at[static_cast<size_t>(a)]) {
      const auto& v = tets[static_cast<size_t>(t)];
      if (std::count(v.begin(), v.end(), b) && std::count(v.begin(), v.end(), c)) out.push_back(t);
    }
  }
};

struct RefFill {
  bool ok = false;
  int tier = -1;
  FillApex apex{};
  std::vector<int> removed;
  std::vector<std::array<Index, 3>> faces;
  double q = 0;
  long long growths = 0;
};

// One apex, one floor, grown in full (up to max_removed tets).
bool grow_ref(const Mesh& m, const Kept& k, const std::vector<std::array<Index, 3>>& comp, const FillApex& a,
              double floor, size_t max_removed, std::vector<int>& removed,
              std::vector<std::array<Index, 3>>& faces, double& worst, long long& growths) {
  const double kNaN = std::numeric_limits<double>::quiet_NaN(), kOff = 1e300;
  std::map<std::array<Index, 3>, std::pair<std::array<Index, 3>, double>> cav;
  for (const auto& f : comp) cav.emplace(sorted(f), std::make_pair(f, kNaN));
  std::set<int> gone;
  bool grew = false;
  for (;;) {
    std::vector<std::array<Index, 3>> bad;
    for (auto& [key, e] : cav) {
      if (!std::isnan(e.second)) continue;
      const auto& f = e.first;
      if (!a.is_new && (f[0] == a.v || f[1] == a.v || f[2] == a.v)) {
        e.second = kOff;
        continue;
      }
      const bool pos = pred::orient3d(m.point(f[0]).data(), m.point(f[1]).data(), m.point(f[2]).data(),
                                      a.x.data()) > 0;
      e.second = pos ? tet_radius_ratio(m.point(f[0]), m.point(f[1]), m.point(f[2]), a.x) : -1;
      if (!(e.second >= floor)) bad.push_back(f);
    }
    if (bad.empty()) {
      worst = 1e300;
      faces.clear();
      for (const auto& [key, e] : cav) {
        faces.push_back(e.first);
        if (e.second != kOff) worst = std::min(worst, e.second);
      }
      return worst < 1e300;
    }
    if (!grew) ++growths, grew = true;
    for (const auto& f : bad) {
      if (!cav.count(sorted(f))) continue;
      std::vector<int> with;
      k.tets_with(f[0], f[1], f[2], with);
      int behind = -1;
      for (int t : with) {
        if (gone.count(t)) continue;
        Index d = -1;
        for (Index w : k.tets[static_cast<size_t>(t)])
          if (w != f[0] && w != f[1] && w != f[2]) d = w;
        if (pred::orient3d(m.point(f[0]).data(), m.point(f[1]).data(), m.point(f[2]).data(),
                           m.point(d).data()) < 0)
          behind = t;
      }
      if (behind < 0 || removed.size() >= max_removed) return false;
      gone.insert(behind);
      removed.push_back(behind);
      const auto& v = k.tets[static_cast<size_t>(behind)];
      for (const auto& tf : kIn) {
        const std::array<Index, 3> g = {v[tf[0]], v[tf[1]], v[tf[2]]};
        auto it = cav.find(sorted(g));
        if (it != cav.end()) cav.erase(it);
        else cav.emplace(sorted(g), std::make_pair(g, kNaN));
      }
    }
  }
}

RefFill reference(const Mesh& m, const Kept& k, const std::vector<std::array<Index, 3>>& comp,
                  const std::vector<Vec3>& extra, const std::vector<double>& tiers, size_t max_removed) {
  RefFill out;
  const std::vector<FillApex> apexes = fill_apexes(m, comp, extra);
  for (size_t t = 0; t < tiers.size(); ++t) {
    RefFill best;
    for (const FillApex& a : apexes) {
      std::vector<int> removed;
      std::vector<std::array<Index, 3>> faces;
      double worst = 0;
      if (!grow_ref(m, k, comp, a, tiers[t], max_removed, removed, faces, worst, out.growths)) continue;
      if (best.ok && (removed.size() > best.removed.size() ||
                      (removed.size() == best.removed.size() && worst <= best.q)))
        continue;
      best.ok = true;
      best.apex = a;
      best.removed = removed;
      best.faces = faces;
      best.q = worst;
    }
    if (best.ok) {
      best.tier = static_cast<int>(t);
      best.growths = out.growths;
      return best;
    }
  }
  return out;
}

TEST(CavityFill, GrownStarIsTheFullSearchsAnswerWithLessGrowth) {
  // A meshed ball; holes of 2-40 face-connected tets carved out of it at
  // random (seeded), some touching the surface, which no growth crosses.
  Mesh m = test::sphere_surface(2);
  const double h = test::mean_edge(m);
  const VolumeResult res = mesh_volumes(m, [h](const Vec3&) { return h; }, {});
  ASSERT_TRUE(res.ok) << res.error;
  std::vector<std::array<Index, 4>> tets;
  for (const Tet& t : m.tets()) tets.push_back(t.v);
  std::map<std::array<Index, 3>, std::vector<int>> by_face;
  for (size_t t = 0; t < tets.size(); ++t)
    for (const auto& tf : kIn) by_face[sorted({tets[t][tf[0]], tets[t][tf[1]], tets[t][tf[2]]})].push_back(int(t));

  std::uint64_t rng = 12345;
  auto next = [&](std::uint64_t n) {
    rng = rng * 6364136223846793005ull + 1442695040888963407ull;
    return (rng >> 33) % n;
  };
  const struct {
    std::vector<double> tiers;
    size_t budget;
  } groups[] = {{{0.25, 0.1, 0.02}, 64}, {{0.01, 1e-3}, 256}, {{0.3, 0.2}, 6}};
  int filled = 0, grown = 0, failed = 0, vertex_apex = 0;
  long long lib_growths = 0, ref_growths = 0, lib_tets = 0;
  for (int c = 0; c < 60; ++c) {
    // The hole: tets added one at a time across a face of one already in it.
    std::vector<int> hole{static_cast<int>(next(tets.size()))};
    std::set<int> in(hole.begin(), hole.end());
    const size_t want = 2 + next(39);
    for (int tries = 0; hole.size() < want && tries < 1000; ++tries) {
      const auto& v = tets[static_cast<size_t>(hole[next(hole.size())])];
      const auto& tf = kIn[next(4)];
      for (int u : by_face[sorted({v[tf[0]], v[tf[1]], v[tf[2]]})])
        if (in.insert(u).second) hole.push_back(u);
    }
    // Its boundary, each face oriented into the hole (the front's normals).
    std::vector<std::array<Index, 3>> comp;
    for (int t : hole)
      for (const auto& tf : kIn) {
        const std::array<Index, 3> f = {tets[size_t(t)][tf[0]], tets[size_t(t)][tf[1]], tets[size_t(t)][tf[2]]};
        int inside = 0;
        for (int u : by_face[sorted(f)]) inside += in.count(u) ? 1 : 0;
        if (inside == 1) comp.push_back(f);
      }
    Kept k{&m, tets, std::vector<char>(tets.size(), 1), std::vector<std::vector<int>>(size_t(m.num_points()))};
    for (int t : hole) k.alive[size_t(t)] = 0;
    for (size_t t = 0; t < tets.size(); ++t)
      if (k.alive[t])
        for (Index p : tets[t]) k.at[size_t(p)].push_back(int(t));
    GrowSource src;
    src.tets_with = [&](Index a, Index b, Index cc, std::vector<int>& out) { k.tets_with(a, b, cc, out); };
    src.tet = [&](int t) { return tets[size_t(t)]; };
    src.other_front_face = [](Index, Index, Index) { return false; };
    src.others_in_box = [](const double*, const double*, std::vector<std::array<Index, 3>>&) {};
    // The domain mesher's extra apexes: over the first face's centroid.
    std::vector<Vec3> extra;
    {
      const auto& f = comp[0];
      const Vec3 &a = m.point(f[0]), &b = m.point(f[1]), &d = m.point(f[2]);
      const Vec3 u{b[0] - a[0], b[1] - a[1], b[2] - a[2]}, w{d[0] - a[0], d[1] - a[1], d[2] - a[2]};
      Vec3 n{u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]};
      const double l = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
      for (double s : {0.4, 0.6, 0.8}) {
        Vec3 x;
        for (int i = 0; i < 3; ++i) x[i] = (a[i] + b[i] + d[i]) / 3 + s * h * n[i] / l;
        extra.push_back(x);
      }
    }
    for (const auto& g : groups) {
      const TieredFill lib = grow_star_fill(m, comp, extra, src, g.tiers, g.budget);
      const RefFill ref = reference(m, k, comp, extra, g.tiers, g.budget);
      lib_growths += lib.stats.growths;
      lib_tets += lib.stats.grown_tets;
      ref_growths += ref.growths;
      SCOPED_TRACE("hole " + std::to_string(c) + " of " + std::to_string(hole.size()) + " tets, budget " +
                   std::to_string(g.budget));
      ASSERT_EQ(lib.fill.ok, ref.ok);
      if (!ref.ok) {
        ++failed;
        EXPECT_EQ(lib.tier, -1);
        continue;
      }
      ++filled;
      grown += !ref.removed.empty();
      vertex_apex += !ref.apex.is_new;
      EXPECT_EQ(lib.tier, ref.tier);
      EXPECT_EQ(lib.fill.new_point, ref.apex.is_new);
      if (!ref.apex.is_new) {
        EXPECT_EQ(lib.fill.apex, ref.apex.v);
      }
      for (int i = 0; i < 3; ++i) EXPECT_EQ(lib.fill.x[i], ref.apex.x[i]);
      EXPECT_EQ(lib.fill.removed, ref.removed);
      EXPECT_EQ(lib.fill.faces, ref.faces);
      EXPECT_EQ(lib.fill.min_quality, ref.q);
      EXPECT_GT(lib.stats.apexes, 0);
    }
  }
  std::printf("  %d filled (%d after growing, %d from a vertex), %d not; growths %lld (reference %lld), "
              "%lld tets removed while growing\n",
              filled, grown, vertex_apex, failed, lib_growths, ref_growths, lib_tets);
  // Every path was taken: stars as they are, grown ones, and no fill.
  EXPECT_GT(filled - grown, 0);
  EXPECT_GT(grown, 5);
  EXPECT_GT(failed, 5);
  // The early stops: far fewer growths than the full search.
  EXPECT_LT(2 * lib_growths, ref_growths);
}

TEST(CavityFill, TetIdsOfAnySizeGiveTheSameFill) {
  // The sets of tets a growth keeps (removed, seen) are sized to what they
  // hold, not to the largest tet id: the same holes with every tet id i
  // shown as 2^30 + 1009 i (a mesh of a billion tets) give the same fills.
  Mesh m = test::sphere_surface(2);
  const double h = test::mean_edge(m);
  const VolumeResult res = mesh_volumes(m, [h](const Vec3&) { return h; }, {});
  ASSERT_TRUE(res.ok) << res.error;
  std::vector<std::array<Index, 4>> tets;
  for (const Tet& t : m.tets()) tets.push_back(t.v);
  std::map<std::array<Index, 3>, std::vector<int>> by_face;
  for (size_t t = 0; t < tets.size(); ++t)
    for (const auto& tf : kIn) by_face[sorted({tets[t][tf[0]], tets[t][tf[1]], tets[t][tf[2]]})].push_back(int(t));
  constexpr int kBase = 1 << 30, kStride = 1009;
  ASSERT_LT(static_cast<long long>(tets.size()) * kStride, (1ll << 31) - kBase);
  std::uint64_t rng = 777;
  auto next = [&](std::uint64_t n) {
    rng = rng * 6364136223846793005ull + 1442695040888963407ull;
    return (rng >> 33) % n;
  };
  int grown = 0;
  for (int c = 0; c < 30; ++c) {
    std::vector<int> hole{static_cast<int>(next(tets.size()))};
    std::set<int> in(hole.begin(), hole.end());
    const size_t want = 2 + next(30);
    for (int tries = 0; hole.size() < want && tries < 1000; ++tries) {
      const auto& v = tets[static_cast<size_t>(hole[next(hole.size())])];
      const auto& tf = kIn[next(4)];
      for (int u : by_face[sorted({v[tf[0]], v[tf[1]], v[tf[2]]})])
        if (in.insert(u).second) hole.push_back(u);
    }
    std::vector<std::array<Index, 3>> comp;
    for (int t : hole)
      for (const auto& tf : kIn) {
        const std::array<Index, 3> f = {tets[size_t(t)][tf[0]], tets[size_t(t)][tf[1]], tets[size_t(t)][tf[2]]};
        int inside = 0;
        for (int u : by_face[sorted(f)]) inside += in.count(u) ? 1 : 0;
        if (inside == 1) comp.push_back(f);
      }
    Kept k{&m, tets, std::vector<char>(tets.size(), 1), std::vector<std::vector<int>>(size_t(m.num_points()))};
    for (int t : hole) k.alive[size_t(t)] = 0;
    for (size_t t = 0; t < tets.size(); ++t)
      if (k.alive[t])
        for (Index p : tets[t]) k.at[size_t(p)].push_back(int(t));
    GrowSource dense, sparse;
    dense.tets_with = [&](Index a, Index b, Index cc, std::vector<int>& out) { k.tets_with(a, b, cc, out); };
    dense.tet = [&](int t) { return tets[size_t(t)]; };
    dense.other_front_face = [](Index, Index, Index) { return false; };
    dense.others_in_box = [](const double*, const double*, std::vector<std::array<Index, 3>>&) {};
    sparse = dense;
    sparse.tets_with = [&](Index a, Index b, Index cc, std::vector<int>& out) {
      const size_t from = out.size();
      k.tets_with(a, b, cc, out);
      for (size_t i = from; i < out.size(); ++i) out[i] = kBase + kStride * out[i];
    };
    sparse.tet = [&](int t) { return tets[size_t((t - kBase) / kStride)]; };
    const TieredFill a = grow_star_fill(m, comp, {}, dense, {0.25, 0.1, 0.02}, 64);
    const TieredFill b = grow_star_fill(m, comp, {}, sparse, {0.25, 0.1, 0.02}, 64);
    SCOPED_TRACE("hole " + std::to_string(c));
    ASSERT_EQ(a.fill.ok, b.fill.ok);
    EXPECT_EQ(a.tier, b.tier);
    EXPECT_EQ(a.stats.growths, b.stats.growths);
    EXPECT_EQ(a.stats.grown_tets, b.stats.grown_tets);
    if (!a.fill.ok) continue;
    std::vector<int> mapped;
    for (int t : a.fill.removed) mapped.push_back(kBase + kStride * t);
    EXPECT_EQ(b.fill.removed, mapped);
    EXPECT_EQ(b.fill.faces, a.fill.faces);
    EXPECT_EQ(b.fill.apex, a.fill.apex);
    EXPECT_EQ(b.fill.min_quality, a.fill.min_quality);
    grown += !a.fill.removed.empty();
  }
  EXPECT_GT(grown, 3);  // the sets were used: fills that removed tets
}

}  // namespace
}  // namespace mg::front3d
