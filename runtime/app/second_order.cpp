#include "app/second_order.h"

#include <cstdio>

#include "app/progress.h"

namespace mg::app {

std::string check_second_order(const Mesh& m, const SecondOrder& so) {
  const double lo = curve::min_jacobian_ratio(m, so);
  if (lo > 0) return "";
  char b[160];
  std::snprintf(b, sizeof b, "a curved element has a Jacobian determinant ratio %.3g <= 0", lo);
  return b;
}

std::string csg_second_order_stage(const Options& o, const csg::Geometry& g, const edges::EdgeSet& es, const Mesh& m,
                                   StageTimes& times, Report& rep, SecondOrder& so, curve::CurveStats& cs) {
  if (o.order != 2) return "";
  Progress curving("second order", o, "mid nodes", &times);
  so = curve::curve_csg_mesh(g, es, m, cs);
  const std::string bad = check_second_order(m, so);
  if (!bad.empty()) {
    curving.fail();
    return bad;
  }
  curving.done(cs.mid_nodes);
  report_second_order(cs, rep);
  return "";
}

std::string second_order_text(const Mesh& m, const curve::CurveStats& st) {
  const bool three_d = m.dim() == 3;
  char b[700], pulled[200];
  if (three_d)
    std::snprintf(pulled, sizeof pulled, "%lld tets and %lld surface triangles", st.corrected_tets,
                  st.corrected_triangles);
  else
    std::snprintf(pulled, sizeof pulled, "%lld triangles", st.corrected_triangles);
  std::snprintf(b, sizeof b,
                "  second order: %lld nodes, %lld of them mid-edge (%lld on %s, %lld on edges, %lld projections "
                "failed)\n"
                "  pulled back to keep the Jacobian positive: %s (%lld of them left straight, %lld mid nodes "
                "moved); min Jacobian ratio %.3f\n"
                "  curved %s %.10g\n",
                static_cast<long long>(m.num_points()) + st.mid_nodes, st.mid_nodes, st.on_surface,
                three_d ? "surfaces" : "curves", st.on_edge, st.projection_failures, pulled, st.straightened(),
                st.pulled_back_nodes, st.min_jacobian_ratio, three_d ? "volume" : "area", st.volume);
  return b;
}

}  // namespace mg::app
