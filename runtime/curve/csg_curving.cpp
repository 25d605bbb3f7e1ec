#include "curve/csg_curving.h"

#include <cmath>
#include <vector>

#include "edges/curve.h"
#include "surface/faces.h"

namespace mg::curve {
namespace {

// What a mid node lies on: nothing (an interior edge), one surface, or the
// curve of two.
struct Support {
  int s1 = -1, s2 = -1;
};

csg::Vec3 eig(const Vec3& x) { return csg::Vec3(x[0], x[1], x[2]); }

}  // namespace

SecondOrder curve_csg_mesh(const csg::Geometry& g, const edges::EdgeSet& es, const Mesh& m, CurveStats& st,
                           double min_ratio) {
  SecondOrder so = make_second_order(m);
  const Index np = m.num_points();
  st.mid_nodes = so.num_nodes();
  std::vector<Support> on(so.nodes.size());
  // Edge segments first: their nodes belong to the geometric edge's curve.
  for (Index i = 0; i < m.num_segments(); ++i) {
    const int e = m.segment(i).index;
    if (e < 0 || e >= static_cast<int>(es.edges.size())) continue;
    on[size_t(so.segment[size_t(i)] - np)] = {es.edges[size_t(e)].surfaces[0], es.edges[size_t(e)].surfaces[1]};
  }
  std::vector<char> edge_node(so.nodes.size(), 0);
  for (size_t k = 0; k < on.size(); ++k) edge_node[k] = on[k].s2 >= 0;
  for (Index t = 0; t < m.num_triangles(); ++t) {
    const Triangle& tri = m.triangle(t);
    if (tri.face < 0) continue;
    const int s = m.face_descriptor(tri.face).surface;
    for (Index id : so.triangle[size_t(t)]) {
      Support& p = on[size_t(id - np)];
      if (edge_node[size_t(id - np)]) continue;
      if (p.s1 < 0) p.s1 = s;
      else if (p.s1 != s && p.s2 < 0) p.s2 = s;  // between faces of two surfaces but no segment: their curve
    }
  }

  const auto bb = m.bounding_box();
  const double scale = std::hypot(bb[1][0] - bb[0][0], bb[1][1] - bb[0][1], bb[1][2] - bb[0][2]);
  for (size_t k = 0; k < on.size(); ++k) {
    const Support& p = on[k];
    if (p.s1 < 0) continue;
    const Vec3 a = m.point(so.ends[k][0]), b = m.point(so.ends[k][1]);
    const double len = std::hypot(b[0] - a[0], b[1] - a[1], b[2] - a[2]);
    const csg::Vec3 mid = eig(so.nodes[k]);
    csg::Vec3 x = mid;
    bool ok;
    if (p.s2 < 0) {
      ok = surface::project_to_surface(g.surface(p.s1), x, 1e-14 * scale);
    } else {
      csg::Vec3 y;
      ok = edges::project_to_edge(g.surface(p.s1), g.surface(p.s2), mid, scale, &y);
      x = y;
    }
    // The chord's sag is h^2 / (8 R) with R >= h / 2 by the curvature
    // rules: a node half an edge away from its midpoint is a wrong branch.
    ok = ok && x.allFinite() && (x - mid).norm() <= 0.5 * len;
    if (!ok) {
      ++st.projection_failures;
      continue;
    }
    so.nodes[k] = {x[0], x[1], x[2]};
    ++(p.s2 < 0 ? st.on_surface : st.on_edge);
  }
  repair_folds(m, so, st, min_ratio);
  return so;
}

}  // namespace mg::curve
