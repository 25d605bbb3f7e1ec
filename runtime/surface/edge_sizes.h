// Matching the edge subdivision to the faces' mesh size (issue 5: "the size
// used on edges and faces agrees, so the front meets the edges with matching
// lengths"). The edge stage subdivides with the global h, -maxh flags and
// the curve's own curvature only; a face may ask for less near the edge
// (its surface curves more across the edge than the curve does, or the
// grading from a finer feature nearby reaches it). Re-subdividing every edge
// with h = min(edge rule, h_on_face of every face meeting it) at each point
// of its followed polyline gives the front segments of about the face's h.
#pragma once

#include "csg/geometry.h"
#include "edges/edge.h"
#include "size3d/size_field3d.h"

namespace mg::surface {

// Whether p lies on both surfaces and on the followed polyline c of their
// edge, strictly between its ends; then *piece and *t locate it on c
// (c[piece] + t (c[piece+1] - c[piece]), nearest).
bool on_edge_polyline(const csg::Surface& s1, const csg::Surface& s2, const std::vector<csg::Vec3>& c,
                      const csg::Vec3& p, double scale, size_t* piece, double* t);

// Recomputes e.points and e.h of every edge of es (curve, vertices and
// everything else unchanged). Returns the number of edges whose number of
// segments changed. A file's point on an edge (csg::UserPoint with tlo -1)
// becomes one of its points.
int resubdivide_edges(const csg::Geometry& g, const size3d::SizeField3d& field, edges::EdgeSet& es);

}  // namespace mg::surface
