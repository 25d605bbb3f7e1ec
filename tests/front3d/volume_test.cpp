// End-to-end tests of the tetrahedral front on surfaces built in
// surfaces.h: validity (check_volume_mesh: orientation, conformity, boundary
// = surface, volume balance 1e-9), exact positivity of every tet, tets per
// domain, and quality figures before any improvement.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "check/mesh_check.h"
#include "check/quality.h"
#include "front3d/volume_mesher.h"
#include "geom/predicates.h"
#include "mesh/element_quality.h"
#include "rules/tetrahedra_rules.h"
#include "surfaces.h"

namespace mg::front3d {
namespace {

struct Outcome {
  VolumeResult res;
  check::TetQuality q;
};

Outcome mesh_and_check(Mesh& m, double h, const VolumeOptions& opt = {}) {
  const Index ntri = m.num_triangles();
  std::vector<Triangle> before = m.triangles();
  Outcome o;
  o.res = mesh_volumes(m, [h](const Vec3&) { return h; }, opt);
  EXPECT_TRUE(o.res.ok) << o.res.error;
  {
    const auto& s = o.res.stats;
    std::printf("  steps %lld applied %lld raises %lld repairs %lld removed %lld matches %lld "
                "zone_rej %lld real_rej %lld qual_rej %lld max_env %lld fallbacks %lld\n",
                s.steps, s.applied, s.class_raises, s.repairs, s.removed_tets, s.step.matches,
                s.step.zone_rejects, s.step.real_rejects, s.step.quality_rejects,
                s.step.max_env_points, s.step.fallbacks);
  }
  {
    // The per-class counters add up to the totals.
    const auto& s = o.res.stats;
    long long steps = 0, applied = 0;
    for (int c = 0; c < kCountedClasses; ++c) steps += s.steps_in_class[c], applied += s.applied_in_class[c];
    EXPECT_EQ(steps, s.steps);
    EXPECT_EQ(applied, s.applied);
    EXPECT_LE(s.step.blocked_retries, s.steps - s.steps_in_class[0]);
  }
  if (!o.res.ok) return o;
  // The surface is untouched.
  EXPECT_EQ(m.num_triangles(), ntri);
  for (Index i = 0; i < ntri; ++i) EXPECT_EQ(m.triangle(i).v, before[i].v);
  // Every tet positive by the exact predicate.
  for (const Tet& t : m.tets())
    EXPECT_GT(pred::orient3d(m.point(t.v[0]).data(), m.point(t.v[1]).data(),
                             m.point(t.v[2]).data(), m.point(t.v[3]).data()),
              0);
  const check::Report rep = check::check_volume_mesh(m);
  EXPECT_TRUE(rep.ok) << rep.to_string();
  // Volume per domain against the enclosed volume.
  for (size_t i = 0; i < o.res.domains.size(); ++i) {
    const int k = o.res.domains[i];
    double vol = 0;
    long long n = 0;
    for (const Tet& t : m.tets())
      if (t.domain == k)
        vol += tet_volume(m.point(t.v[0]), m.point(t.v[1]), m.point(t.v[2]), m.point(t.v[3])), ++n;
    const double want = test::enclosed_volume(m, k);
    EXPECT_NEAR(vol, want, 1e-9 * std::abs(want)) << "domain " << k;
    EXPECT_EQ(n, o.res.tets_per_domain[i]);
    EXPECT_GT(n, 0);
  }
  o.q = check::tet_mesh_quality(m);
  const auto& s = o.res.stats;
  std::printf("  tets %lld points %lld  min dihedral %.1f  mean radius ratio %.3f  "
              "below 20deg %.1f%%  classes<=%d raises %lld repairs %lld\n",
              o.q.tets, s.points, o.q.min_dihedral, o.q.radius_ratio_mean,
              o.q.pct_min_dihedral_below_20, s.highest_class, s.class_raises, s.repairs);
  return o;
}

TEST(Volume, CubeGrid) {
  Mesh m = test::cube_surface(4);
  auto o = mesh_and_check(m, 0.25);
  ASSERT_TRUE(o.res.ok);
  EXPECT_EQ(o.res.domains, std::vector<int>{1});
  EXPECT_GT(o.q.min_dihedral, 3.0);
  EXPECT_GT(o.q.radius_ratio_mean, 0.6);
}

TEST(Volume, Sphere) {
  Mesh m = test::sphere_surface(2);  // 320 triangles
  auto o = mesh_and_check(m, test::mean_edge(m));
  ASSERT_TRUE(o.res.ok);
  EXPECT_GT(o.q.min_dihedral, 3.0);
  EXPECT_GT(o.q.radius_ratio_mean, 0.6);
}

// An interior face splits the cube into two domains: the interface
// triangles are in both fronts, with opposite orientations.
TEST(Volume, TwoDomainCube) {
  Mesh m = test::voxel_surface({4, 4, 4}, {0.25, 0.25, 0.25},
                               [](int i, int, int) { return i < 2 ? 1 : 2; });
  auto o = mesh_and_check(m, 0.25);
  ASSERT_TRUE(o.res.ok);
  EXPECT_EQ(o.res.domains, (std::vector<int>{1, 2}));
}

TEST(Volume, ThinSlab) {
  Mesh m = test::voxel_surface({6, 6, 1}, {0.25, 0.25, 0.25}, [](int, int, int) { return 1; });
  auto o = mesh_and_check(m, 0.25);
  ASSERT_TRUE(o.res.ok);
}

TEST(Volume, LBlock) {
  Mesh m = test::voxel_surface({4, 4, 2}, {0.25, 0.25, 0.25},
                               [](int i, int j, int) { return (i < 2 || j < 2) ? 1 : 0; });
  auto o = mesh_and_check(m, 0.25);
  ASSERT_TRUE(o.res.ok);
}

}  // namespace
}  // namespace mg::front3d

