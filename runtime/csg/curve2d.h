// A plane spline curve of Netgen's `curve2d NAME = (np; x1, y1; ...; ns;
// 2, i1, i2; 3, i1, i2, i3; ...);`: np points and ns segments, each a line
// (2 points) or a rational quadratic Bezier (3 points, the middle one the
// control point). Kept on its own so that `revolution` and, later,
// `extrusion` share it.
//
// The 3-point segment is Netgen's (measured on Netgen 6.2 by the volumes of
// revolutions, see README): B(t) = ((1-t)^2 P0 + 2 w t(1-t) P1 + t^2 P2) /
// ((1-t)^2 + 2 w t(1-t) + t^2) with w = |P0 P2| / sqrt(2 (|P0 P1|^2 +
// |P1 P2|^2)), which for equal legs is the cosine of half the turning angle
// at P1, so that such a segment is an exact circular arc.
#pragma once

#include <Eigen/Dense>
#include <array>
#include <string>
#include <vector>

namespace mg::csg {

using Vec2 = Eigen::Vector2d;
using Mat2 = Eigen::Matrix2d;

// A quadratic in the plane: g(p) = p^T A p + b.p + c (A symmetric).
struct Quadratic2 {
  Mat2 A = Mat2::Zero();
  Vec2 b = Vec2::Zero();
  double c = 0;
  double value(const Vec2& p) const { return p.dot(A * p) + b.dot(p) + c; }
  Vec2 gradient(const Vec2& p) const { return 2 * A * p + b; }
  Quadratic2 scaled(double s) const { return {s * A, s * b, s * c}; }
};

// An axis-parallel rectangle of the plane.
struct Rect2 {
  Vec2 lo, hi;
};

struct CurveSegment {
  // Bezier points: P0, P1 (control; the midpoint for a line), P2.
  std::array<Vec2, 3> p;
  double w = 1;       // weight of P1
  bool line = true;   // a 2-point segment
  std::array<int, 3> index{-1, -1, -1};  // 1-based point numbers as written (index[1] -1 for a line)

  Vec2 eval(double t) const;
  Vec2 tangent(double t) const;  // d/dt of eval (not normalised)
  // A quadratic whose zero set contains the segment (the line, or the
  // conic of the arc), with g < 0 on the left of the direction P0 -> P2
  // near the segment, and |grad g| = 1 at the segment's midpoint.
  Quadratic2 implicit() const;
  // Conservative: false only if the segment certainly misses the rectangle
  // (a line: exact; an arc: its control triangle, which holds it).
  bool may_meet(const Rect2& r) const;
  Rect2 bounds() const;  // box of the control points (holds the segment)
};

struct Curve2d {
  std::string name;
  std::vector<Vec2> points;
  std::vector<CurveSegment> segments;
};

// Builds a curve from the groups of the statement (np; x, y; ...; ns;
// k, i...; ...). Returns an empty string or what is wrong with it.
std::string make_curve2d(const std::string& name, const std::vector<std::vector<double>>& groups,
                         Curve2d* out);

// The signed area of the region of the closed curve (positive if it runs
// counterclockwise), half the closed integral of x dy - y dx; a curve that
// ends on the axis y = 0 is closed along it (which adds nothing).
double signed_area(const Curve2d& c);

// Crossings of the segment with the ray {(x0, y) : y > y0}: their number
// (half-open in x, so that a vertex on the ray counts once for a chain),
// or -1 if (x0, y0) lies on the segment.
int ray_crossings(const CurveSegment& s, const Vec2& q);

// A curve crossing itself has no simple inside: its segments would meet
// along curves that are no edges of the parity region. Arcs as polylines
// of 16 chords (a crossing closer than their sagitta is missed); only
// proper crossings count, so a shared vertex does not. Returns which two
// segments cross, or "".
std::string self_crossing(const Curve2d& c);

// A closed chain: each segment starts where the one before ends, the last
// ends where the first starts, and the curve does not cross itself.
// Returns what is wrong, or "".
std::string check_closed_chain(const Curve2d& c);

}  // namespace mg::csg
