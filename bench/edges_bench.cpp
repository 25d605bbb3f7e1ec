// Edge stage benchmarks on the paper's examples (section 5.3, with the
// paper's h): the edges alone (ports, curve following, subdivision) and
// the whole special-point plus edge stage.
#include <benchmark/benchmark.h>

#include <string>

#include "csg/parse.h"
#include "csg/special_points.h"
#include "edges/find_edges.h"

using namespace mg;

namespace {

const char* kFiles[] = {"p1_cylsphere.geo", "p2_tool.geo", "p3_cubespheres.geo"};
const double kH[] = {25, 20, 8};  // the paper's h for each example

const csg::Geometry& example(int i) {
  static csg::Geometry g[3] = {
      csg::parse_file(std::string(MESHER_SOURCE_DIR) + "/examples/csg/" + kFiles[0]),
      csg::parse_file(std::string(MESHER_SOURCE_DIR) + "/examples/csg/" + kFiles[1]),
      csg::parse_file(std::string(MESHER_SOURCE_DIR) + "/examples/csg/" + kFiles[2])};
  return g[i];
}

void BM_EdgesOnly(benchmark::State& st) {
  const int i = static_cast<int>(st.range(0));
  const csg::Geometry& g = example(i);
  const csg::SpecialPoints sp = csg::find_special_points(g);
  edges::EdgeOptions o;
  o.maxh = kH[i];
  for (auto _ : st) {
    edges::EdgeSet es = edges::find_edges(g, sp, o);
    benchmark::DoNotOptimize(es.edges.data());
  }
  st.SetLabel(kFiles[i]);
}
BENCHMARK(BM_EdgesOnly)->DenseRange(0, 2)->Unit(benchmark::kMillisecond);

void BM_SpecialPointsAndEdges(benchmark::State& st) {
  const int i = static_cast<int>(st.range(0));
  const csg::Geometry& g = example(i);
  edges::EdgeOptions o;
  o.maxh = kH[i];
  for (auto _ : st) {
    const csg::SpecialPoints sp = csg::find_special_points(g);
    edges::EdgeSet es = edges::find_edges(g, sp, o);
    benchmark::DoNotOptimize(es.edges.data());
  }
  st.SetLabel(kFiles[i]);
}
BENCHMARK(BM_SpecialPointsAndEdges)->DenseRange(0, 2)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
