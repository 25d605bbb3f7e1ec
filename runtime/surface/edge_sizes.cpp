#include "surface/edge_sizes.h"

#include <algorithm>
#include <cmath>

#include "edges/curve.h"
#include "edges/find_edges.h"
#include "edges/subdivide.h"

namespace mg::surface {

int resubdivide_edges(const csg::Geometry& g, const size3d::SizeField3d& field, edges::EdgeSet& es) {
  const double scale = edges::geometry_scale(g);
  const edges::SizeRules& rules = field.rules();
  int changed = 0;
  for (edges::Edge& e : es.edges) {
    const csg::Surface& s1 = g.surface(e.surfaces[0]);
    const csg::Surface& s2 = g.surface(e.surfaces[1]);
    const std::vector<csg::Vec3>& c = e.curve;
    const size_t m = c.size();
    if (m < 2) continue;
    std::vector<double> piece;
    edges::curve_length(s1, s2, c, scale, &piece);
    const double limit = rules.edge_limit(e);
    const std::vector<double> kappa = edges::polyline_curvature(c);
    std::vector<double> h(m);
    for (size_t i = 0; i < m; ++i) {
      h[i] = std::min(limit, rules.curvature_h(kappa[i]));
      for (const edges::EdgeFace& f : e.faces)
        h[i] = std::min(h[i], field.h_on_face(c[i], f.surface, f.domain_in, f.domain_out));
    }
    // As edges::subdivide_edge: n = round(integral ds / h) pieces of equal
    // integral, the inner points projected onto the curve.
    std::vector<double> I(m, 0.0);
    for (size_t i = 1; i < m; ++i) I[i] = I[i - 1] + 0.5 * piece[i - 1] * (1 / h[i - 1] + 1 / h[i]);
    const double N = I[m - 1];
    long n = std::max(1L, std::lround(N));
    if (e.closed) n = std::max(3L, n);
    const size_t before = e.points.size();
    e.points.assign(1, c.front());
    e.h.assign(1, h.front());
    size_t i = 0;
    for (long k = 1; k < n; ++k) {
      const double target = N * static_cast<double>(k) / static_cast<double>(n);
      while (i + 2 < m && I[i + 1] < target) ++i;
      const double span = I[i + 1] - I[i];
      const double f = span > 0 ? std::clamp((target - I[i]) / span, 0.0, 1.0) : 0.5;
      const csg::Vec3 guess = (1 - f) * c[i] + f * c[i + 1];
      csg::Vec3 p;
      if (!edges::project_to_edge(s1, s2, guess, scale, &p)) p = guess;
      e.points.push_back(p);
      e.h.push_back((1 - f) * h[i] + f * h[i + 1]);
    }
    e.points.push_back(c.back());
    e.h.push_back(h.back());
    if (e.points.size() != before) ++changed;
  }
  return changed;
}

}  // namespace mg::surface
