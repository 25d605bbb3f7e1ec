#include "improve/plane_improve.h"

#include "improve/plane_data.h"
#include "improve/plane_smooth.h"

namespace mg::improve {

PlaneImproveStats improve_plane(Mesh& m, const PlaneSizeFunction& h, const PlaneImproveOptions& o) {
  PlaneImproveStats st;
  PlaneData d = plane_data(m);
  PlaneTopology topo = build_topology(d);
  const std::vector<int> ideal = ideal_valence(d, topo);  // boundary angles do not change
  const bool sizes = o.functional.edge_weight != 0;
  std::vector<double> node_h = sizes ? node_sizes(d, topo, h) : std::vector<double>();
  st.functional_before = total_functional(d, topo, node_h, o.functional);
  st.min_angle_before = min_angle(d);
  st.valence_defect_before = valence_defect(d, ideal);

  for (int sweep = 0; sweep < o.sweeps; ++sweep) {
    if (o.swap_valence)
      for (int pass = 0; pass < o.swap_passes; ++pass) {
        const long long n = swap_valence_pass(d, topo, ideal, o.swap);
        st.swaps += n;
        if (n == 0) break;
      }
    if (o.swap_angle)
      for (int pass = 0; pass < o.swap_passes; ++pass) {
        const long long n = swap_angle_pass(d, topo);
        st.swaps += n;
        if (n == 0) break;
      }
    topo = build_topology(d);  // stars are stale after swaps
    if (o.laplace) st.moves += laplace_gauss_seidel(d, topo);
    if (o.jacobi) st.moves += laplace_jacobi(d, o.jacobi_damping);
    if (o.optimize) {
      if (sizes) node_h = node_sizes(d, topo, h);  // at the points' current places
      for (int pass = 0; pass < o.optimize_passes; ++pass) {
        const long long n = optimize_points(d, topo, node_h, o.functional);
        st.moves += n;
        if (n == 0) break;
      }
    }
    ++st.sweeps;
  }
  if (o.sweeps > 0 && o.swap_angle)
    for (int pass = 0; pass < o.swap_passes; ++pass) {
      const long long n = swap_angle_pass(d, topo);
      st.swaps += n;
      if (n == 0) break;
    }
  topo = build_topology(d);
  if (sizes) node_h = node_sizes(d, topo, h);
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
