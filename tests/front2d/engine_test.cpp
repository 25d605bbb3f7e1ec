// The engine's parts and contracts: the search tree against brute force,
// cancellation on the front, generated matchers == interpreter, bounded
// environment work per step, failures that name the place.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>

#include "front2d/box_tree.h"
#include "front2d/front.h"
#include "front2d/mesher2d.h"
#include "polygons.h"

namespace mg::front2d {
namespace {

SizeFunction constant(double h) {
  return [h](double, double) { return h; };
}

TEST(Front2dBoxTree, QueriesMatchBruteForceUnderInsertAndRemove) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0, 1), w(0, 0.05);
  BoxTree tree;
  tree.reset(0, 0, 1.05, 1.05);
  std::vector<std::array<double, 4>> boxes(2000);
  std::vector<char> in(boxes.size(), 0);
  int inserts = 0;
  for (size_t i = 0; i < boxes.size(); ++i) {
    const double x = u(rng), y = u(rng);
    boxes[i] = {x, y, x + w(rng), y + w(rng)};
    if (i % 10 == 3) boxes[i] = boxes[i / 2];  // identical boxes are allowed
  }
  for (int round = 0; round < 6; ++round) {
    for (size_t i = 0; i < boxes.size(); ++i) {
      const bool want = (i * 7 + round * 13) % 3 != 0;
      if (want && !in[i]) tree.insert(static_cast<int>(i), boxes[i].data()), ++inserts;
      if (!want && in[i]) tree.remove(static_cast<int>(i));
      in[i] = want;
    }
    for (int q = 0; q < 200; ++q) {
      const double x = u(rng), y = u(rng), r = 0.1 * u(rng);
      const double qb[4] = {x - r, y - r, x + r, y + r};
      std::vector<int> got;
      tree.query(qb, got);
      std::sort(got.begin(), got.end());
      std::vector<int> want;
      for (size_t i = 0; i < boxes.size(); ++i)
        if (in[i] && boxes[i][0] <= qb[2] && boxes[i][1] <= qb[3] && boxes[i][2] >= qb[0] &&
            boxes[i][3] >= qb[1])
          want.push_back(static_cast<int>(i));
      ASSERT_EQ(got, want) << "round " << round << " query " << q;
    }
  }
  // Emptied nodes are reused: far fewer nodes than insertions.
  EXPECT_LT(tree.num_nodes(), inserts * 3 / 4) << inserts << " insertions";
}

TEST(Front2dFront, ReversedSegmentCancelsAndPointsDisappear) {
  std::vector<double> xy = {0, 0, 1, 0, 0.5, 0.8};
  Front f;
  f.reset(&xy, -1, -1, 2, 2);
  const int s0 = f.add_or_cancel(0, 1);
  f.add_or_cancel(1, 2);
  ASSERT_GE(s0, 0);
  EXPECT_EQ(f.size(), 2);
  EXPECT_EQ(f.uses(1), 2);
  EXPECT_EQ(f.add_or_cancel(1, 0), -1);  // the fronts meet: both gone
  EXPECT_EQ(f.size(), 1);
  EXPECT_EQ(f.find(0, 1), -1);
  EXPECT_EQ(f.uses(0), 0);
  EXPECT_EQ(f.uses(1), 1);
  // Lowest class first, oldest first within a class.
  const int s2 = f.add_or_cancel(2, 0);
  const int s1 = f.find(1, 2);
  EXPECT_EQ(f.pop_base(), s1);
  f.set_class(s1, 2);
  EXPECT_EQ(f.pop_base(), s2);
  f.remove(s2);
  EXPECT_EQ(f.pop_base(), s1);
  f.remove(s1);
  EXPECT_EQ(f.pop_base(), -1);
  EXPECT_TRUE(f.empty());
}

