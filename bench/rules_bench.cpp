// Rule matching, generated matchers against the table interpreter
// (issue 2, "benchmark"): environments per second for the whole rule set,
// on a fixed pool of environments shaped like a real front's (a chain or
// sheet of front elements around the base, near and far from each rule's
// pattern). Run: build/bench/rules_bench  (the ratio of the two
// items_per_second figures is what bench/README.md reports).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <random>
#include <vector>

#include "rules/environment.h"
#include "rules/interpreter.h"
#include "rules/tetrahedra_rules.h"
#include "rules/triangles_rules.h"

namespace {

using mg::rules::Environment;
using mg::rules::Match;
using mg::rules::RuleSet;

struct CountSink : mg::rules::MatchSink {
  long n = 0;
  double sum = 0;
  bool on_match(const Match& m) override {
    ++n;
    sum += m.dev[m.npoints * 2 - 1];
    return false;
  }
};

std::vector<Environment> make_pool(const RuleSet& set, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<Environment> pool;
  const int dim = set.dim;
  for (int k = 0; k < 256; ++k) {
    const auto& r = set.rules[k % set.nrules];
    const double spread = k % 2 ? 0.08 : 0.3;
    Environment env(dim);
    const int n = r.npoints + 8;
    std::vector<int> perm(n);
    for (int i = 0; i < n; ++i) perm[i] = i;
    std::shuffle(perm.begin() + dim, perm.end(), rng);
    std::vector<std::vector<double>> pts(n, std::vector<double>(dim));
    for (int i = 0; i < n; ++i)
      for (int c = 0; c < dim; ++c)
        pts[perm[i]][c] = i < r.npoints ? r.ref[i * dim + c] + (i >= dim) * spread * u(rng) : 2 * u(rng) + 0.5;
    for (auto& p : pts) env.add_point(p.data());
    for (int f = 0; f < r.nfront; ++f) {
      int fp[3];
      for (int c = 0; c < dim; ++c) fp[c] = perm[r.front[f * dim + c]];
      env.add_face(fp);
    }
    // Clutter: further front elements among the extra points.
    for (int i = r.npoints; i + dim <= n; i += dim - 1) {
      int fp[3];
      for (int c = 0; c < dim; ++c) fp[c] = perm[std::min(n - 1, i + c)];
      if (fp[0] != fp[1]) env.add_face(fp);
    }
    env.finalize();
    pool.push_back(std::move(env));
  }
  return pool;
}

template <class Gen>
void run_generated(benchmark::State& state, const RuleSet& set, Gen match_all) {
  auto pool = make_pool(set, 7);
  CountSink sink;
  size_t i = 0;
  for (auto _ : state) {
    const Environment& env = pool[i++ % pool.size()];
    match_all(env, 1 + static_cast<int>(i % 3), sink);
  }
  benchmark::DoNotOptimize(sink.sum);
  state.SetItemsProcessed(state.iterations());
  state.counters["matches_per_env"] = static_cast<double>(sink.n) / state.iterations();
}

void run_interpreted(benchmark::State& state, const RuleSet& set) {
  auto pool = make_pool(set, 7);
  CountSink sink;
  size_t i = 0;
  for (auto _ : state) {
    const Environment& env = pool[i++ % pool.size()];
    const int cls = 1 + static_cast<int>(i % 3);
    for (int r = 0; r < set.nrules; ++r) mg::rules::interpret_match(set, r, env, cls, sink);
  }
  benchmark::DoNotOptimize(sink.sum);
  state.SetItemsProcessed(state.iterations());
  state.counters["matches_per_env"] = static_cast<double>(sink.n) / state.iterations();
}

void BM_Triangles_Generated(benchmark::State& s) {
  run_generated(s, mg::rules::gen_triangles::rule_set, [](const Environment& e, int c, CountSink& k) {
    return mg::rules::gen_triangles::match_all(e, c, k);
  });
}
void BM_Triangles_Interpreted(benchmark::State& s) { run_interpreted(s, mg::rules::gen_triangles::rule_set); }
void BM_Tetrahedra_Generated(benchmark::State& s) {
  run_generated(s, mg::rules::gen_tetrahedra::rule_set, [](const Environment& e, int c, CountSink& k) {
    return mg::rules::gen_tetrahedra::match_all(e, c, k);
  });
}
void BM_Tetrahedra_Interpreted(benchmark::State& s) { run_interpreted(s, mg::rules::gen_tetrahedra::rule_set); }

BENCHMARK(BM_Triangles_Generated);
BENCHMARK(BM_Triangles_Interpreted);
BENCHMARK(BM_Tetrahedra_Generated);
BENCHMARK(BM_Tetrahedra_Interpreted);

}  // namespace

BENCHMARK_MAIN();
