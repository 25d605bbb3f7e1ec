// Medit / INRIA .mesh (ASCII, MeshVersionFormatted 2).
#pragma once

#include <ostream>

#include "io/text_reader.h"
#include "mesh/mesh.h"

namespace mg::io {

// References: vertices 0; edges = segment index (edge number / bc);
// triangles = bc number (3D) or domain (2D); tetrahedra = domain.
void write_medit(const Mesh& m, std::ostream& os);
Mesh read_medit(TextReader& in);

}  // namespace mg::io
