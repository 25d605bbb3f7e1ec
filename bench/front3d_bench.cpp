// The tetrahedral advancing front alone (issue 6, "Benchmarks"): tets per
// second and time per tet on a cube (faces as n x n grids split by their
// diagonals) and a sphere (subdivided icosahedron), at about 10k and 100k
// tets (and 1M, a long run), h = the surface's edge length. Surfaces from
// tests/front3d/surfaces.h. Counters from CPU time: us_per_tet, us_per_step
// (front steps: rule tries of one base face), tets_per_s.
// Run: build/bench/front3d_bench [--benchmark_filter=10k]
#include <benchmark/benchmark.h>

#include "../tests/front3d/surfaces.h"
#include "check/mesh_check.h"
#include "front3d/volume_mesher.h"

namespace {

void run(benchmark::State& state, const mg::Mesh& surface, double h) {
  long long tets = 0, steps = 0;
  mg::Mesh last;
  for (auto _ : state) {
    state.PauseTiming();
    mg::Mesh m = surface;
    state.ResumeTiming();
    const auto res = mg::front3d::mesh_volumes(m, [h](const mg::Vec3&) { return h; });
    if (!res.ok) {  // no timing calls after this (the library forbids them)
      state.SkipWithError(res.error.c_str());
      return;
    }
    tets = m.num_tets();
    steps = res.stats.steps;
    benchmark::DoNotOptimize(m.tets().data());
    state.PauseTiming();
    last = std::move(m);
    state.ResumeTiming();
  }
  // The mesh timed is valid (outside the timing).
  const mg::check::Report rep = mg::check::check_volume_mesh(last);
  if (!rep.ok) state.SkipWithError(rep.to_string().c_str());
  state.counters["tets"] = static_cast<double>(tets);
  state.counters["tets_per_s"] = benchmark::Counter(static_cast<double>(tets),
                                                    benchmark::Counter::kIsIterationInvariantRate);
  state.counters["us_per_step"] = benchmark::Counter(
      static_cast<double>(steps) * 1e-6,
      benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.counters["us_per_tet"] = benchmark::Counter(
      static_cast<double>(tets) * 1e-6,
      benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

// About 7.3 n^3 tets for grid n (measured at n = 4).
void BM_FrontCube(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  run(state, mg::front3d::test::cube_surface(n), 1.0 / n);
}
BENCHMARK(BM_FrontCube)->Name("BM_FrontCube/10k")->Arg(11)->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FrontCube)->Name("BM_FrontCube/100k")->Arg(24)->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FrontCube)->Name("BM_FrontCube/1M")->Arg(52)->Iterations(1)->Unit(benchmark::kMillisecond);

// Levels 3, 4 and 5: about 9k, 75k and 600k tets.
void BM_FrontSphere(benchmark::State& state) {
  const mg::Mesh s = mg::front3d::test::sphere_surface(static_cast<int>(state.range(0)));
  run(state, s, mg::front3d::test::mean_edge(s));
}
BENCHMARK(BM_FrontSphere)->Name("BM_FrontSphere/10k")->Arg(3)->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FrontSphere)->Name("BM_FrontSphere/100k")->Arg(4)->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FrontSphere)->Name("BM_FrontSphere/1M")->Arg(5)->Iterations(1)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
