// Netgen's `polyhedron (p1; p2; ...;; t1; t2; ...)`: a solid given by its
// corner points and its boundary triangles (1-based corner numbers, normals
// outward). Its surfaces are the planes of its faces (coplanar triangles
// share one plane). A convex one is the intersection of their half spaces;
// any other is written exactly as a union of intersections of those half
// spaces by a binary space partition along the face planes: a cell that no
// face crosses lies wholly inside or outside (decided at an inner point by
// the winding number), so the solid tree classifies points and boxes
// exactly, and its special points and edges are the polyhedron's own.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "csg/surface.h"

namespace mg::csg {

// One plane of the polyhedron: a point on it and its outward unit normal.
struct PolyPlane {
  Vec3 p, n;
};

// A half-space formula over the planes: And/Or of literals "behind plane
// k" (inside: !outside) or "in front of it". Leaf: plane >= 0.
struct PolyFormula {
  struct Item {
    enum class Kind { Behind, Front, And, Or } kind;
    int plane = -1;  // for Behind/Front
    int a = -1, b = -1;
  };
  std::vector<Item> items;
  int root = -1;
};

struct PolyhedronSolid {
  std::vector<PolyPlane> planes;
  PolyFormula formula;
  std::string error;  // non-empty: why the input is not a solid
};

// points: the corners; triangles: 0-based corner indices (tolerances
// relative to the corners' box).
PolyhedronSolid make_polyhedron(const std::vector<Vec3>& points, const std::vector<std::array<int, 3>>& triangles);

// Generalized winding number of the closed triangle surface at x (1 inside,
// 0 outside).
double winding_number(const std::vector<Vec3>& points, const std::vector<std::array<int, 3>>& triangles, const Vec3& x);

}  // namespace mg::csg
