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
    std::vector<csg::Vec3> c = e.curve;
    size_t m = c.size();
    if (m < 2) continue;
    std::vector<double> piece;
    edges::curve_length(s1, s2, c, scale, &piece);
    const double limit = rules.edge_limit(e);
    std::vector<double> kappa = edges::polyline_curvature(c);
    auto h_at = [&](const csg::Vec3& x, double k) {
      double v = std::min(limit, rules.curvature_h(k));
      for (const edges::EdgeFace& f : e.faces) v = std::min(v, field.h_on_face(x, f.surface, f.domain_in, f.domain_out));
      return v;
    };
    // Towards a singular entity h falls by orders of magnitude along one
    // polyline piece: the pieces are split (linearly; the points are
    // projected below) to about half the smaller h at their ends, so that
    // the integral sees the grading and the points follow it.
    if (field.has_singular()) {
      std::vector<csg::Vec3> nc{c[0]};
      std::vector<double> np, nk{kappa[0]};
      for (size_t i = 0; i + 1 < m; ++i) {
        const double hmin = std::min(h_at(c[i], kappa[i]), h_at(c[i + 1], kappa[i + 1]));
        const long k = std::clamp(static_cast<long>(std::ceil(2 * piece[i] / hmin)), 1L, 100000L);
        for (long j = 1; j <= k; ++j) {
          const double f = static_cast<double>(j) / static_cast<double>(k);
          nc.push_back((1 - f) * c[i] + f * c[i + 1]);
          nk.push_back((1 - f) * kappa[i] + f * kappa[i + 1]);
          np.push_back(piece[i] / static_cast<double>(k));
        }
      }
      nc.back() = c[m - 1];
      c.swap(nc);
      piece.swap(np);
      kappa.swap(nk);
      m = c.size();
    }
    std::vector<double> h(m);
    for (size_t i = 0; i < m; ++i) h[i] = h_at(c[i], kappa[i]);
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
