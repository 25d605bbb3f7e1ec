// The generated matchers against the interpreter (issue 2, "Property test"),
// and the interpreter against a brute-force enumeration that knows nothing
// of match plans: for thousands of random environments, near and far from
// each rule's reference position, all three make the same decisions; the
// generated code and the interpreter also give the same deviations, bit
// for bit, and place the same new points and free-zone corners.
#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <cstring>
#include <random>
#include <set>
#include <vector>

#include "rules/environment.h"
#include "rules/interpreter.h"
#include "rules/tetrahedra_rules.h"
#include "rules/triangles_rules.h"

namespace {

using mg::rules::Environment;
using mg::rules::Match;
using mg::rules::Rule;
using mg::rules::RuleSet;

struct Collect : mg::rules::MatchSink {
  std::vector<Match> got;
  size_t stop_after = SIZE_MAX;
  bool on_match(const Match& m) override {
    got.push_back(m);
    return got.size() >= stop_after;
  }
};

bool same(const Match& a, const Match& b, int dim) {
  if (a.rule != b.rule || a.npoints != b.npoints) return false;
  for (int p = 0; p < a.npoints; ++p) {
    if (a.env_point[p] != b.env_point[p]) return false;
    if (std::memcmp(&a.dev[p * dim], &b.dev[p * dim], sizeof(double) * dim) != 0) return false;
  }
  return true;
}

// A random environment built around rule r's pattern: the rule's mapped
// points perturbed by up to `spread` (relative to h = 1), its front
// elements (some dropped, some reversed), plus random clutter; point order
// shuffled except for the base element.
Environment random_env(const Rule& r, double spread, std::mt19937& rng) {
  const int dim = r.dim;
  std::uniform_real_distribution<double> u(-1.0, 1.0), coin(0.0, 1.0);
  Environment env(dim);
  const int extra = std::uniform_int_distribution<int>(0, 6)(rng);
  const int n = r.npoints + extra;
  std::vector<int> perm(n);
  for (int i = 0; i < n; ++i) perm[i] = i;
  std::shuffle(perm.begin() + dim, perm.end(), rng);  // base stays first
  std::vector<std::vector<double>> pts(n, std::vector<double>(dim));
  for (int i = 0; i < n; ++i)
    for (int k = 0; k < dim; ++k)
      pts[perm[i]][k] = i < r.npoints ? r.ref[i * dim + k] + spread * u(rng) : 1.5 * u(rng) + 0.5;
  // The base element is exact except for the scaling (section 5.1).
  for (int k = 0; k < dim; ++k) pts[0][k] = 0;
  if (dim == 3) pts[1][1] = pts[1][2] = pts[2][2] = 0;
  if (dim == 2) pts[1][1] = 0;
  for (const auto& p : pts) env.add_point(p.data());
  std::vector<std::vector<int>> faces;
  for (int f = 0; f < r.nfront; ++f) {
    std::vector<int> fp(dim);
    for (int k = 0; k < dim; ++k) fp[k] = perm[r.front[f * dim + k]];
    if (f > 0 && coin(rng) < 0.1) continue;
    if (f > 0 && coin(rng) < 0.1) std::swap(fp[0], fp[1]);
    if (dim == 3 && coin(rng) < 0.5) std::rotate(fp.begin(), fp.begin() + 1, fp.end());
    faces.push_back(fp);
  }
  const int clutter = std::uniform_int_distribution<int>(0, 5)(rng);
  for (int c = 0; c < clutter; ++c) {
    std::vector<int> fp(dim);
    for (int k = 0; k < dim; ++k) fp[k] = std::uniform_int_distribution<int>(0, n - 1)(rng);
    faces.push_back(fp);
  }
  std::shuffle(faces.begin() + 1, faces.end(), rng);
  // A front holds each face once (up to rotation in 3D).
  std::set<std::vector<int>> seen;
  for (auto f : faces) {
    if (dim == 3) std::rotate(f.begin(), std::min_element(f.begin(), f.end()), f.end());
    if (!seen.insert(f).second) continue;
    env.add_face(f.data());
  }
  env.finalize();
  return env;
}

// All matches by brute force: every injective assignment of environment
// points to the rule's points, with the base fixed, the tolerances met and
// every front element present with its orientation.
std::set<std::vector<int>> brute_force(const Rule& r, const Environment& env, int cls) {
  std::set<std::vector<int>> out;
  if (cls < r.min_class) return out;
  const int dim = r.dim, n = env.npoints();
  const double s = mg::rules::tolerance_scale(r, cls);
  auto fits = [&](int p, int q) {
    if (!r.has_tol[p]) return true;
    double quad = 0;
    for (int i = 0; i < dim; ++i)
      for (int j = 0; j < dim; ++j)
        quad += (r.tol[(p * dim + i) * dim + j] * (env.x(q)[i] - r.ref[p * dim + i])) *
                (env.x(q)[j] - r.ref[p * dim + j]);
    return quad <= s * s;
  };
  auto has_face = [&](const std::vector<int>& a, int f) {
    for (int g = 0; g < env.nfaces(); ++g)
      for (int rot = 0; rot < (dim == 2 ? 1 : dim); ++rot) {  // lines are directed
        bool ok = true;
        for (int k = 0; k < dim; ++k) ok &= env.face(g)[(rot + k) % dim] == a[r.front[f * dim + k]];
        if (ok) return true;
      }
    return false;
  };
  std::vector<int> a(r.npoints, -1);
  for (int p = 0; p < dim; ++p) {
    if (!fits(p, p)) return out;
    a[p] = p;
  }
  std::function<void(int)> rec = [&](int p) {
    if (p == r.npoints) {
      for (int f = 0; f < r.nfront; ++f)
        if (!has_face(a, f)) return;
      out.insert(a);
      return;
    }
    for (int q = 0; q < n; ++q) {
      if (std::find(a.begin(), a.begin() + p, q) != a.begin() + p || !fits(p, q)) continue;
      a[p] = q;
      rec(p + 1);
    }
    a[p] = -1;
  };
  rec(dim);
  return out;
}

struct Totals {
  long envs = 0, matches = 0;
};

void compare_set(const RuleSet& set, int envs_per_rule, unsigned seed, Totals& t) {
  std::mt19937 rng(seed);
  const int dim = set.dim;
  for (int r = 0; r < set.nrules; ++r) {
    const Rule& rule = set.rules[r];
    for (int e = 0; e < envs_per_rule; ++e) {
      const double spread = e % 3 == 0 ? 0.05 : e % 3 == 1 ? 0.25 : 1.0;
      Environment env = random_env(rule, spread, rng);
      const int cls = 1 + e % 6;
      Collect gen, ref;
      set.matchers[r](env, cls, gen);
      mg::rules::interpret_match(set, r, env, cls, ref);
      ++t.envs;
      ASSERT_EQ(gen.got.size(), ref.got.size()) << rule.name << " env " << e;
      for (size_t k = 0; k < gen.got.size(); ++k) {
        ASSERT_TRUE(same(gen.got[k], ref.got[k], dim)) << rule.name << " env " << e << " match " << k;
        // Placement: same bits from the generated code and the tables.
        std::vector<double> np1(rule.nnew * dim + 1), np2(np1.size());
        std::vector<double> z1(rule.ncorners() * dim), z2(z1.size());
        set.placers[r](gen.got[k].dev, np1.data(), z1.data());
        mg::rules::interpret_place(rule, ref.got[k].dev, np2.data(), z2.data());
        ASSERT_EQ(0, std::memcmp(np1.data(), np2.data(), sizeof(double) * rule.nnew * dim)) << rule.name;
        ASSERT_EQ(0, std::memcmp(z1.data(), z2.data(), sizeof(double) * z1.size())) << rule.name;
      }
      t.matches += static_cast<long>(gen.got.size());
      // The plan finds exactly the matches a brute-force search finds.
      std::set<std::vector<int>> plan;
      for (const Match& m : ref.got) plan.insert(std::vector<int>(m.env_point, m.env_point + m.npoints));
      ASSERT_EQ(plan.size(), ref.got.size()) << rule.name << ": a match was reported twice";
      ASSERT_EQ(plan, brute_force(rule, env, cls)) << rule.name << " env " << e;
      // Stopping early stops both at the same match.
      if (gen.got.size() > 1) {
        Collect g1, r1;
        g1.stop_after = r1.stop_after = 1;
        EXPECT_TRUE(set.matchers[r](env, cls, g1));
        EXPECT_TRUE(mg::rules::interpret_match(set, r, env, cls, r1));
        ASSERT_TRUE(same(g1.got[0], r1.got[0], dim));
      }
    }
  }
}

TEST(MatcherProperty, TrianglesGeneratedEqualsInterpreted) {
  Totals t;
  compare_set(mg::rules::gen_triangles::rule_set, 400, 12345, t);
  // Not vacuous: the near environments must match often.
  EXPECT_GT(t.matches, t.envs / 5) << t.matches << " matches in " << t.envs << " environments";
}

TEST(MatcherProperty, TetrahedraGeneratedEqualsInterpreted) {
  Totals t;
  compare_set(mg::rules::gen_tetrahedra::rule_set, 250, 678, t);
  EXPECT_GT(t.matches, t.envs / 5) << t.matches << " matches in " << t.envs << " environments";
}

// The rule's own pattern: its mapped points at their reference positions,
// its front elements as the front.
Environment reference_env(const Rule& rule) {
  Environment env(rule.dim);
  for (int p = 0; p < rule.npoints; ++p) env.add_point(rule.ref + p * rule.dim);
  for (int f = 0; f < rule.nfront; ++f) {
    int fp[3];
    for (int k = 0; k < rule.dim; ++k) fp[k] = rule.front[f * rule.dim + k];
    env.add_face(fp);
  }
  env.finalize();
  return env;
}

TEST(MatcherProperty, ExactReferencePositionMatchesEveryRule) {
  // Every rule matches its own pattern in reference position, in class 1
  // or its minimum class, with zero deviations for exactly placed points.
  for (const RuleSet* set : {&mg::rules::gen_triangles::rule_set, &mg::rules::gen_tetrahedra::rule_set}) {
    for (int r = 0; r < set->nrules; ++r) {
      const Rule& rule = set->rules[r];
      Environment env = reference_env(rule);
      Collect c;
      set->matchers[r](env, std::max(1, rule.min_class), c);
      ASSERT_FALSE(c.got.empty()) << rule.name;
      bool identity = false;
      for (const Match& m : c.got) {
        bool id = true;
        for (int p = 0; p < rule.npoints; ++p) id &= m.env_point[p] == p;
        if (id) {
          identity = true;
          for (int i = 0; i < rule.npoints * rule.dim; ++i) EXPECT_EQ(m.dev[i], 0.0) << rule.name;
        }
      }
      EXPECT_TRUE(identity) << rule.name;
    }
  }
}

TEST(MatcherProperty, MinClassIsHonoured) {
  for (const RuleSet* set : {&mg::rules::gen_triangles::rule_set, &mg::rules::gen_tetrahedra::rule_set})
    for (int r = 0; r < set->nrules; ++r) {
      const Rule& rule = set->rules[r];
      if (rule.min_class <= 1) continue;
      Environment env = reference_env(rule);
      Collect c;
      EXPECT_FALSE(set->matchers[r](env, rule.min_class - 1, c));
      EXPECT_TRUE(c.got.empty()) << rule.name;
    }
}

}  // namespace