namespace mg::front3d {
namespace {

// The interpreter and the generated matchers deliver the same matches in the
// same order, so the meshes are identical.
TEST(Volume, InterpreterGivesTheSameMesh) {
  Mesh a = test::voxel_surface({3, 3, 2}, {0.25, 0.25, 0.25}, [](int, int, int) { return 1; });
  Mesh b = a;
  VolumeOptions opt;
  const auto ra = mesh_volumes(a, [](const Vec3&) { return 0.25; }, opt);
  opt.interpret = true;
  const auto rb = mesh_volumes(b, [](const Vec3&) { return 0.25; }, opt);
  ASSERT_TRUE(ra.ok) << ra.error;
  ASSERT_TRUE(rb.ok) << rb.error;
  ASSERT_EQ(a.num_tets(), b.num_tets());
  for (Index i = 0; i < a.num_tets(); ++i) EXPECT_EQ(a.tet(i).v, b.tet(i).v);
  EXPECT_EQ(a.points(), b.points());
  EXPECT_TRUE(check::check_volume_mesh(b).ok);
}

}  // namespace
}  // namespace mg::front3d

namespace mg::front3d {
namespace {

// The environment region (StepOptions::margin around the rules' extents in
// reference position, cut below fallback_class to what the rules reach in
// the step's class) leaves out front faces no candidate inside it can
// meet: with a margin so large that only the box around the centroid
// limits the environment, and no class cut, the meshes are the same, and
// the default gathers fewer faces (the class cut alone too).
TEST(Volume, EnvironmentRegionKeepsTheMesh) {
  for (int surface = 0; surface < 2; ++surface) {
    Mesh a = surface == 0 ? test::cube_surface(8) : test::sphere_surface(3);
    const double h = surface == 0 ? 0.125 : test::mean_edge(a);
    Mesh b = a, c = a;
    VolumeOptions opt;
    const auto ra = mesh_volumes(a, [h](const Vec3&) { return h; }, opt);
    opt.step.class_regions = false;
    const auto rc = mesh_volumes(c, [h](const Vec3&) { return h; }, opt);
    opt.step.margin = 100;
    const auto rb = mesh_volumes(b, [h](const Vec3&) { return h; }, opt);
    ASSERT_TRUE(rc.ok) << rc.error;
    ASSERT_EQ(a.num_tets(), c.num_tets());
    for (Index i = 0; i < a.num_tets(); ++i) EXPECT_EQ(a.tet(i).v, c.tet(i).v);
    EXPECT_LT(ra.stats.step.gathered, rc.stats.step.gathered * 9 / 10);
    ASSERT_TRUE(ra.ok) << ra.error;
    ASSERT_TRUE(rb.ok) << rb.error;
    ASSERT_EQ(a.num_tets(), b.num_tets());
    for (Index i = 0; i < a.num_tets(); ++i) EXPECT_EQ(a.tet(i).v, b.tet(i).v);
    EXPECT_EQ(a.points(), b.points());
    EXPECT_EQ(ra.stats.steps, rb.stats.steps);
    EXPECT_LT(ra.stats.step.gathered, rb.stats.step.gathered * 4 / 5);
    EXPECT_TRUE(check::check_volume_mesh(a).ok);
  }
}

}  // namespace
}  // namespace mg::front3d

