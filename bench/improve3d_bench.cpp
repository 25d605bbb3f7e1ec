// The 3D improvement steps (issue 6, section 7): one smoothing sweep
// (Gauss-Seidel and Jacobi) and one swap pass on a perturbed Kuhn lattice of
// about 100k tets (26^3 cubes x 6 = 105456 tets, interior points moved by up
// to 0.35 h, 200 tets flattened on purpose), time per tet; the whole
// default improvement (3 sweeps) last. Each iteration starts from a fresh
// copy of the same mesh (the copy is not timed).
// Run: build/bench/improve3d_bench
#include <benchmark/benchmark.h>

#include "../tests/improve/volume_meshes.h"
#include "improve/volume_improve.h"

namespace {

using namespace mg::improve;

constexpr int kN = 26;
constexpr double kH = 1.0 / kN;

const mg::Mesh& lattice() {
  static const mg::Mesh m = test::with_flat_tets(test::perturbed(test::kuhn_lattice(kN), 0.35 * kH, 1), 200, 0.9, 1);
  return m;
}

void per_tet(benchmark::State& state, long long tets, long long changed) {
  state.counters["tets"] = double(tets);
  state.counters["changed"] = double(changed);
  state.counters["tets_per_s"] = benchmark::Counter(double(tets), benchmark::Counter::kIsIterationInvariantRate);
  state.counters["ns_per_tet"] = benchmark::Counter(
      double(tets) * 1e-9, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

template <class Step>
void run(benchmark::State& state, Step step) {
  const VolumeData base = volume_data(lattice());
  long long changed = 0;
  for (auto _ : state) {
    state.PauseTiming();
    VolumeData d = base;
    state.ResumeTiming();
    changed = step(d);
    benchmark::DoNotOptimize(d.xyz.data());
  }
  per_tet(state, base.num_tets(), changed);
}

const auto kSize = [](const mg::Vec3&) { return kH; };

// Smoothing sweeps include the sizes at the points (once per sweep).
void BM_GaussSeidelSweep(benchmark::State& state) {
  run(state, [](VolumeData& d) { return smooth_gauss_seidel(d, node_sizes(d, kSize), VolumeSmoothOptions{}); });
}
void BM_JacobiSweep(benchmark::State& state) {
  run(state, [](VolumeData& d) { return smooth_jacobi(d, node_sizes(d, kSize), VolumeSmoothOptions{}); });
}
// One swap pass over the tets below the default measure 0.6, and over all.
void BM_SwapPass(benchmark::State& state) {
  run(state, [](VolumeData& d) { return swap_pass(d, VolumeSwapOptions{}).total(); });
}
void BM_SwapPassAllTets(benchmark::State& state) {
  run(state, [](VolumeData& d) {
    VolumeSwapOptions o;
    o.work_below = 1;
    return swap_pass(d, o).total();
  });
}
void BM_BuildData(benchmark::State& state) {
  const mg::Mesh& m = lattice();
  for (auto _ : state) benchmark::DoNotOptimize(volume_data(m).star.data());
  per_tet(state, m.num_tets(), 0);
}
void BM_ImproveVolume(benchmark::State& state) {
  const mg::Mesh& base = lattice();
  long long changed = 0;
  for (auto _ : state) {
    state.PauseTiming();
    mg::Mesh m = base;
    state.ResumeTiming();
    const auto st = improve_volume(m, kSize);
    changed = st.moves + st.swaps23 + st.swaps32 + st.edge_removals;
  }
  per_tet(state, base.num_tets(), changed);
}

// The same in parts (volume_improve_split.h): Arg = regions, on one
// thread, so the CPU time shows what the split costs on top of the work.
void BM_ImproveVolumeRegions(benchmark::State& state) {
  const mg::Mesh& base = lattice();
  VolumeImproveOptions o;
  o.regions = int(state.range(0));
  long long changed = 0;
  for (auto _ : state) {
    state.PauseTiming();
    mg::Mesh m = base;
    state.ResumeTiming();
    const auto st = improve_volume(m, kSize, o);
    changed = st.moves + st.swaps23 + st.swaps32 + st.edge_removals;
  }
  per_tet(state, base.num_tets(), changed);
}

BENCHMARK(BM_BuildData)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_GaussSeidelSweep)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_JacobiSweep)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SwapPass)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SwapPassAllTets)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ImproveVolume)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_ImproveVolumeRegions)->Arg(1)->Arg(2)->Arg(4)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
