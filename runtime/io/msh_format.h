// Gmsh's .msh format, ASCII, versions 4.1 (default) and 2.2, with physical
// groups for domains and boundary conditions.
#pragma once

#include <ostream>

#include "io/text_reader.h"
#include "mesh/high_order.h"
#include "mesh/mesh.h"

namespace mg::io {

enum class MshVersion { V41, V22 };

// With so: second-order elements (types 8, 9, 11) and the mid nodes after
// the points.
void write_msh(const Mesh& m, std::ostream& os, MshVersion version, const SecondOrder* so = nullptr);
// Reads 4.1 and 2.2 ASCII files with lines, triangles and tets, of order 1
// or 2 (points are skipped, other element types are an error). A file of
// second-order elements gives the mesh of their corners (corner nodes
// first, in file order) and, if so is given, the mid nodes in *so.
Mesh read_msh(TextReader& in, SecondOrder* so = nullptr);

}  // namespace mg::io
