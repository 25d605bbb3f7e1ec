// The file's `point (x, y, z);` on a face or interface (csg::UserPoint with
// tlo -1) as a vertex of the surface mesh, as Netgen does: after the front,
// the triangle holding it is split there (into three, or with its
// neighbour across the edge it is close to, or a nearby face point is moved
// onto it), and the point is fixed for the improvement. Points on an edge
// are already edge points (surface/edge_sizes.h), points at a vertex are
// vertices.
#pragma once

#include <string>
#include <vector>

#include "csg/geometry.h"
#include "mesh/mesh.h"

namespace mg::surface {

// point_kind: PointKind per mesh point (surface/faces.h), extended for new
// points; the file's points become kVertexPoint (fixed). Returns "" or an
// error naming the point ("FILE:L:C: error: point (...) is on no face of
// the surface mesh").
std::string insert_user_points(const csg::Geometry& g, Mesh& m, std::vector<char>& point_kind);

}  // namespace mg::surface
