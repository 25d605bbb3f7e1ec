#include "improve/plane_improve.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <string>

#include "improve/plane_data.h"
#include "improve/plane_smooth.h"

namespace mg::improve {
namespace {

// node_sizes again after moves, evaluating h only at points that moved since
// `at` (the coordinates node_h was computed at): boundary points never move,
// and many interior ones settle after the first sweep.
void refresh_node_sizes(const PlaneData& d, const PlaneTopology& topo, const PlaneSizeFunction& h,
                        std::vector<double>& node_h, std::vector<double>& at) {
  if (node_h.size() != size_t(d.num_points()) || at.size() != d.xy.size()) {
    node_h = node_sizes(d, topo, h);
    at = d.xy;
    return;
  }
  for (Index p = 0; p < d.num_points(); ++p) {
    const size_t i = 2 * size_t(p);
    if (d.xy[i] == at[i] && d.xy[i + 1] == at[i + 1]) continue;
    const Index* s = topo.star_of(p);
    double best = INFINITY;
    int last_domain = -1;
    for (Index j = 0; j < topo.star_size(p); ++j) {
      const int dom = d.domain[size_t(s[j])];
      if (dom == last_domain) continue;
      last_domain = dom;
      best = std::min(best, h(d.xy[i], d.xy[i + 1], dom));
    }
    node_h[size_t(p)] = best < INFINITY ? best : 0.0;
    at[i] = d.xy[i];
    at[i + 1] = d.xy[i + 1];
  }
}

}  // namespace

PlaneImproveStats improve_plane(Mesh& m, const PlaneSizeFunction& h, const PlaneImproveOptions& o) {
  PlaneImproveStats st;
  PlaneData d = plane_data(m);
  PlaneTopology topo = build_topology(d);
  const std::vector<int> ideal = ideal_valence(d, topo);  // boundary angles do not change
  const bool sizes = o.functional.edge_weight != 0;
  std::vector<double> node_h, node_h_at;
  if (sizes) refresh_node_sizes(d, topo, h, node_h, node_h_at);
  st.functional_before = total_functional(d, topo, node_h, o.functional);
  st.min_angle_before = min_angle(d);
  st.valence_defect_before = valence_defect(d, ideal);

  std::string seq = o.sequence;
  if (seq.empty()) {
    if (o.swap_valence) seq += 'v';
    if (o.swap_angle) seq += 'a';
    if (o.laplace) seq += 'l';
    if (o.jacobi) seq += 'j';
    if (o.optimize) seq += 'o';
    if (o.polish) seq += 'm';
  }
  bool stale = false;  // stars out of date after swaps (the neighbours are kept)
  auto swaps = [&](bool valence) {
    for (int pass = 0; pass < o.swap_passes; ++pass) {
      const long long n = valence ? swap_valence_pass(d, topo, ideal, o.swap) : swap_angle_pass(d, topo);
      st.swaps += n;
      stale |= n > 0;
      if (n == 0) break;
    }
  };
  auto fresh = [&] {
    if (stale) topo = build_topology(d);
    stale = false;
  };
  for (int sweep = 0; sweep < o.sweeps; ++sweep) {
    for (char step : seq) {
      switch (step) {
        case 'v': swaps(true); break;
        case 'a': swaps(false); break;
        case 'l': fresh(); st.moves += laplace_gauss_seidel(d, topo); break;
        case 'j': st.moves += laplace_jacobi(d, o.jacobi_damping); break;  // element data only
        case 'o':
          fresh();
          if (sizes) refresh_node_sizes(d, topo, h, node_h, node_h_at);  // at the points' current places
          for (int pass = 0; pass < o.optimize_passes; ++pass) {
            const long long n = optimize_points(d, topo, node_h, o.functional);
            st.moves += n;
            if (n == 0) break;
          }
          break;
        case 'm': fresh(); st.moves += polish_min_angle(d, topo, o.polish_below); break;
        default: assert(false && "unknown improvement step");
      }
    }
    ++st.sweeps;
  }
  // Moves can leave edges that an angle swap would now improve.
  if (o.sequence.empty() && o.sweeps > 0 && o.swap_angle) swaps(false);
  topo = build_topology(d);
  if (sizes) refresh_node_sizes(d, topo, h, node_h, node_h_at);
  st.functional_after = total_functional(d, topo, node_h, o.functional);
  st.min_angle_after = min_angle(d);
  st.valence_defect_after = valence_defect(d, ideal);
  write_back(d, m);
  return st;
}

PlaneImproveStats improve_plane(Mesh& m, const std::function<double(double, double)>& h,
                                const PlaneImproveOptions& o) {
  return improve_plane(m, [&h](double x, double y, int) { return h(x, y); }, o);
}

}  // namespace mg::improve
