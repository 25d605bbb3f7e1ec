#include "surface/edge_sizes.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "edges/curve.h"
#include "edges/find_edges.h"
#include "edges/subdivide.h"

namespace mg::surface {

bool on_edge_polyline(const csg::Surface& s1, const csg::Surface& s2, const std::vector<csg::Vec3>& c,
                      const csg::Vec3& p, double scale, size_t* piece, double* t) {
  // On both surfaces (to rounding of the file's decimals)...
  const double tol = 1e-9 * scale;
  for (const csg::Surface* s : {&s1, &s2}) {
    const double gn = s->gradient(p).norm();
    if (!(gn > 0) || std::abs(s->value(p)) / gn > tol) return false;
  }
  // ... and on this branch of their intersection: within a tenth of a
  // piece's length of the polyline (its chords lie within their sag of
  // the curve), strictly between the ends.
  double best = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i + 1 < c.size(); ++i) {
    const csg::Vec3 d = c[i + 1] - c[i];
    const double l2 = d.squaredNorm();
    if (!(l2 > 0)) continue;
    const double f = std::clamp((p - c[i]).dot(d) / l2, 0.0, 1.0);
    const double dist = (c[i] + f * d - p).norm();
    if (dist <= 0.1 * std::sqrt(l2) + tol && dist < best) {
      best = dist;
      *piece = i;
      *t = f;
    }
  }
  if (!std::isfinite(best)) return false;
  return (p - c.front()).norm() > tol && (p - c.back()).norm() > tol;
}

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
    // The file's points on this edge (csg::UserPoint, tlo -1) become
    // polyline vertices that the subdivision keeps (cuts).
    std::vector<size_t> cuts{0};
    for (const csg::UserPoint& up : g.points) {
      size_t at = 0;
      double f = 0;
      if (up.tlo < 0 && on_edge_polyline(s1, s2, c, up.p, scale, &at, &f)) {
        c.insert(c.begin() + static_cast<long>(at) + 1, up.p);
        kappa.insert(kappa.begin() + static_cast<long>(at) + 1, (1 - f) * kappa[at] + f * kappa[at + 1]);
        const double len = piece[at];
        piece[at] = f * len;
        piece.insert(piece.begin() + static_cast<long>(at) + 1, (1 - f) * len);
        ++m;
        for (size_t& k : cuts) k += k > at;
        cuts.push_back(at + 1);
      }
    }
    std::sort(cuts.begin(), cuts.end());
    cuts.push_back(m - 1);
    std::vector<double> h(m);
    for (size_t i = 0; i < m; ++i) h[i] = h_at(c[i], kappa[i]);
    // As edges::subdivide_edge: n = round(integral ds / h) pieces of equal
    // integral, the inner points projected onto the curve (between cuts).
    std::vector<double> I(m, 0.0);
    for (size_t i = 1; i < m; ++i) I[i] = I[i - 1] + 0.5 * piece[i - 1] * (1 / h[i - 1] + 1 / h[i]);
    const size_t before = e.points.size();
    e.points.assign(1, c.front());
    e.h.assign(1, h.front());
    for (size_t part = 0; part + 1 < cuts.size(); ++part) {
      const size_t a = cuts[part], b = cuts[part + 1];
      const double N0 = I[a], N = I[b] - I[a];
      long n = std::max(1L, std::lround(N));
      if (e.closed && cuts.size() == 2) n = std::max(3L, n);
      if (cuts.size() == 2) n = std::max(n, static_cast<long>(e.min_pieces));
      size_t i = a;
      for (long k = 1; k < n; ++k) {
        const double target = N0 + N * static_cast<double>(k) / static_cast<double>(n);
        while (i + 2 <= b && I[i + 1] < target) ++i;
        const double span = I[i + 1] - I[i];
        const double f = span > 0 ? std::clamp((target - I[i]) / span, 0.0, 1.0) : 0.5;
        const csg::Vec3 guess = (1 - f) * c[i] + f * c[i + 1];
        csg::Vec3 p;
        if (!edges::project_to_edge(s1, s2, guess, scale, &p)) p = guess;
        e.points.push_back(p);
        e.h.push_back((1 - f) * h[i] + f * h[i + 1]);
      }
      if (b + 1 < m) {  // a cut: the file's point itself
        e.points.push_back(c[b]);
        e.h.push_back(h[b]);
      }
    }
    e.points.push_back(c.back());
    e.h.push_back(h.back());
    if (e.points.size() != before) ++changed;
  }
  return changed;
}

}  // namespace mg::surface
