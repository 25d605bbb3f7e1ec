// Exact intersection tests of triangles in 3D for the surface check, built
// only on the orientation signs of check/orientation.h.
#pragma once

#include "mesh/mesh.h"

namespace mg::check {

// Closed segment pq against the closed, nondegenerate triangle abc.
bool segment_meets_triangle(const Vec3& p, const Vec3& q, const Vec3& a, const Vec3& b,
                            const Vec3& c);

// Triangles t and s of mesh m (nondegenerate) intersect in more than the
// vertices they share (by index): any common point if they share none, a
// point other than the shared vertex, a fold-over (coplanar, same side) at
// a shared edge, and always if all three vertices are shared.
bool triangles_intersect(const Mesh& m, const std::array<Index, 3>& t, const std::array<Index, 3>& s);

}  // namespace mg::check
