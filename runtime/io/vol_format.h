// Netgen's native .vol format, as Netgen 6.2 and NGSolve load it.
#pragma once

#include <ostream>
#include <string>

#include "io/text_reader.h"
#include "mesh/mesh.h"

namespace mg::io {

void write_vol(const Mesh& m, std::ostream& os);
Mesh read_vol(TextReader& in);

}  // namespace mg::io
