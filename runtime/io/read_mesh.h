// Reading a mesh file (.vol, .msh 4.1/2.2 ASCII, .mesh) for `mesher --check`.
// Malformed input throws ParseError "file:line:col: error: ..."; an
// unreadable file or unknown extension throws IoError naming the path.
#pragma once

#include <string>

#include "mesh/mesh.h"

namespace mg::io {

Mesh read_mesh(const std::string& path);

}  // namespace mg::io
