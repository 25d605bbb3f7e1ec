// The surface mesher's search tree over the boxes of its front segments and
// triangles: the alternating digital tree of geom/box_tree.h in three
// dimensions. box = {x0, y0, z0, x1, y1, z1}.
#pragma once

#include "geom/box_tree.h"

namespace mg::surface {

using BoxTree3 = geom::AdtBoxTree<3>;

}  // namespace mg::surface
