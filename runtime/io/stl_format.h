// ASCII STL of the surface mesh (the triangles; in 2D the elements).
#pragma once

#include <ostream>

#include "mesh/mesh.h"

namespace mg::io {

void write_stl(const Mesh& m, std::ostream& os);

}  // namespace mg::io
