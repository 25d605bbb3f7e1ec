#include "curve/plane_curving.h"

#include <cassert>

namespace mg::curve {

SecondOrder curve_plane_mesh(const Mesh& m, const std::vector<SegmentOnCurve>& segments, CurveStats& st,
                             double min_ratio) {
  assert(segments.size() == size_t(m.num_segments()));
  SecondOrder so = make_second_order(m);
  st.mid_nodes = so.num_nodes();
  const Index np = m.num_points();
  for (Index i = 0; i < m.num_segments(); ++i) {
    const SegmentOnCurve& c = segments[size_t(i)];
    // Lines stay exact midpoints (no rounding of the parametrisation).
    if (!c.curve || c.curve->kind() == geom2d::CurveKind::Line) continue;
    const double s0 = c.curve->length(0, c.t0), s1 = c.curve->length(0, c.t1);
    const geom2d::Vec2 x = c.curve->eval(c.curve->param_at_length(0.5 * (s0 + s1)));
    so.nodes[size_t(so.segment[size_t(i)] - np)] = {x.x(), x.y(), 0.0};
    ++st.on_surface;
  }
  repair_folds(m, so, st, min_ratio);
  return so;
}

}  // namespace mg::curve
