// Surface-stage benchmarks (issue 5): triangles per second of the front in
// tangent planes (mesh_surfaces with and without the improvement) on the
// paper's examples at the paper's h and on a sphere of radius 1 at about
// 10k and 100k triangles. Special points and edges are computed once
// outside the timed loop.
#include <benchmark/benchmark.h>

#include <cmath>
#include <string>

#include "csg/parse.h"
#include "csg/special_points.h"
#include "edges/find_edges.h"
#include "surface/mesh_surfaces.h"

using namespace mg;

namespace {

struct Case {
  const char* name;
  double h;
};
// The paper's examples with the paper's h; the sphere's h for ~10k and
// ~100k triangles (area 4 pi over (sqrt 3 / 4) h^2).
const Case kCases[] = {{"p1_cylsphere.geo", 25}, {"p2_tool.geo", 20}, {"p3_cubespheres.geo", 8},
                       {"sphere", 0.054},        {"sphere", 0.017}};

struct Prepared {
  csg::Geometry g;
  edges::EdgeSet es;
};

const Prepared& prepared(int i) {
  static Prepared p[5];
  static bool done[5] = {};
  if (!done[i]) {
    const Case& c = kCases[i];
    p[i].g = std::string(c.name) == "sphere"
                 ? csg::parse_string("algebraic3d\nsolid s = sphere (0, 0, 0; 1);\ntlo s;\n", "sphere.geo")
                 : csg::parse_file(std::string(MESHER_SOURCE_DIR) + "/examples/csg/" + c.name);
    const csg::SpecialPoints sp = csg::find_special_points(p[i].g);
    edges::EdgeOptions eo;
    eo.maxh = c.h;
    p[i].es = edges::find_edges(p[i].g, sp, eo);
    done[i] = true;
  }
  return p[i];
}

void run(benchmark::State& st, int optimize) {
  const int i = static_cast<int>(st.range(0));
  const Prepared& p = prepared(i);
  surface::SurfaceOptions so;
  so.maxh = kCases[i].h;
  so.optimize_steps = optimize;
  long long tris = 0;
  double min_angle = 0;
  surface::SurfaceStats stats;
  for (auto _ : st) {
    surface::SurfaceResult r = surface::mesh_surfaces(p.g, p.es, so);
    if (!r.ok) st.SkipWithError(r.error.c_str());
    tris = r.mesh.num_triangles();
    min_angle = r.stats.min_angle;
    stats = r.stats;
    benchmark::DoNotOptimize(r.mesh.triangles().data());
  }
  st.counters["triangles"] = static_cast<double>(tris);
  st.counters["min_angle"] = min_angle;
  // Search-tree nodes visited and front segments gathered per front step.
  st.counters["visits_per_step"] = static_cast<double>(stats.tree_visits) / std::max(1LL, stats.steps);
  st.counters["gathered_per_step"] = static_cast<double>(stats.gathered) / std::max(1LL, stats.steps);
  st.counters["triangles_per_s"] =
      benchmark::Counter(static_cast<double>(tris), benchmark::Counter::kIsIterationInvariantRate);
  st.SetLabel(std::string(kCases[i].name) + " h=" + std::to_string(kCases[i].h));
}

void BM_SurfaceFront(benchmark::State& st) { run(st, 0); }
void BM_SurfaceWithImprove(benchmark::State& st) { run(st, 3); }
BENCHMARK(BM_SurfaceFront)->DenseRange(0, 4)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SurfaceWithImprove)->DenseRange(0, 4)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
