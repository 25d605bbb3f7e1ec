// VTK XML UnstructuredGrid (.vtu) for ParaView: tets and surface triangles
// (2D: triangles and boundary segments), with cell data "domain", "bc" and
// "quality" (radius ratio of tets, normalized quality of triangles).
#pragma once

#include <ostream>

#include "mesh/mesh.h"

namespace mg::io {

// binary: raw appended data (smaller, faster to load); else ASCII.
void write_vtu(const Mesh& m, std::ostream& os, bool binary);

}  // namespace mg::io
