// Gmsh's .msh format, ASCII, versions 4.1 (default) and 2.2, with physical
// groups for domains and boundary conditions.
#pragma once

#include <ostream>

#include "io/text_reader.h"
#include "mesh/mesh.h"

namespace mg::io {

enum class MshVersion { V41, V22 };

void write_msh(const Mesh& m, std::ostream& os, MshVersion version);
// Reads 4.1 and 2.2 ASCII files with lines, triangles and tets (points are
// skipped, other element types are an error).
Mesh read_msh(TextReader& in);

}  // namespace mg::io
