// Finite bounding box of a top-level object, or the verdict "unbounded".
#pragma once

#include "csg/geometry.h"

namespace mg::csg {

// Sets *out to a box containing the solid nodes[root] and returns true, or
// returns false if the solid is (or cannot be shown to be) unbounded.
// Where interval rules do not bound it, the solid is examined in region
// (the file's boundingbox) if one is given, else in a cube of half-size
// 10 * scale + 1; false then also means it reaches the region's faces.
bool solid_bounding_box(const Geometry& g, int root, Box* out, const Box* region = nullptr);

}  // namespace mg::csg
