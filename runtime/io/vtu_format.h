// VTK XML UnstructuredGrid (.vtu) for ParaView: tets and surface triangles
// (2D: triangles and boundary segments), with cell data "domain", "bc",
// "surface" (3D: a triangle's surface number, 1-based as in .vol; 0 on
// tets) and "quality" (radius ratio of tets, normalized quality of
// triangles); the domain and bc names as field data, one array per name of
// (number, dimension) pairs.
#pragma once

#include <ostream>

#include "mesh/high_order.h"
#include "mesh/mesh.h"

namespace mg::io {

// binary: raw appended data (smaller, faster to load); else ASCII.
// With so: VTK_QUADRATIC_EDGE 21, _TRIANGLE 22, _TETRA 24, the mid nodes
// after the points (VTK's node order is ours, mesh/high_order.h).
void write_vtu(const Mesh& m, std::ostream& os, bool binary, const SecondOrder* so = nullptr);

}  // namespace mg::io
