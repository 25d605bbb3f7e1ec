// Geometry for proving rules in reference position (checker.h).
//
// Unlike the runtime, which decides signs with the exact predicates of
// runtime/geom, the checker works on reference coordinates such as
// sqrt(3)/2 that no double represents exactly, and "on the boundary" must
// count as "inside" (a new element's corner on the free zone's edge is fine).
// So these tests use an explicit tolerance kEps, relative to the unit length
// of the reference position.
#pragma once

#include <vector>

namespace rulec::geo {

inline constexpr double kEps = 1e-9;

struct P3 {
  double x = 0, y = 0, z = 0;
};

P3 make(const double* c, int dim);
P3 sub(P3 a, P3 b);
double dot(P3 a, P3 b);
P3 cross(P3 a, P3 b);

// Twice the signed area of (a,b,c) in the xy-plane: > 0 counterclockwise.
double area2(P3 a, P3 b, P3 c);
// Six times the signed volume: > 0 for a positively oriented tetrahedron.
double volume6(P3 a, P3 b, P3 c, P3 d);

// Shape quality in (0,1], 1 for the equilateral element, <= 0 if inverted:
// triangles 4*sqrt(3)*A / sum l^2, tetrahedra 12*(3V)^(2/3) / sum l^2.
double triangle_quality(P3 a, P3 b, P3 c);
double tet_quality(P3 a, P3 b, P3 c, P3 d);

// True iff the interiors of two convex polytopes (given by their vertices,
// with their edges and face normals derived here) overlap by more than kEps:
// a separating-axis test over face normals and edge-edge cross products.
bool simplices_overlap(const std::vector<P3>& s, const std::vector<P3>& t, int dim);

// A convex part of a free zone as half-spaces n.x <= c (outward n, |n| = 1).
struct HalfSpace {
  P3 n;
  double c;
};
// 2D: the corners must be in counterclockwise order and convex; returns the
// index of the first corner where that fails (-1 if the polygon is fine),
// with `reflex` telling whether it turns the wrong way (vs. degenerate).
int polygon_problem(const std::vector<P3>& poly, bool* clockwise);
std::vector<HalfSpace> polygon_halfspaces(const std::vector<P3>& poly);
// 3D: supporting planes of the convex hull of the points (empty if the
// points are coplanar). `vertex` marks the points that are hull vertices.
std::vector<HalfSpace> hull_halfspaces(const std::vector<P3>& pts, std::vector<bool>* vertex);

bool inside(const std::vector<HalfSpace>& hs, P3 p);

}  // namespace rulec::geo
