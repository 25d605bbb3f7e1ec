// Formats without Netgen's face descriptors (.msh, .mesh) store only a
// number per boundary element. These functions recover the domains on
// either side from the elements, so that a read mesh can be checked.
#pragma once

#include "mesh/mesh.h"

namespace mg::io {

// 3D: sets domain_in/domain_out of every face descriptor from the tets on
// either side of its triangles (the tet whose outward face has the
// triangle's orientation is inside). A descriptor whose triangles disagree
// is split. No-op without tets.
void infer_face_domains(Mesh& m);
// 2D: sets left/right of every segment from the ccw triangles on its sides.
void infer_segment_domains(Mesh& m);

}  // namespace mg::io
