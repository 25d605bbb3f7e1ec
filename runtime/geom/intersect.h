// Exact incidence and intersection tests built only on the predicates of
// predicates.h: no epsilons, no constructed points, so every answer is the
// exact answer for the given double coordinates.
//
// Used by the advancing-front rule test (paper sec. 5.2: a rule applies only
// if no front point lies inside its free zone and no front segment/triangle
// meets it; the 3D free zone is the convex hull of a point set) and by the
// surface self-intersection check.
//
// Points are pointers to 2 (2D) or 3 (3D) doubles. "Nondegenerate" triangle:
// vertices not collinear; polygon/polyhedron: nonempty interior.
#pragma once

#include <cassert>
#include <cstddef>
#include <span>
#include <utility>
#include <vector>

#include "geom/predicates.h"

namespace mg::geom {

// Where a point lies relative to a closed set.
enum class Location { Outside, Boundary, Inside };

// Closed segments [p,q] and [a,b]:
//   Disjoint: no common point.
//   Cross:    exactly one common point, interior to both segments (a proper
//             crossing; the segments are not collinear).
//   Touch:    exactly one common point, which is an endpoint of at least one
//             segment (includes collinear segments sharing one endpoint and
//             degenerate, point-like segments lying on the other).
//   Overlap:  collinear, sharing a segment of positive length.
enum class SegSeg { Disjoint, Cross, Touch, Overlap };

// ---- 2D --------------------------------------------------------------------

// Classifies the closed segments [p,q] and [a,b]. Any input allowed,
// including p == q or a == b.
SegSeg segment_segment_2d(const double* p, const double* q, const double* a,
                          const double* b);

// p relative to the closed triangle abc (either orientation). A degenerate
// (collinear) triangle has no interior: Boundary if p lies on it, else
// Outside.
Location point_in_triangle_2d(const double* p, const double* a, const double* b,
                              const double* c);

// p relative to the closed convex polygon with vertices xy[2i], xy[2i+1],
// i = 0..n-1, in counterclockwise order. Preconditions: n >= 3, convex,
// counterclockwise, nonempty interior; consecutive repeated vertices and
// collinear (180 degree) vertices are allowed.
Location point_in_convex_polygon(const double* p, std::span<const double> xy);

// True iff the open segment (p,q) (endpoints excluded) meets the open interior
// of the convex polygon (same preconditions as point_in_convex_polygon).
// Touching the boundary from outside, or running along an edge, is false;
// p == q (empty open segment) is false.
bool segment_meets_convex_polygon(const double* p, const double* q,
                                  std::span<const double> xy);

// ---- 3D --------------------------------------------------------------------

// p relative to the closed tetrahedron abcd (either orientation).
// Precondition: abcd not coplanar (a flat tetrahedron returns Outside).
Location point_in_tetrahedron(const double* p, const double* a, const double* b,
                              const double* c, const double* d);

// p relative to the closed triangle abc, for p coplanar with abc (checked
// exactly: a non-coplanar p is Outside). Precondition: abc nondegenerate.
Location point_in_triangle_3d(const double* p, const double* a, const double* b,
                              const double* c);

// Closed segment [p,q] against the closed triangle abc (nondegenerate):
//   None:  no common point.
//   Cross: exactly one common point, interior to the segment and to the
//          triangle (the segment is not coplanar with it).
//   Touch: any other contact: an endpoint on the triangle, the segment
//          through an edge or vertex, or coplanar contact/overlap.
// p == q is allowed (a point: Touch or None).
enum class SegTri { None, Cross, Touch };
SegTri segment_triangle(const double* p, const double* q, const double* a,
                        const double* b, const double* c);

// Closed triangles t[0..2] and s[0..2] (nondegenerate). Vertices with equal
// indices (it[i] == is[j]) are declared to be the same point: the caller
// guarantees their coordinates are equal. Returns true iff the triangles
// intersect in more than what the shared vertices imply:
//   no shared vertex:  any common point;
//   one shared vertex: any common point other than that vertex;
//   shared edge:       any common point off that edge (i.e. coplanar and on
//                      the same side of the edge: a fold-over);
//   all three shared:  true (duplicate triangle).
// Use negative or otherwise distinct indices to declare nothing shared.
bool triangles_intersect(const double* const t[3], const double* const s[3],
                         const long it[3], const long is[3]);
// Same without shared vertices: true iff the closed triangles meet.
bool triangles_intersect(const double* const t[3], const double* const s[3]);

// Convex polyhedron given by its vertices xyz[3i..3i+2] and its boundary as
// triangles facets[3f..3f+2] (vertex indices) oriented outward: for a facet
// (a,b,c), (b-a)x(c-a) points out of the solid. Coplanar facets (a
// triangulated polygon) are fine. Preconditions: convex, nonempty interior,
// facets cover the boundary, every vertex is used by some facet.

// p relative to the closed convex polyhedron.
Location point_in_convex_hull(const double* p, std::span<const double> xyz,
                              std::span<const int> facets);

// True iff the closed triangle abc meets the open interior of the convex
// polyhedron. Touching the boundary from outside (at a point, along an edge
// or flat against a facet) is false. Degenerate triangles are allowed: (a,b,b)
// tests the segment ab, (a,a,a) the point a.
bool triangle_meets_convex_hull(const double* a, const double* b, const double* c,
                                std::span<const double> xyz, std::span<const int> facets);

// The same polyhedron prepared once (edge list, bounding box, facet planes),
// for testing many points/triangles against one free zone. Copies its input.
// Whoever fills xyz/facets directly calls prepare_planes() after.
struct ConvexHull {
  ConvexHull(std::span<const double> xyz, std::span<const int> facets);
  std::vector<double> xyz;
  std::vector<int> facets;
  std::vector<std::pair<int, int>> edges;  // unique, i < j
  double lo[3], hi[3];                     // bounding box of the vertices
  std::vector<pred::PreparedPlane> planes; // one per facet, in facet order
  void prepare_planes();
  // Sign of orient3d(facet corners, p) (> 0: p beyond facet f, f = 0, 1, ...).
  int side(std::size_t f, const double* p) const {
    assert(planes.size() * 3 == facets.size() && f < planes.size());
    return pred::orient3d(planes[f], p);
  }
};
Location point_in_convex_hull(const double* p, const ConvexHull& hull);
bool triangle_meets_convex_hull(const double* a, const double* b, const double* c,
                                const ConvexHull& hull);

}  // namespace mg::geom
