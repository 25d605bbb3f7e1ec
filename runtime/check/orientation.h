// The orientation signs the checker decides validity with: the only place
// in check/ that computes a sign. They forward to the exact predicates of
// geom/predicates.h.
#pragma once

#include "mesh/mesh.h"

namespace mg::check {

// Sign of det[b-a, c-a, d-a]: +1 iff tet (a,b,c,d) is positively oriented.
int orient3d(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d);
// Sign of det[b-a, c-a] in the plane of the coordinates (x, y): +1 iff ccw.
int orient2d(const Vec3& a, const Vec3& b, const Vec3& c);
// orient2d in the coordinate plane that drops `axis` (0, 1 or 2), keeping
// the right-handed order of the other two, for coplanar tests in 3D.
int orient2d_projected(const Vec3& a, const Vec3& b, const Vec3& c, int axis);

}  // namespace mg::check
