// The surface improvement steps (issue 5, section 7 on surfaces): one pass
// of each on a perturbed icosphere of 20480 triangles (5 subdivisions of
// the icosahedron; points moved by up to 0.3 of the mean edge in the
// tangent plane and projected back), and the whole default improvement
// (3 sweeps). Each iteration starts from a fresh copy of the same mesh (not
// timed). The projector is the exact one of the sphere (a normalisation),
// so the cost shown is the improver's own, not a Newton iteration's.
// Run: build/bench/surface_improve_bench
#include <benchmark/benchmark.h>

#include "../tests/improve/surface_test_meshes.h"
#include "improve/surface_data.h"
#include "improve/surface_improve.h"
#include "improve/surface_smooth.h"
#include "improve/surface_swap.h"

namespace {

using namespace mg::improve;

const FaceProjector& projector() {
  static const FaceProjector p = test::sphere_projector(1.0);
  return p;
}

const mg::Mesh& sphere() {
  static const mg::Mesh m = [] {
    mg::Mesh s = test::icosphere(5);
    test::perturb(s, {}, projector(), 0.3 * test::mean_edge(s), 1);
    return s;
  }();
  return m;
}

double h() {
  static const double v = test::mean_edge(sphere());
  return v;
}

void set_counters(benchmark::State& state) {
  state.counters["triangles/s"] =
      benchmark::Counter(double(sphere().num_triangles()), benchmark::Counter::kIsIterationInvariantRate);
}

template <class Step>
void run_step(benchmark::State& state, Step&& step) {
  const SurfaceData d0 = surface_data(sphere(), {}, projector());
  const SurfaceTopology t0 = build_surface_topology(d0);
  const SurfaceValence v0 = surface_valence(d0);
  for (auto _ : state) {
    state.PauseTiming();
    SurfaceData d = d0;
    SurfaceTopology topo = t0;
    SurfaceValence val = v0;
    state.ResumeTiming();
    benchmark::DoNotOptimize(step(d, topo, val));
  }
  set_counters(state);
}

void BM_Topology(benchmark::State& state) {
  const SurfaceData d = surface_data(sphere(), {}, projector());
  for (auto _ : state) benchmark::DoNotOptimize(build_surface_topology(d));
  set_counters(state);
}

void BM_OptimizeSweep(benchmark::State& state) {
  const SurfaceData d0 = surface_data(sphere(), {}, projector());
  const std::vector<double> node_h = surface_node_sizes(d0, [](const mg::Vec3&) { return h(); });
  const FunctionalOptions fo{ShapeTerm::ScaleFree, 1.0, 0.3};
  run_step(state, [&](SurfaceData& d, SurfaceTopology& topo, SurfaceValence&) {
    return surface_optimize(d, topo, node_h, fo, {projector(), 0.8});
  });
}

void BM_LaplaceSweep(benchmark::State& state) {
  run_step(state, [&](SurfaceData& d, SurfaceTopology& topo, SurfaceValence&) {
    return surface_laplace(d, topo, {projector(), 0.8});
  });
}

void BM_PolishSweep(benchmark::State& state) {
  run_step(state, [&](SurfaceData& d, SurfaceTopology& topo, SurfaceValence&) {
    return surface_polish(d, topo, 34.0, {projector(), 0.8});
  });
}

const SurfaceSwapRules& rules() {
  static const SurfaceSwapRules r{0.1, 0.8, std::sin(25 * M_PI / 180), std::sin(20 * M_PI / 180)};
  return r;
}

void BM_AngleSwapSweep(benchmark::State& state) {
  run_step(state, [&](SurfaceData& d, SurfaceTopology& topo, SurfaceValence& val) {
    return surface_swap_angle_pass(d, topo, val, rules());
  });
}

void BM_ValenceSwapSweep(benchmark::State& state) {
  run_step(state, [&](SurfaceData& d, SurfaceTopology& topo, SurfaceValence& val) {
    return surface_swap_valence_pass(d, topo, val, rules());
  });
}

void BM_ImproveSurfaceDefault(benchmark::State& state) {
  for (auto _ : state) {
    state.PauseTiming();
    mg::Mesh m = sphere();
    state.ResumeTiming();
    benchmark::DoNotOptimize(improve_surface(m, {}, projector(), [](const mg::Vec3&) { return h(); }));
  }
  set_counters(state);
}

BENCHMARK(BM_Topology)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_OptimizeSweep)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_LaplaceSweep)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PolishSweep)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_AngleSwapSweep)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ValenceSwapSweep)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ImproveSurfaceDefault)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