// The generated matchers and the table interpreter deliver the same matches
// in the same order with bit-identical deviations, so the meshes agree
// triangle for triangle and point for point.
TEST(Front2dEngine, GeneratedMatchersAndInterpreterGiveTheSameMesh) {
  std::mt19937 rng(5);
  const std::vector<std::vector<test::Loop>> shapes = {
      {test::rectangle(0, 0, 1, 1)},
      {{{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}}},
      {test::rectangle(0, 0, 1, 1), test::rectangle(0.3, 0.3, 0.7, 0.7, false)},
      {test::random_star(rng, 0, 0, 0.5, 1.0, 9)},
  };
  for (size_t i = 0; i < shapes.size(); ++i) {
    const Input in = test::polygon_input(shapes[i], constant(0.1));
    Options gen, interp;
    interp.interpret = true;
    const Result a = mesh_domain(in, constant(0.1), gen);
    const Result b = mesh_domain(in, constant(0.1), interp);
    ASSERT_TRUE(a.ok && b.ok) << a.error << b.error;
    EXPECT_GT(a.triangles.size(), 0u);
    EXPECT_EQ(a.triangles, b.triangles) << "shape " << i;
    EXPECT_EQ(a.xy, b.xy) << "shape " << i;
    EXPECT_EQ(a.triangle_rule, b.triangle_rule) << "shape " << i;
  }
}

// The environment is found in the search tree, never by scanning the front:
// the work per step (tree nodes visited, segments gathered) stays bounded
// while the front grows by a factor of 16.
TEST(Front2dEngine, EnvironmentWorkPerStepStaysBoundedAsTheFrontGrows) {
  double first_visits = 0, first_gathered = 0;
  for (double h : {0.1, 0.05, 0.025, 0.0125, 0.00625}) {
    const Input in = test::polygon_input({test::rectangle(0, 0, 1, 1)}, constant(h));
    const Result r = mesh_domain(in, constant(h));
    ASSERT_TRUE(r.ok) << r.error;
    const double visits = double(r.stats.tree_visits) / r.stats.steps;
    const double gathered = double(r.stats.gathered) / r.stats.steps;
    std::printf("h=%-8g steps %6lld  max front %5d  tree visits/step %5.1f  gathered/step %4.1f\n", h,
                r.stats.steps, r.stats.max_front, visits, gathered);
    if (first_visits == 0) first_visits = visits, first_gathered = gathered;
    // Scanning would cost max_front per step; the tree costs O(log).
    EXPECT_LE(gathered, 1.5 * first_gathered);
    EXPECT_LE(visits, 2.0 * first_visits);
    if (h < 0.01) {
      EXPECT_LT(visits, 0.25 * r.stats.max_front);
    }
  }
}

TEST(Front2dEngine, FailureNamesTheStuckSegment) {
  // Boundary pieces of length 1 but h = 0.3 and only class 1: no rule fits
  // (the base would be 3.3 h long), repair has nothing to remove.
  const Input in = test::polygon_input({test::rectangle(0, 0, 2, 2)}, constant(1.0));
  Options opt;
  opt.max_class = 1;
  opt.max_repairs = 2;
  const Result r = mesh_domain(in, constant(0.3), opt);
  ASSERT_FALSE(r.ok);
  EXPECT_NE(r.error.find("no rule applies"), std::string::npos) << r.error;
  EXPECT_NE(r.error.find("class 1"), std::string::npos) << r.error;
  EXPECT_EQ(r.stuck_class, 1);
  // The place is one of the input segments.
  bool found = false;
  for (size_t s = 0; s < in.segments.size() / 2; ++s) {
    const double* a = &in.xy[2 * in.segments[2 * s]];
    const double* b = &in.xy[2 * in.segments[2 * s + 1]];
    found |= a[0] == r.where[0] && a[1] == r.where[1] && b[0] == r.where[2] && b[1] == r.where[3];
  }
  EXPECT_TRUE(found) << r.error;
}

