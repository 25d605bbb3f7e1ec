// Localization of a solid tree to a box (section 3.1.1): the restriction of
// the solid to the box is Empty, Full, or a (usually smaller) tree whose
// leaves are the primitives whose surfaces may cross the box.
#pragma once

#include <vector>

#include "csg/geometry.h"

namespace mg::csg {

struct LocalModel {
  // No = empty, Yes = full, Maybe = the tree nodes[root].
  Tri state = Tri::Maybe;
  std::vector<Node> nodes;
  int root = -1;
  // Revolution nodes' active segments: (segment, surface) pairs, a node's
  // a..a+2b (csg/revolution.h).
  std::vector<int> active;

  bool empty() const { return state == Tri::No; }
  bool full() const { return state == Tri::Yes; }
  // Surfaces of the local tree (sorted, unique); empty unless state is Maybe.
  std::vector<int> surfaces() const;
};

// Restricts the tree nodes[root] (over geometry g's surfaces) to the box,
// simplifying recursively with the tables of section 3.1.1.
LocalModel localize(const Geometry& g, const std::vector<Node>& nodes, int root, const Box& box);
// Localizes a local model further (to a sub-box, for the bisections).
LocalModel localize(const Geometry& g, const LocalModel& parent, const Box& box);

// Exact-sign point test of a local tree (Yes / No, Maybe when some deciding
// f is exactly zero); for Empty/Full the state itself.
Tri inside(const Geometry& g, const LocalModel& m, const Vec3& x);
// The same for any tree over g's surfaces.
Tri inside(const Geometry& g, const std::vector<Node>& nodes, int root, const Vec3& x);

// Point classification with tolerance eps: Yes = inside, No = outside,
// Maybe = within about eps of a surface that matters there.
Tri classify(const Geometry& g, int root, const Vec3& x, double eps);

}  // namespace mg::csg
