// The 3D free zone (paper, section 5.2): a union of convex hulls of corner
// points. A rule applies only if no front point lies inside or on a part and
// no front triangle meets a part's interior. All signs are exact
// (geom/predicates.h via geom/intersect.h).
#pragma once

#include <optional>
#include <span>
#include <vector>

#include "geom/intersect.h"

namespace mg::front3d {

// The convex hull of n points (xyz triples), with outward triangular facets,
// found exactly: a triple (i,j,k) is a facet iff no point lies strictly on
// its outer side and some point lies strictly on its inner side. Points
// strictly inside, and coplanar points of a facet that no facet triangle
// uses, are kept in xyz but carry no facet (the facet planes of the hull
// are what the tests use). Coplanar facets may overlap; the tests of
// geom/intersect.h only need every facet plane to be a supporting plane
// and the facets to cover the boundary. Returns nothing if the points span
// no volume (all coplanar).
std::optional<geom::ConvexHull> convex_hull_3d(std::span<const double> xyz);

// True iff point p is in the closed hull (Inside or Boundary).
bool point_blocks(const double* p, const geom::ConvexHull& hull);
// True iff the closed triangle abc meets the hull's open interior.
bool triangle_blocks(const double* a, const double* b, const double* c,
                     const geom::ConvexHull& hull);

}  // namespace mg::front3d
