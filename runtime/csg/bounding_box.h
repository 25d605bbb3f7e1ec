// Finite bounding box of a top-level object, or the verdict "unbounded".
#pragma once

#include "csg/geometry.h"

namespace mg::csg {

// Sets *out to a box containing the solid nodes[root] and returns true, or
// returns false if the solid is (or cannot be shown to be) unbounded.
bool solid_bounding_box(const Geometry& g, int root, Box* out);

}  // namespace mg::csg
