// Closing a small cavity of the front in one go: the star of a point that
// sees every face of a closed front component strictly from the inner side.
//
// Why it is valid: for a closed, consistently oriented component S (normals
// into the unmeshed cavity) and an apex P, the number of cone tets
// (a,b,c,P) containing a generic point x, counted with orientation signs, is
// the winding number of S around x: 1 inside the cavity, 0 outside. If every
// cone tet is positive (exact orient3d; faces through a vertex apex have
// empty cones and are skipped), each x inside lies in exactly one tet and
// no x outside in any: the tets tile the cavity. Other front faces nested
// in the cavity are excluded by testing them against the tets exactly.
#pragma once

#include <array>
#include <vector>

#include "mesh/mesh.h"

namespace mg::front3d {

struct CavityFill {
  bool ok = false;
  bool new_point = false;  // apex is a new point at x, else mesh point `apex`
  Index apex = -1;
  Vec3 x{0, 0, 0};
  double min_quality = 0;  // smallest radius ratio of the tets
};

// faces: one closed front component; others: the front faces near it that
// are not in it. Tries every vertex of the component and its vertex
// centroid as apex; returns the valid one with the best worst tet, if its
// worst radius ratio is >= min_quality.
CavityFill star_fill(const Mesh& pts, const std::vector<std::array<Index, 3>>& faces,
                     const std::vector<std::array<Index, 3>>& others, double min_quality);

}  // namespace mg::front3d
