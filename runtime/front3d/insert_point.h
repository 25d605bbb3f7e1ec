// A given point made a vertex of a finished tetrahedral mesh (the `point`
// statement of the CSG language, for points inside a domain): every tet
// whose closed region holds the point is replaced by the tets joining the
// point to those of its faces that do not contain it. Their union is the
// same star-shaped region, so the mesh stays conforming and positive
// (exact orient3d decides).
#pragma once

#include <string>

#include "mesh/mesh.h"

namespace mg::front3d {

struct InsertedPoint {
  bool ok = false;
  Index index = -1;     // the point's vertex (an existing one if it was one)
  int tets_split = 0;   // tets replaced (1 inside a tet, 2 on a face, more on an edge)
  std::string error;    // why not: outside the mesh, or on its boundary
};

// Linear in the number of tets (a few user points per mesh).
InsertedPoint insert_point(Mesh& m, const Vec3& p);

}  // namespace mg::front3d
