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

// The facets convex_hull_3d found for corners in general position (every
// facet plane has all other corners strictly on its inner side): a guess for
// the next hull of the same rule's zone part, whose corners move a little.
struct HullHint {
  int n = 0;                // corner count the facets refer to; 0: none
  std::vector<int> facets;  // outward triples, in convex_hull_3d's order
  // The hull made from them: corners used (ascending), facets renumbered to
  // them, edges (copied, not rebuilt, when the hint holds).
  std::vector<int> used;
  std::vector<int> hull_facets;
  std::vector<std::pair<int, int>> edges;
};

// convex_hull_3d into `out`, reusing its storage; false for a flat set (out
// is then unspecified). The same hull, facets in the same order: if `hint`
// has facets of n corners and each still has every other corner strictly on
// its inner side, those are hull facets forming a closed surface, so they are
// all of them (a closed surface inside the hull's boundary sphere is all of
// it), and no other triple can be one (a fourth point on a facet plane would
// contradict strictness). That takes F (n-3) orientations instead of
// C(n,3) (n-3). Otherwise the brute force runs and, if its result is in
// general position, becomes the hint.
bool build_hull_3d(std::span<const double> xyz, geom::ConvexHull& out, HullHint* hint);

// The tet (a,b,c,d), positively oriented, as a hull into `out` (storage
// reused): outward facets and its six edges.
void tet_hull(const double* a, const double* b, const double* c, const double* d,
              geom::ConvexHull& out);

// A placeholder hull (the unit tet) for preallocated ConvexHull slots.
geom::ConvexHull unit_tet_hull();

// True iff point p is in the closed hull (Inside or Boundary).
bool point_blocks(const double* p, const geom::ConvexHull& hull);
// True iff the closed triangle abc meets the hull's open interior.
bool triangle_blocks(const double* a, const double* b, const double* c,
                     const geom::ConvexHull& hull);

}  // namespace mg::front3d