namespace mg::front3d {
namespace {

// Variants that differ only in tolerance or penalty are twins: free_face's
// late variant places what its tight one does (every wide variant of
// rules/tetrahedra.rules is such a twin today); rules of other shapes are
// not.
TEST(Volume, RuleTwinsAreVariantsOfTheSamePlacement) {
  const rules::RuleSet& set = rules::gen_tetrahedra::rule_set;
  const std::vector<int> twin = rule_twins(set);
  auto index = [&](const char* name) {
    for (int r = 0; r < set.nrules; ++r)
      if (std::string(set.rules[r].name) == name) return r;
    ADD_FAILURE() << "no rule " << name;
    return 0;
  };
  EXPECT_EQ(twin[index("free_face.late")], index("free_face.tight"));
  EXPECT_EQ(twin[index("free_face.tight")], -1);
  EXPECT_EQ(twin[index("connect.wide")], index("connect.tight"));
  EXPECT_EQ(twin[index("flat_ab.tight")], -1);
  EXPECT_EQ(twin[index("dihedral_bc.tight")], -1);
  for (int r = 0; r < set.nrules; ++r)
    if (twin[r] >= 0) {
      EXPECT_LT(twin[r], r);
      EXPECT_LE(set.rules[twin[r]].penalty, set.rules[r].penalty) << set.rules[r].name;
    }
}

// Dropping a twin's matches leaves the chosen candidates, so the mesh, as
// they are, with fewer candidates validated.
TEST(Volume, DroppingTwinMatchesKeepsTheMesh) {
  for (int surface = 0; surface < 2; ++surface) {
    Mesh a = surface == 0 ? test::cube_surface(8) : test::sphere_surface(3);
    const double h = surface == 0 ? 0.125 : test::mean_edge(a);
    Mesh b = a;
    VolumeOptions opt;
    const auto ra = mesh_volumes(a, [h](const Vec3&) { return h; }, opt);
    opt.step.drop_twins = false;
    const auto rb = mesh_volumes(b, [h](const Vec3&) { return h; }, opt);
    ASSERT_TRUE(ra.ok) << ra.error;
    ASSERT_TRUE(rb.ok) << rb.error;
    ASSERT_EQ(a.num_tets(), b.num_tets());
    for (Index i = 0; i < a.num_tets(); ++i) EXPECT_EQ(a.tet(i).v, b.tet(i).v);
    EXPECT_EQ(a.points(), b.points());
    EXPECT_EQ(ra.stats.steps, rb.stats.steps);
    EXPECT_LT(ra.stats.step.matches, rb.stats.step.matches);
    EXPECT_LT(ra.stats.step.real_rejects + ra.stats.step.zone_rejects,
              rb.stats.step.real_rejects + rb.stats.step.zone_rejects);
  }
}

}  // namespace
}  // namespace mg::front3d

