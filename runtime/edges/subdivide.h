// Subdividing a followed edge into pieces of about the local mesh size h
// (section 4: "subdivided into pieces of the length of about the demanded
// gridsize"; the new points are projected onto the edge to machine precision).
#pragma once

#include <vector>

#include "csg/geometry.h"
#include "edges/edge.h"

namespace mg::edges {

// The parts of h known before meshing: the global h, the -maxh flags of the
// named solids (on their surfaces) and of the tlos (on their domains), and
// the curvature rules h <= radius / curvature_safety and the chordal rule
// h <= sqrt(8 radius chord_tol) (the sag of a chord of length h on radius R
// is about h^2 / (8 R), so this bounds it by chord_tol).
struct SizeRules {
  double global = 0;
  double curvature_safety = 2;
  std::vector<double> surface_safety;  // per surface: the radius rule's safety there (tori: x torus factor)
  double chord_tol = 0;              // absolute sag bound; 0: no chordal rule
  double segments_per_edge = 0;      // h <= edge length / n (EdgeOptions); 0: off
  std::vector<double> surface_maxh;  // per surface, +inf if no flag
  std::vector<double> domain_maxh;   // per domain number (0 = outside: +inf)

  static SizeRules from(const csg::Geometry& g, const EdgeOptions& opt, double scale);
  // The h of an edge without curvature: global, its surfaces, its domains,
  // and its length / segments_per_edge (e.length must be known).
  double edge_limit(const Edge& e) const;
  // The curvature part of h at a place of curvature kappa (largest normal
  // curvature of a surface, or a curve's curvature): the radius rule and the
  // chordal rule; +inf for kappa <= 0 (flat).
  double curvature_h(double kappa) const;
  // The same on surface s, with s's own safety (surface_safety[s]).
  double curvature_h(double kappa, int s) const;
  double safety(int s) const {
    return s >= 0 && static_cast<size_t>(s) < surface_safety.size() ? surface_safety[size_t(s)] : curvature_safety;
  }
};

// Curvature of the polyline at each point (circle through it and its two
// neighbours; ends copy their neighbour). The points lie on the curve, so
// this is the curve's curvature up to O(step).
std::vector<double> polyline_curvature(const std::vector<Vec3>& poly);

// Fills e->points and e->h from e->curve: n = round(integral of ds / h)
// pieces (at least e->min_pieces, closed edges at least 3) of equal
// integral, the inner points projected onto the curve of e->surfaces.
void subdivide_edge(const csg::Geometry& g, const SizeRules& rules, double scale, Edge* e);

}  // namespace mg::edges
