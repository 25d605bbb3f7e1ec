// The 2D improvement steps (issue 3, section 7): one sweep of each on a
// jittered grid of about 100k triangles (unit_square(224) = 100352), time per
// triangle. Each iteration starts from a fresh copy of the same mesh (the
// copy is not timed); the whole improvement of the pipeline (3 sweeps) is
// the last entry.
// Run: build/bench/improve_bench
#include <benchmark/benchmark.h>

#include <random>

#include "improve/plane_improve.h"
#include "improve/plane_smooth.h"
#include "improve/plane_swap.h"
#include "mesh/mesh_samples.h"

namespace {

using namespace mg::improve;

const mg::Mesh& grid() {
  static const mg::Mesh m = [] {
    constexpr int n = 224;
    mg::Mesh g = mg::samples::unit_square(n);
    const PlaneData d = plane_data(g);
    std::mt19937 rng(1);
    std::uniform_real_distribution<double> u(-0.3 / n, 0.3 / n);
    for (mg::Index p = 0; p < g.num_points(); ++p)
      if (!d.fixed[size_t(p)]) g.point(p)[0] += u(rng), g.point(p)[1] += u(rng);
    return g;
  }();
  return m;
}

constexpr double kH = 1.0 / 224;

void per_triangle(benchmark::State& state, long long triangles, long long changed) {
  state.counters["triangles"] = double(triangles);
  state.counters["changed"] = double(changed);
  state.counters["ns_per_tri"] = benchmark::Counter(
      double(triangles) * 1e-9, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

template <class Step>
void run(benchmark::State& state, Step step) {
  const PlaneData base = plane_data(grid());
  long long changed = 0;
  for (auto _ : state) {
    state.PauseTiming();
    PlaneData d = base;
    state.ResumeTiming();
    changed = step(d);
    benchmark::DoNotOptimize(d.xy.data());
  }
  per_triangle(state, base.num_triangles(), changed);
}

// Smoothing sweeps include building the stars (once per sweep).
void BM_LaplaceGaussSeidel(benchmark::State& state) {
  run(state, [](PlaneData& d) { return laplace_gauss_seidel(d, build_topology(d)); });
}
void BM_LaplaceJacobi(benchmark::State& state) {
  run(state, [](PlaneData& d) { return laplace_jacobi(d, 0.5); });
}
void BM_OptimizeSweep(benchmark::State& state) {
  run(state, [](PlaneData& d) {
    const PlaneTopology topo = build_topology(d);
    const std::vector<double> h(size_t(d.num_points()), kH);
    return optimize_points(d, topo, h, FunctionalOptions{ShapeTerm::ScaleFree, 1, 0.2});
  });
}
void BM_SwapAngleSweep(benchmark::State& state) {
  run(state, [](PlaneData& d) {
    PlaneTopology topo = build_topology(d);
    return swap_angle_pass(d, topo);
  });
}
void BM_SwapValenceSweep(benchmark::State& state) {
  run(state, [](PlaneData& d) {
    PlaneTopology topo = build_topology(d);
    return swap_valence_pass(d, topo, ideal_valence(d, topo));
  });
}
void BM_BuildTopology(benchmark::State& state) {
  run(state, [](PlaneData& d) { return (long long)build_topology(d).star.size(); });
}
void BM_ImprovePlane(benchmark::State& state) {
  const mg::Mesh& base = grid();
  long long changed = 0;
  for (auto _ : state) {
    state.PauseTiming();
    mg::Mesh m = base;
    state.ResumeTiming();
    const auto st = improve_plane(m, [](double, double) { return kH; });
    changed = st.moves + st.swaps;
  }
  per_triangle(state, base.num_triangles(), changed);
}

BENCHMARK(BM_BuildTopology)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_LaplaceGaussSeidel)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_LaplaceJacobi)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_OptimizeSweep)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SwapAngleSweep)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SwapValenceSweep)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ImprovePlane)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
