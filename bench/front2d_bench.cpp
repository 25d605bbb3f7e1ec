// The plane advancing front alone (issue 3, "Benchmarks"): triangles per
// second on the unit square at h giving about 10k, 100k and 1M triangles.
// The time per triangle should stay nearly flat from 10k to 1M (the
// environment comes from a search tree, not a scan of the front).
// Run: build/bench/front2d_bench
#include <benchmark/benchmark.h>

#include <cmath>
#include <functional>
#include <vector>

#include "front2d/mesher2d.h"
#include "improve/plane_improve.h"

namespace {

using mg::front2d::Input;

// The unit square's boundary cut into pieces of length ~h, ccw.
Input square(double h) {
  Input in;
  const int n = static_cast<int>(std::lround(1.0 / h));
  const double corner[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  for (int side = 0; side < 4; ++side) {
    const double* a = corner[side];
    const double* b = corner[(side + 1) % 4];
    for (int k = 0; k < n; ++k) {
      in.xy.push_back(a[0] + (b[0] - a[0]) * k / n);
      in.xy.push_back(a[1] + (b[1] - a[1]) * k / n);
    }
  }
  const int np = 4 * n;
  for (int p = 0; p < np; ++p) {
    in.segments.push_back(p);
    in.segments.push_back((p + 1) % np);
  }
  return in;
}

void BM_FrontSquare(benchmark::State& state) {
  // About 2.31 / h^2 triangles (equilateral area 0.433 h^2) on the unit square.
  const double target = static_cast<double>(state.range(0));
  const double h = std::sqrt(2.31 / target);
  const Input in = square(h);
  const auto size = [h](double, double) { return h; };
  long long triangles = 0;
  for (auto _ : state) {
    const auto res = mg::front2d::mesh_domain(in, size);
    if (!res.ok) state.SkipWithError(res.error.c_str());
    triangles = static_cast<long long>(res.triangles.size() / 3);
    benchmark::DoNotOptimize(res.triangles.data());
  }
  state.counters["triangles"] = static_cast<double>(triangles);
  state.counters["tri_per_s"] = benchmark::Counter(static_cast<double>(triangles),
                                                   benchmark::Counter::kIsIterationInvariantRate);
  state.counters["ns_per_tri"] = benchmark::Counter(
      static_cast<double>(triangles) * 1e-9,
      benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_FrontSquare)->Arg(10000)->Arg(100000)->Arg(1000000)->Unit(benchmark::kMillisecond);

// The front plus the default 2D improvement (3 sweeps of swaps, smoothing,
// functional optimisation and min-angle polishing, section 7).
void BM_FrontImproveSquare(benchmark::State& state) {
  const double target = static_cast<double>(state.range(0));
  const double h = std::sqrt(2.31 / target);
  const Input in = square(h);
  const std::function<double(double, double)> size = [h](double, double) { return h; };
  long long triangles = 0;
  for (auto _ : state) {
    const auto res = mg::front2d::mesh_domain(in, size);
    if (!res.ok) state.SkipWithError(res.error.c_str());
    mg::Mesh m = mg::front2d::to_mesh(in, res);
    mg::improve::improve_plane(m, size, mg::improve::PlaneImproveOptions{});
    triangles = static_cast<long long>(res.triangles.size() / 3);
    benchmark::DoNotOptimize(m);
  }
  state.counters["triangles"] = static_cast<double>(triangles);
  state.counters["tri_per_s"] = benchmark::Counter(static_cast<double>(triangles),
                                                   benchmark::Counter::kIsIterationInvariantRate);
  state.counters["ns_per_tri"] = benchmark::Counter(
      static_cast<double>(triangles) * 1e-9,
      benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_FrontImproveSquare)->Arg(10000)->Arg(100000)->Arg(1000000)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
