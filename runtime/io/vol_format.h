// Netgen's native .vol format, as Netgen 6.2 and NGSolve load it.
#pragma once

#include <ostream>
#include <string>

#include "io/text_reader.h"
#include "mesh/high_order.h"
#include "mesh/mesh.h"

namespace mg::io {

// With so: Netgen's second-order elements (6-node surface elements, mid
// nodes 12 02 01; 10-node volume elements, mid nodes 01 02 03 12 13 23 of
// the element as written), the mid nodes after the points. Segments keep
// two points: Netgen 6.2's edgesegmentsgi2 has no mid node (its own
// second-order meshes save them so too).
// threads: the tets and points formatted side by side (the same bytes).
void write_vol(const Mesh& m, std::ostream& os, const SecondOrder* so = nullptr, int threads = 1);
// 6-node surface and 10-node volume elements (Netgen's second order) give
// the mesh of their corners and, with so, the mid nodes.
Mesh read_vol(TextReader& in, SecondOrder* so = nullptr);

}  // namespace mg::io
