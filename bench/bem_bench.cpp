// BEM size field (section 6): one dense solve (assembly + LU) and the cache
// build, for N boundary segments on a disc; and the cost of one cached and
// one direct query. Chooses kBemMaxSegments (runtime/geom2d/bem_size_field.h).
#include <benchmark/benchmark.h>

#include <cmath>

#include "geom2d/bem_size_field.h"

using namespace mg::geom2d;

namespace {

std::vector<std::vector<Vec2>> disc(int n) {
  std::vector<Vec2> p;
  for (int i = 0; i < n; ++i) {
    const double t = 2 * M_PI * i / n;
    p.push_back(Vec2(std::cos(t), std::sin(t)));
  }
  return {p};
}

// Graded boundary data: h varies by a factor 3 around the circle.
std::vector<std::vector<double>> data(const std::vector<std::vector<Vec2>>& l) {
  std::vector<std::vector<double>> v(1);
  for (const Vec2& p : l[0]) v[0].push_back(0.02 * (2 + p.x()));
  return v;
}

void BM_BemSolve(benchmark::State& st) {
  const auto l = disc(static_cast<int>(st.range(0)));
  const auto v = data(l);
  BemOptions o;
  o.cache = false;
  for (auto _ : st) {
    BemSizeField f(l, v, o);
    benchmark::DoNotOptimize(f.density().data());
  }
}
BENCHMARK(BM_BemSolve)->Arg(500)->Arg(1000)->Arg(2000)->Arg(3000)->Unit(benchmark::kMillisecond);

void BM_BemSolveAndCache(benchmark::State& st) {
  const auto l = disc(static_cast<int>(st.range(0)));
  const auto v = data(l);
  for (auto _ : st) {
    BemSizeField f(l, v);
    benchmark::DoNotOptimize(f.density().data());
    st.counters["leaves"] = f.cache_leaves();
  }
}
BENCHMARK(BM_BemSolveAndCache)->Arg(2000)->Unit(benchmark::kMillisecond);

void BM_BemQuery(benchmark::State& st) {
  const auto l = disc(2000);
  const BemSizeField f(l, data(l));
  const bool direct = st.range(0) != 0;
  double x = -0.6, s = 0;
  for (auto _ : st) {
    x = x > 0.6 ? -0.6 : x + 1e-3;
    s += direct ? f.h_direct(Vec2(x, 0.3 * x)) : f.h(Vec2(x, 0.3 * x));
  }
  benchmark::DoNotOptimize(s);
}
BENCHMARK(BM_BemQuery)->Arg(0)->Arg(1);

}  // namespace

BENCHMARK_MAIN();