TEST(Front2dEngine, StepLimitStopsWithAnError) {
  const Input in = test::polygon_input({test::rectangle(0, 0, 1, 1)}, constant(0.05));
  Options opt;
  opt.max_steps = 50;
  const Result r = mesh_domain(in, constant(0.05), opt);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.error.find("step limit"), std::string::npos) << r.error;
}

// The map hook (section 6's curvilinear system will plug in here): a map
// supplied in the options is the one the mesher uses.
TEST(Front2dEngine, SuppliedReferenceMapIsUsed) {
  struct CountingMap final : BaseMap {
    SimilarityMap inner;
    long long sets = 0;
    void set(const double* a, const double* b, double h) override { ++sets, inner.set(a, b, h); }
    void to_ref(const double* x, double* r) const override { ++maps_, inner.to_ref(x, r); }
    void from_ref(const double* r, double* x) const override { ++maps_, inner.from_ref(r, x); }
    double real_radius(double rr) const override { return inner.real_radius(rr); }
    mutable long long maps_ = 0;
  } map;
  const Input in = test::polygon_input({test::rectangle(0, 0, 1, 1)}, constant(0.1));
  Options opt;
  opt.map = &map;
  const Result a = mesh_domain(in, constant(0.1), opt);
  const Result b = mesh_domain(in, constant(0.1));
  ASSERT_TRUE(a.ok && b.ok);
  EXPECT_EQ(map.sets, a.stats.steps);
  EXPECT_GT(map.maps_, a.stats.steps);
  EXPECT_EQ(a.triangles, b.triangles);
}

// The progress hook: called every ~1000 steps and once at the end, with the
// count of triangles made so far (non-decreasing without repairs) and an
// empty front at the end of a successful run.
TEST(Front2dEngine, ProgressHookReportsTrianglesAndFront) {
  const Input in = test::polygon_input({test::rectangle(0, 0, 1, 1)}, constant(0.01));
  std::vector<std::pair<long long, int>> calls;
  Options opt;
  opt.progress = [&](long long t, int f) { calls.emplace_back(t, f); };
  const Result r = mesh_domain(in, constant(0.01), opt);
  ASSERT_TRUE(r.ok) << r.error;
  ASSERT_GE(calls.size(), 2u);
  EXPECT_LE(static_cast<long long>(calls.size()), r.stats.steps / 1000 + 2);
  EXPECT_EQ(calls.back().first, static_cast<long long>(r.triangles.size() / 3));
  EXPECT_EQ(calls.back().second, 0);
  EXPECT_GT(calls[calls.size() / 2].second, 0);
  if (r.stats.repairs == 0)
    for (size_t i = 1; i < calls.size(); ++i) EXPECT_LE(calls[i - 1].first, calls[i].first);
}

TEST(Front2dEngine, RejectsBadInput) {
  Input in;
  in.xy = {0, 0, 1, 0, 0, 1};
  in.segments = {0, 1, 1, 2, 2, 5};
  EXPECT_FALSE(mesh_domain(in, constant(0.5)).ok);
  in.segments = {0, 1, 1, 2, 2, 0};
  EXPECT_FALSE(mesh_domain(in, constant(-1)).ok);
  EXPECT_TRUE(mesh_domain(in, constant(1.0)).ok);
}

// A size field asking for far more triangles than allowed is refused before
// any work (issue 9: an error with the estimate instead of out of memory).
TEST(Front2dEngine, RefusesMoreElementsThanTheLimit) {
  const Input in = test::polygon_input({test::rectangle(0, 0, 1, 1)}, constant(0.1));
  Options opt;
  opt.max_elements = 1000000;
  const Result fine = mesh_domain(in, constant(1e-4), opt);
  ASSERT_FALSE(fine.ok);
  EXPECT_NE(fine.error.find("asks for about"), std::string::npos) << fine.error;
  EXPECT_TRUE(fine.triangles.empty());
  const Result coarse = mesh_domain(in, constant(0.1), opt);
  EXPECT_TRUE(coarse.ok) << coarse.error;
}

}  // namespace
}  // namespace mg::front2d
