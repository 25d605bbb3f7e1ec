// Output of the edge stage: a VTK XML file of the special points and the
// edge segments (for ParaView), and the segments as a Mesh for the later
// stages.
#pragma once

#include <ostream>
#include <vector>

#include "csg/special_points.h"
#include "edges/edge.h"
#include "mesh/mesh.h"

namespace mg::edges {

// Per vertex of sp: 1 crosspoint, 2 degenerated point, 3 extremal point
// (the first kind present in this order).
std::vector<int> vertex_kinds(const csg::SpecialPoints& sp);

// ASCII .vtu: every special vertex as a vertex cell, every edge segment as
// a line cell; cell data "edge" (1-based edge number, 0 for the vertices)
// and "point_kind" (vertex_kinds, 0 for the segments).
void write_edges_vtu(std::ostream& os, const csg::SpecialPoints& sp, const std::vector<Edge>& edges);

// The vertices, then the inner points of each edge; one Segment per piece
// with index = edge number (1-based), left / right = the face descriptors
// (surface, bc from surface_bc if given, domain_in, domain_out) of the
// edge's first two faces (-1 if missing; an edge shared by several domains
// has 3-4 faces, the others are only in Edge::faces).
Mesh edges_to_mesh(const EdgeSet& es, const std::vector<int>& surface_bc = {});

}  // namespace mg::edges
