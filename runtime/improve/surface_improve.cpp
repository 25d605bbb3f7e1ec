#include "improve/surface_improve.h"

#include <cassert>
#include <cmath>

#include "improve/surface_data.h"
#include "improve/surface_smooth.h"
#include "improve/surface_swap.h"

namespace mg::improve {

SurfaceImproveStats improve_surface(Mesh& m, const std::vector<char>& fixed, const FaceProjector& project,
                                    const SizeAt& h, const SurfaceImproveOptions& o) {
  SurfaceImproveStats st;
  SurfaceTopology topo;
  SurfaceData d = surface_data(m, fixed, project, &topo);
  SurfaceValence val = surface_valence(d, topo);  // ideal counts from the input's angles
  const bool sizes = o.functional.edge_weight != 0;
  std::vector<double> node_h = sizes ? surface_node_sizes(d, h) : std::vector<double>();
  st.functional_before = surface_functional(d, topo, node_h, o.functional);
  st.min_angle_before = surface_min_angle(d);
  st.min_normal_cos_before = surface_min_normal_cos(d);
  st.valence_defect_before = valence_defect(val);

  const SurfaceSwapRules rules{o.max_swap_gap, o.min_normal_cos,
                               std::sin(std::min(o.valence_angle_floor, 60.0) * M_PI / 180.0),
                               std::sin(std::min(o.angle_swap_valence_guard, 60.0) * M_PI / 180.0)};
  const SurfaceMoveContext ctx{project, o.min_normal_cos, o.threads};

  std::string seq = o.sequence;
  if (seq.empty()) {
    if (o.swap && o.swap_valence) seq += 'v';
    if (o.swap && o.swap_angle) seq += 'a';
    if (o.smooth && o.laplace) seq += 'l';
    if (o.smooth && o.optimize) seq += 'o';
    if (o.smooth && o.polish) seq += 'm';
  }
  bool stale = false;  // stars out of date after swaps (neighbours are kept)
  auto swaps = [&](bool valence) {
    for (int pass = 0; pass < o.swap_passes; ++pass) {
      const long long n = valence ? surface_swap_valence_pass(d, topo, val, rules) : surface_swap_angle_pass(d, topo, val, rules);
      st.swaps += n;
      stale |= n > 0;
      if (n == 0) break;
    }
  };
  auto fresh = [&] {
    if (stale) rebuild_stars(d, topo);
    stale = false;
  };
  for (int sweep = 0; sweep < o.sweeps; ++sweep) {
    for (char step : seq) {
      switch (step) {
        case 'v': swaps(true); break;
        case 'a': swaps(false); break;
        case 'l': fresh(); st.moves += surface_laplace(d, topo, ctx); break;
        case 'o':
          fresh();
          if (sizes) node_h = surface_node_sizes(d, h);  // at the points' current places
          st.moves += surface_optimize(d, topo, node_h, o.functional, ctx);
          break;
        case 'm': fresh(); st.moves += surface_polish(d, topo, o.polish_below, ctx); break;
        default: assert(false && "unknown surface improvement step");
      }
    }
    ++st.sweeps;
  }
  // Moves can leave edges that an angle swap would now improve.
  if (o.sequence.empty() && o.sweeps > 0 && o.swap && o.swap_angle) swaps(false);
  if (sizes) node_h = surface_node_sizes(d, h);
  rebuild_stars(d, topo);
  st.functional_after = surface_functional(d, topo, node_h, o.functional);
  st.min_angle_after = surface_min_angle(d);
  st.min_normal_cos_after = surface_min_normal_cos(d);
  st.valence_defect_after = valence_defect(val);
  write_back(d, m);
  return st;
}

}  // namespace mg::improve
