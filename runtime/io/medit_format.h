// Medit / INRIA .mesh (ASCII, MeshVersionFormatted 2).
#pragma once

#include <ostream>

#include "io/text_reader.h"
#include "mesh/mesh.h"

namespace mg::io {

// References: vertices 0; edges = segment index (edge number / bc);
// triangles = bc number (3D) or domain (2D); tetrahedra = domain. The
// domain and bc names are comments "# name DIM REF NAME" (read back by
// read_medit; other readers skip them).
void write_medit(const Mesh& m, std::ostream& os);
Mesh read_medit(TextReader& in);

}  // namespace mg::io