namespace mg::front3d {
namespace {

// A split domain (domain_split.h): the mesh is valid, fills the domain, and
// is the same for any thread count; every cell of both phases took steps.
TEST(Volume, SplitDomainIsTheSameForAnyThreadCount) {
  for (int regions : {2, 3}) {
    const Mesh surface = test::sphere_surface(3);
    const double h = test::mean_edge(surface);
    std::vector<Mesh> meshes;
    std::vector<VolumeResult> results;
    for (int threads : {1, 2, 3}) {
      Mesh m = surface;
      VolumeOptions opt;
      opt.regions = regions;
      opt.threads = threads;
      Outcome o = mesh_and_check(m, h, opt);
      ASSERT_TRUE(o.res.ok) << o.res.error;
      meshes.push_back(std::move(m));
      results.push_back(o.res);
    }
    const auto& st = results[0].stats;
    ASSERT_EQ(st.cell_steps.size(), static_cast<size_t>(2 * regions));
    for (long long s : st.cell_steps) EXPECT_GT(s, 0) << "regions " << regions;
    EXPECT_GT(st.set_aside, 0);
    for (size_t k = 1; k < meshes.size(); ++k) {
      ASSERT_EQ(meshes[k].num_tets(), meshes[0].num_tets()) << "regions " << regions << " threads " << k + 1;
      for (Index i = 0; i < meshes[0].num_tets(); ++i) EXPECT_EQ(meshes[k].tet(i).v, meshes[0].tet(i).v);
      EXPECT_EQ(meshes[k].points(), meshes[0].points());
      EXPECT_EQ(results[k].stats.cell_steps, st.cell_steps);
    }
  }
}

}  // namespace
}  // namespace mg::front3d

namespace mg::front3d {
namespace {

// StepOptions::skip_blocked_below (off by default): faces whose blockers
// all stay skip their steps, the mesh stays valid and closes, and the
// steps that gather fall.
TEST(Volume, SkippingBlockedRetriesKeepsAValidMesh) {
  for (int surface = 0; surface < 2; ++surface) {
    Mesh a = surface == 0 ? test::cube_surface(8) : test::sphere_surface(3);
    const double h = surface == 0 ? 0.125 : test::mean_edge(a);
    Mesh b = a;
    VolumeOptions opt;
    const auto ra = mesh_volumes(a, [h](const Vec3&) { return h; }, opt);
    opt.step.skip_blocked_below = 6;
    const auto rb = mesh_volumes(b, [h](const Vec3&) { return h; }, opt);
    ASSERT_TRUE(ra.ok) << ra.error;
    ASSERT_TRUE(rb.ok) << rb.error;
    EXPECT_TRUE(check::check_volume_mesh(b).ok);
    EXPECT_EQ(ra.stats.step.blocked_skips, 0);
    EXPECT_GT(rb.stats.step.blocked_skips, 0);
    EXPECT_LT(rb.stats.steps - rb.stats.step.blocked_skips, ra.stats.steps);
    EXPECT_LT(rb.stats.step.blocked_retries, ra.stats.step.blocked_retries);
  }
}

// The tet limit (issue 20: a run past 10 times its estimate stops): with
// max_tets below what a block needs the run fails naming the domain and the
// place, counted over two domains on two threads; above it, the mesh is the
// one without a limit.
TEST(Volume, TetLimitStopsTheRunNamingThePlace) {
  const Mesh two = test::voxel_surface({4, 2, 2}, {0.25, 0.25, 0.25}, [](int i, int, int) { return i < 2 ? 1 : 2; });
  Mesh free_run = two;
  const auto rf = mesh_volumes(free_run, [](const Vec3&) { return 0.25; }, VolumeOptions{});
  ASSERT_TRUE(rf.ok) << rf.error;
  ASSERT_GT(free_run.num_tets(), 40);
  VolumeOptions opt;
  opt.threads = 2;
  opt.max_tets = free_run.num_tets() / 2;
  opt.tets_made = std::make_shared<std::atomic<long long>>(0);
  opt.limit_why = " (test)";
  Mesh limited = two;
  const auto rl = mesh_volumes(limited, [](const Vec3&) { return 0.25; }, opt);
  EXPECT_FALSE(rl.ok);
  EXPECT_NE(rl.error.find("more than " + std::to_string(opt.max_tets) + " tets (test); the front is at ("),
            std::string::npos)
      << rl.error;
  EXPECT_LT(opt.tets_made->load(), free_run.num_tets());  // stopped before the end
  opt.max_tets = 10 * free_run.num_tets();
  opt.tets_made->store(0);
  Mesh roomy = two;
  const auto rr = mesh_volumes(roomy, [](const Vec3&) { return 0.25; }, opt);
  ASSERT_TRUE(rr.ok) << rr.error;
  ASSERT_EQ(roomy.num_tets(), free_run.num_tets());
  for (Index i = 0; i < roomy.num_tets(); ++i) EXPECT_EQ(roomy.tet(i).v, free_run.tet(i).v);
}

}  // namespace
}  // namespace mg::front3d
