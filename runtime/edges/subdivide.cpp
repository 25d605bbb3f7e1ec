#include "edges/subdivide.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "edges/curve.h"

namespace mg::edges {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
}

SizeRules SizeRules::from(const csg::Geometry& g, const EdgeOptions& opt, double scale) {
  SizeRules r;
  r.global = opt.maxh > 0 ? opt.maxh : scale;
  r.curvature_safety = opt.curvature_safety;
  r.chord_tol = opt.chordal_error > 0 ? opt.chordal_error * r.global : 0;
  r.segments_per_edge = opt.segments_per_edge;
  r.surface_maxh.assign(g.num_surfaces(), kInf);
  r.surface_safety.assign(g.num_surfaces(), r.curvature_safety);
  for (int k = 0; k < g.num_surfaces(); ++k)
    if (g.surface(k).tube_radius() > 0 && opt.torus_factor > 0) r.surface_safety[size_t(k)] *= opt.torus_factor;
  for (const csg::NamedSolid& s : g.solids) {
    if (!s.flags.maxh) continue;
    for (int k : g.surfaces_of(s.node)) r.surface_maxh[k] = std::min(r.surface_maxh[k], *s.flags.maxh);
  }
  // A surface tlo's -maxh: on its surface, as on the surface's solid.
  for (const csg::SheetObject& o : g.sheets)
    if (o.flags.maxh) r.surface_maxh[size_t(o.surface)] = std::min(r.surface_maxh[size_t(o.surface)], *o.flags.maxh);
  r.domain_maxh.assign(g.tlos.size() + 1, kInf);
  for (size_t t = 0; t < g.tlos.size(); ++t)
    if (g.tlos[t].flags.maxh) r.domain_maxh[t + 1] = *g.tlos[t].flags.maxh;
  return r;
}

double SizeRules::edge_limit(const Edge& e) const {
  double h = global;
  for (int s : e.surfaces) h = std::min(h, surface_maxh[s]);
  for (int d : e.domains()) h = std::min(h, domain_maxh[d]);
  if (segments_per_edge > 0 && e.length > 0) h = std::min(h, e.length / segments_per_edge);
  return h;
}

double SizeRules::curvature_h(double kappa) const { return curvature_h(kappa, -1); }

double SizeRules::curvature_h(double kappa, int s) const {
  if (!(kappa > 0)) return kInf;
  double h = 1 / (kappa * safety(s));
  if (chord_tol > 0) h = std::min(h, std::sqrt(8 * chord_tol / kappa));
  return h;
}

std::vector<double> polyline_curvature(const std::vector<Vec3>& poly) {
  const size_t n = poly.size();
  std::vector<double> k(n, 0.0);
  for (size_t i = 1; i + 1 < n; ++i) {
    const Vec3 a = poly[i] - poly[i - 1], b = poly[i + 1] - poly[i];
    const double c = (poly[i + 1] - poly[i - 1]).norm();
    // Circumcircle: 1/R = 2 sin(angle between a and b) / |p[i+1] - p[i-1]|.
    if (c > 0) k[i] = 2 * a.cross(b).norm() / (a.norm() * b.norm() * c);
  }
  if (n >= 3) {
    k[0] = k[1];
    k[n - 1] = k[n - 2];
  }
  return k;
}

void subdivide_edge(const csg::Geometry& g, const SizeRules& rules, double scale, Edge* e) {
  const csg::Surface& s1 = g.surface(e->surfaces[0]);
  const csg::Surface& s2 = g.surface(e->surfaces[1]);
  const std::vector<Vec3>& c = e->curve;
  const size_t m = c.size();
  std::vector<double> piece;
  e->length = curve_length(s1, s2, c, scale, &piece);
  const double limit = rules.edge_limit(*e);
  const std::vector<double> kappa = polyline_curvature(c);
  std::vector<double> h(m);
  for (size_t i = 0; i < m; ++i)
    h[i] = std::min(limit, rules.curvature_h(kappa[i]));
  // Cumulative integral of ds / h (trapezoid rule on the polyline).
  std::vector<double> I(m, 0.0);
  for (size_t i = 1; i < m; ++i) I[i] = I[i - 1] + 0.5 * piece[i - 1] * (1 / h[i - 1] + 1 / h[i]);
  const double N = I[m - 1];
  long n = std::max({1L, static_cast<long>(e->min_pieces), std::lround(N)});
  if (e->closed) n = std::max(3L, n);
  e->points.assign(1, c.front());
  e->h.assign(1, h.front());
  size_t i = 0;
  for (long k = 1; k < n; ++k) {
    const double target = N * static_cast<double>(k) / static_cast<double>(n);
    while (i + 2 < m && I[i + 1] < target) ++i;
    const double span = I[i + 1] - I[i];
    const double f = span > 0 ? std::clamp((target - I[i]) / span, 0.0, 1.0) : 0.5;
    const Vec3 guess = (1 - f) * c[i] + f * c[i + 1];
    Vec3 p;
    if (!project_to_edge(s1, s2, guess, scale, &p)) p = guess;
    e->points.push_back(p);
    e->h.push_back((1 - f) * h[i] + f * h[i + 1]);
  }
  e->points.push_back(c.back());
  e->h.push_back(h.back());
}

}  // namespace mg::edges
