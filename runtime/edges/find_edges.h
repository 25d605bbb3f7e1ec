// The edge stage (section 4): from the special points of section 3 to the
// followed and subdivided edges of all tlos.
//
// Start and end points (4.1): a special point with a tangent is a "port" of
// a curve f1 = f2 = 0 of two of its surfaces, kept only where that curve
// really bounds a domain a short step along the tangent (local_faces.h).
// Crosspoints and degenerated points are unconditional: every edge through
// them starts or ends there. Extremal points are conditional: those lying on
// an edge already followed are dropped; each remaining one starts a closed
// edge and the others on it are dropped in turn. An edge ends at the first
// unused port ahead with the opposite tangent on the same pair of surfaces.
// Edges are found once for the partition of space into the domains of all
// tlos, so an edge between two domains is one edge.
#pragma once

#include "csg/geometry.h"
#include "csg/special_points.h"
#include "edges/edge.h"

namespace mg::edges {

EdgeSet find_edges(const csg::Geometry& g, const csg::SpecialPoints& sp, const EdgeOptions& opt = {});

// Diameter of the box containing all tlos: the length scale of tolerances.
double geometry_scale(const csg::Geometry& g);

// Does p lie on the followed curve of e (within the chord deviation)?
bool lies_on_edge(const Edge& e, const Vec3& p, double scale);

}  // namespace mg::edges
