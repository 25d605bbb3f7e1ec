// Medit / INRIA .mesh (ASCII, MeshVersionFormatted 2).
#pragma once

#include <ostream>

#include "io/text_reader.h"
#include "mesh/high_order.h"
#include "mesh/mesh.h"

namespace mg::io {

// References: vertices 0; edges = segment index (edge number / bc);
// triangles = bc number (3D) or domain (2D); tetrahedra = domain. The
// domain and bc names are comments "# name DIM REF NAME" (read back by
// read_medit; other readers skip them).
// With so: EdgesP2, TrianglesP2 and TetrahedraP2 (libMeshb's keywords; the
// node order is ours, mesh/high_order.h, which is what Gmsh reads), the mid
// nodes after the vertices.
void write_medit(const Mesh& m, std::ostream& os, const SecondOrder* so = nullptr);
// EdgesP2 / TrianglesP2 / TetrahedraP2 give the mesh of their corners and,
// with so, the mid nodes.
Mesh read_medit(TextReader& in, SecondOrder* so = nullptr);

}  // namespace mg::io
