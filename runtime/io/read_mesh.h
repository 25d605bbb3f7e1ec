// Reading a mesh file (.vol, .msh 4.1/2.2 ASCII, .mesh) for `mesher --check`.
// Malformed input throws ParseError "file:line:col: error: ..."; an
// unreadable file or unknown extension throws IoError naming the path.
#pragma once

#include <string>

#include "mesh/high_order.h"
#include "mesh/mesh.h"

namespace mg::io {

// A file of second-order elements gives the mesh of their corners and,
// with so, the mid nodes.
Mesh read_mesh(const std::string& path, SecondOrder* so = nullptr);

}  // namespace mg::io
