// CSG stage benchmarks on the paper's examples (section 5.3): point
// classification, box localization, crosspoint and extremal-point search.
#include <benchmark/benchmark.h>

#include <random>
#include <string>

#include "csg/localize.h"
#include "csg/parse.h"
#include "csg/special_points.h"

using namespace mg::csg;

namespace {

const char* kFiles[] = {"p1_cylsphere.geo", "p2_tool.geo", "p3_cubespheres.geo"};

const Geometry& example(int i) {
  static Geometry g[3] = {
      parse_file(std::string(MESHER_SOURCE_DIR) + "/examples/csg/" + kFiles[0]),
      parse_file(std::string(MESHER_SOURCE_DIR) + "/examples/csg/" + kFiles[1]),
      parse_file(std::string(MESHER_SOURCE_DIR) + "/examples/csg/" + kFiles[2])};
  return g[i];
}

std::vector<Vec3> points_in(const Box& b, int n) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<Vec3> p(n);
  for (auto& x : p)
    for (int k = 0; k < 3; ++k) x[k] = b.lo[k] + u(rng) * (b.hi[k] - b.lo[k]);
  return p;
}

void BM_PointClassification(benchmark::State& st) {
  const Geometry& g = example(static_cast<int>(st.range(0)));
  const TopLevelObject& t = g.tlos[0];
  auto pts = points_in(t.bbox, 1024);
  size_t i = 0;
  for (auto _ : st) {
    benchmark::DoNotOptimize(classify(g, t.node, pts[i++ & 1023], 1e-6 * t.bbox.diameter()));
  }
  st.SetLabel(kFiles[st.range(0)]);
}
BENCHMARK(BM_PointClassification)->DenseRange(0, 2);

void BM_BoxLocalization(benchmark::State& st) {
  const Geometry& g = example(static_cast<int>(st.range(0)));
  const TopLevelObject& t = g.tlos[0];
  auto pts = points_in(t.bbox, 1024);
  double r = 0.02 * t.bbox.diameter();
  size_t i = 0;
  for (auto _ : st) {
    LocalModel m = localize(g, g.nodes, t.node, Box::around(pts[i++ & 1023], r));
    benchmark::DoNotOptimize(m.root);
  }
  st.SetLabel(kFiles[st.range(0)]);
}
BENCHMARK(BM_BoxLocalization)->DenseRange(0, 2);

void BM_Crosspoints(benchmark::State& st) {
  const Geometry& g = example(static_cast<int>(st.range(0)));
  for (auto _ : st) benchmark::DoNotOptimize(find_crosspoints(g, 0, {}, nullptr).size());
  st.SetLabel(kFiles[st.range(0)]);
}
BENCHMARK(BM_Crosspoints)->DenseRange(0, 2)->Unit(benchmark::kMillisecond);

void BM_ExtremalPoints(benchmark::State& st) {
  const Geometry& g = example(static_cast<int>(st.range(0)));
  for (auto _ : st) benchmark::DoNotOptimize(find_extremal_points(g, 0, {}, nullptr).size());
  st.SetLabel(kFiles[st.range(0)]);
}
BENCHMARK(BM_ExtremalPoints)->DenseRange(0, 2)->Unit(benchmark::kMillisecond);

void BM_AllSpecialPoints(benchmark::State& st) {
  const Geometry& g = example(static_cast<int>(st.range(0)));
  for (auto _ : st) benchmark::DoNotOptimize(find_special_points(g).points.size());
  st.SetLabel(kFiles[st.range(0)]);
}
BENCHMARK(BM_AllSpecialPoints)->DenseRange(0, 2)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
